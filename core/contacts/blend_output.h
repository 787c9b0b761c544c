// A blend as a tool writes it: synthesised from an analysis and its ratios, its feet cleaned (or
// not), with the contact report of every stage. kosei-cli blend and the Python module call this
// one function, so the motion they write and the metrics they report are the same.
#pragma once

#include <array>

#include "core/analysis/analysis.h"
#include "core/base/result.h"
#include "core/contacts/blend_cleanup.h"
#include "core/model/motion.h"
#include "core/synthesis/blend_ratios.h"

namespace kosei {

struct BlendOutput {
  Motion motion;                        // the cleaned blend when `cleanup`, else as synthesised
  BlendContactReport report;            // inputs, raw and cleaned blend (both always measured)
  std::array<int, 2> contact_counts{};  // the blend's contacts per foot: [0] left, [1] right
  bool cleanup = true;
  double cleanup_strength = 0.0;  // blend_cleanup_strength() of the ratios; 0 without clean-up
  double synthesis_ms = 0.0;      // Synthesiser::create()
  double cleanup_ms = 0.0;        // clean_blend()
};

// Synthesises `ratios` (Synthesiser::create()), finds the performers' and the blend's contacts,
// cleans the blend's feet (clean_blend()) and measures every stage (blend_contact_report()).
// `motion` is the cleaned blend when `cleanup`, else the synthesiser's. Errors: those of
// synthesis (including validate_ratios() against the analysis), of contact detection and of the
// clean-up.
Result<BlendOutput> blend_output(const Analysis& analysis, const BlendRatios& ratios, bool cleanup);

}  // namespace kosei
