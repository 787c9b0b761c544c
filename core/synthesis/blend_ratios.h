// The user's settings of a blend (the paper's figure 5, NOTES "Synthesis (4.4)"): for every
// segment boundary of every boundary list, how much of each performer's stop time and stop pose
// the blend takes, and for every segment how much of each performer's style, plus one style gain.
//
// Where each ratio lives:
//  * stop time and stop pose: per boundary b = 0 .. B of a list of B segments (both ends
//    included: the first pose and the last frame are blended too);
//  * style: per segment s = 0 .. B - 1, the segment between boundaries s and s + 1.
// A boundary list is the whole body's (always) or, in per-part mode, one limb's (kLimbParts).
//
// Every ratio is a weight vector over the K performers that sums to 1 (for K = 2 the paper's
// r^A and r^B = 1 - r^A). Weights outside [0, 1] exaggerate (extrapolate): {1.5, -0.5} is
// "A, with the difference from B half as large again". Stored flat, entry-major:
// aspect[entry * K + k] is performer k's weight at that boundary or segment.
//
// Two entries have no effect, by construction: stop_time at boundary 0 (every performer starts at
// frame 0) and a limb's stop_time at its last boundary (the motion has one end, set by the body's
// last stop time; every limb ends there too). They are kept so that all lists have one shape.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace kosei {

// Bounds of a single weight: exaggeration up to "as far again as the difference" either way.
// Further out, extrapolated slerps wrap round and stop meaning "more of this performer".
inline constexpr double kMinBlendWeight = -1.0;
inline constexpr double kMaxBlendWeight = 2.0;
// Bounds of the style gain (0: basic motion only, the paper's figure 9; 1: as blended).
inline constexpr double kMinStyleGain = 0.0;
inline constexpr double kMaxStyleGain = 3.0;

// The ratios of one boundary list with B segments; K = the BlendRatios' performer count.
struct ListRatios {
  std::vector<double> stop_time;  // (B + 1) x K
  std::vector<double> stop_pose;  // (B + 1) x K
  std::vector<double> style;      // B x K
  bool operator==(const ListRatios&) const = default;
};

// Every ratio of one blend.
struct BlendRatios {
  int performers = 0;             // K >= 2
  ListRatios body;                // the whole body's boundary list
  std::vector<ListRatios> limbs;  // per-part mode: one per kLimbParts entry, in that order
  // The blended style is applied as slerp(identity, style, gain): 0 = basic motion only,
  // 1 = as blended, above 1 exaggerated.
  double style_gain = 1.0;
  bool operator==(const BlendRatios&) const = default;
};

// How many segments each boundary list of an analysis has (see synthesis.h: ratio_shape()).
struct RatioShape {
  int performers = 0;
  int body_segments = 0;
  std::vector<int> limb_segments;  // per-part mode: one per kLimbParts entry; empty otherwise
  bool operator==(const RatioShape&) const = default;
};

// The weights of one ratio r given for performer 0: {r, 1 - r} for K = 2; for K > 2 performer 0
// gets r and the others share 1 - r equally. Precondition: performers >= 2.
std::vector<double> performer_weights(int performers, double r);

// Every entry of stop times, stop poses and styles set to the given weight vectors (each with
// shape.performers entries), style gain 1.
BlendRatios uniform_ratios(const RatioShape& shape, std::span<const double> stop_time,
                           std::span<const double> stop_pose, std::span<const double> style);
// Likewise from one ratio per aspect, through performer_weights().
BlendRatios uniform_ratios(const RatioShape& shape, double stop_time, double stop_pose,
                           double style);

// The equal blend: every weight 1 / K (K = shape.performers), style gain 1. The default of
// kosei-cli blend and of the Python module.
BlendRatios equal_ratios(const RatioShape& shape);

// Every ratio on performer k: the blend gives back performer k's prepared motion.
// Precondition: 0 <= k < shape.performers.
BlendRatios performer_ratios(const RatioShape& shape, int k);

// Style transfer: the stop times and stop poses of performer `timing_from` with the style of
// performer `style_from` (e.g. style_transfer(shape, 0, 1): B's timing and poses danced in A's
// style). Preconditions: both indices in [0, shape.performers).
BlendRatios style_transfer(const RatioShape& shape, int style_from, int timing_from);

// Sets every entry of one aspect (ListRatios::stop_time, ::stop_pose or ::style of the body and
// of every limb) to `weights`, e.g. for a command line's single ratio. `aspect` selects the
// member. Precondition: weights.size() == ratios.performers.
void set_every_entry(BlendRatios& ratios, std::vector<double> ListRatios::*aspect,
                     std::span<const double> weights);

// The weights of entry `entry` of an aspect: aspect[entry * K, entry * K + K).
inline std::span<const double> entry_weights(const std::vector<double>& aspect, int entry,
                                             int performers) {
  return std::span<const double>(aspect).subspan(static_cast<size_t>(entry) * performers,
                                                 static_cast<size_t>(performers));
}

// The shape `ratios` has (its sizes divided by the performer count; segments = style entries).
RatioShape ratio_shape_of(const BlendRatios& ratios);

// Ok when `ratios` fits `shape` (performer count, every list's sizes) and is valid: every
// weight finite and within [kMinBlendWeight, kMaxBlendWeight], every weight vector summing to 1
// within 1e-9, the style gain finite and within [kMinStyleGain, kMaxStyleGain]. Otherwise the
// first problem as an Error, naming the list, aspect and entry ("body stop_pose 3: weights sum to
// 1.2").
Status validate_ratios(const BlendRatios& ratios, const RatioShape& shape);

}  // namespace kosei
