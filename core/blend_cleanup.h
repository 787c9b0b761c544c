// The whole foot clean-up of a blend in one call, for the CLI and the viewer: the blend's contacts
// (blend_contacts.h) from the performers', the cleaned motion (foot_cleanup.h), and the measures
// of every stage (contact_metrics.h).
#pragma once

#include <span>
#include <vector>

#include "core/analysis.h"
#include "core/blend_contacts.h"
#include "core/contact_metrics.h"
#include "core/foot_cleanup.h"
#include "core/ground_contact.h"
#include "core/synthesis.h"

namespace kosei {

// A blend with its feet cleaned.
struct CleanedBlend {
  GroundContacts contacts;  // the blend's contacts
  Motion motion;            // the synthesiser's motion after clean_foot_contacts()
  CleanupStats stats;
};

// True when `r` puts every weight of every list on one performer with style gain 1: the blend is
// then that performer's prepared motion (synthesis.h, "Exactness").
bool blend_is_one_performer(const BlendRatios& r);

// Cleans the synthesiser's current blend: blend_contacts() from `performers` (performer_contacts()
// of the same analysis), then clean_foot_contacts() on a copy of its motion with the reference
// performer's body map. A blend that is one performer (blend_is_one_performer()) is returned
// unchanged, so every ratio on performer k still gives back k's prepared motion exactly; its
// contacts are still those of the blend. Errors: those of both.
Result<CleanedBlend> clean_blend(const Analysis& analysis, const Synthesiser& synthesiser,
                                 std::span<const GroundContacts> performers,
                                 const ContactOptions& contact_options = {},
                                 const CleanupOptions& cleanup_options = {});

// Sliding and penetration of the inputs (each with its own contacts, on its prepared motion), the
// raw blend and the cleaned blend (both with the blend's contacts).
struct BlendContactReport {
  std::vector<ContactMetrics> inputs;
  ContactMetrics raw;
  ContactMetrics cleaned;
};

// The report for `cleaned`, a clean_blend() of the synthesiser's blend.
BlendContactReport blend_contact_report(const Analysis& analysis, const Synthesiser& synthesiser,
                                        std::span<const GroundContacts> performers,
                                        const CleanedBlend& cleaned);

}  // namespace kosei
