// A blend's contact report as JSON: the "contacts" object of `kosei-cli blend`'s summary, also
// returned by the Python module's kosei.blend().contacts.
#pragma once

#include <nlohmann/json.hpp>

#include "core/analysis/analysis.h"
#include "core/contacts/blend_output.h"
#include "core/contacts/contact_metrics.h"

namespace kosei {

// One motion's sliding and penetration: sliding_cm_per_s, left_sliding_cm_per_s,
// right_sliding_cm_per_s, contact_s (both feet), penetration_max_cm, penetration_mean_cm,
// penetration_share.
nlohmann::ordered_json contact_metrics_json(const ContactMetrics& m);

// Keys: cleanup (whether the output was cleaned), cleanup_strength (blend_cleanup.h; 0 without
// clean-up), inputs (every performer's metrics on its own contacts, with its "name"), raw_blend
// and cleaned_blend (the blend's contacts), left_contacts and right_contacts (the blend's contact
// count per foot), cleanup_ms. `analysis` is the one `blend` was made from.
nlohmann::ordered_json blend_contacts_json(const Analysis& analysis, const BlendOutput& blend);

}  // namespace kosei
