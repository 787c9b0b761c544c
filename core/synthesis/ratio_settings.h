// Blend ratios as a command line or a script states them: one master value per aspect (every
// entry of every list), a style gain, and overrides of single entries (a boundary's stop time or
// stop pose, a segment's style, in the body's list or a limb's). kosei-cli blend and the Python
// module both turn their options into RatioSettings and apply them with apply_ratio_settings(),
// so the two read a ratio the same way.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/synthesis/blend_ratios.h"
#include "core/synthesis/ratio_edit.h"

namespace kosei {

// The weights of one ratio as given: one number r (performer 0's weight, the others sharing
// 1 - r: performer_weights()) or one weight per performer (summing to 1).
using GivenWeights = std::vector<double>;

// One entry set on its own. `list` counts as ratio_edit.h: 0 = the body's, 1.. = the limbs'
// (kLimbParts order, per-part mode only); `entry` is a boundary (stop time, stop pose: 0 .. B) or
// a segment (style: 0 .. B - 1).
struct RatioOverride {
  int list = 0;
  Aspect aspect = Aspect::Style;
  int entry = 0;
  GivenWeights weights;
};

struct RatioSettings {
  // Per aspect (indexed by static_cast<int>(Aspect)): every entry of every list, when given.
  std::array<std::optional<GivenWeights>, 3> master;
  std::optional<double> style_gain;
  std::vector<RatioOverride> overrides;  // applied in order after the masters
};

// The weight vector for `given` with `performers` entries, or the problem ("needs 1 or 2
// weights (one per performer), got 3", "weight 1 is not a finite number"); `what` names the
// ratio in the message ("style of segment 2").
Result<std::vector<double>> given_weights(const GivenWeights& given, int performers,
                                          const std::string& what);

// `base` (its shape is the analysis's: ratio_shape_of()) with the masters, the gain and then the
// overrides applied. Errors name the setting: weights of the wrong count or not finite, a list or
// entry out of range ("style: segment 9 of the body, which has 6 segments (0 to 5)"). The result
// still needs validate_ratios() (range of the weights and of the gain, sums).
Result<BlendRatios> apply_ratio_settings(BlendRatios base, const RatioSettings& settings);

}  // namespace kosei
