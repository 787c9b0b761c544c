// Known time warps of a motion, for measuring how the analysis reacts to timing alone (issue 12:
// boundaries must move with the warp, and DTW must recover it).
//
// A warp maps output time s (seconds of the warped copy) to source time w(s) (seconds of the
// original): the copy at s shows the original at w(s). w is strictly increasing and w(0) = 0; the
// copy's last frame shows the original less than one of the copy's frames before its end.
#pragma once

#include <cstdint>
#include <vector>

#include "core/model/motion.h"

namespace kosei {

// A warp sampled at the copy's frames: source[f] = w(f * frame_time) seconds.
struct TimeWarp {
  double frame_time = 1.0 / 120.0;  // of the copy (the original's)
  std::vector<double> source;       // strictly increasing, source.front() == 0

  int frame_count() const { return static_cast<int>(source.size()); }
  // w(s) for any s (seconds of the copy), linear between samples, extrapolated at the ends with
  // the end slopes.
  double source_time(double s) const;
  // The inverse: the copy's time showing source time t (linear between samples, extrapolated).
  double copy_time(double t) const;
};

// Parameters of a smooth random warp.
struct SmoothWarpOptions {
  double min_rate = 0.8;    // bounds on the rate dw/ds (the copy's speed relative to the original)
  double max_rate = 1.25;   // requires 0 < min_rate <= 1 <= max_rate
  double max_offset = 0.3;  // largest |w(s) - s| in seconds, >= 0
  // The rate wanders with periods between these (seconds), as a dancer speeds up and slows down.
  double min_period = 1.0;
  double max_period = 8.0;
};

// A smooth random warp of a motion lasting `duration` seconds sampled every `frame_time`
// seconds: w(s) = s + d(s), d a sum of four sinusoids with random periods and phases, d(0) = 0,
// scaled as far as |d| <= max_offset and 1 + d' within [min_rate, max_rate] allow (checked at
// every half frame), the copy's frames running while w(s) <= `duration`.
// Deterministic from `seed`. Preconditions: duration >= 0, frame_time > 0, valid options.
TimeWarp smooth_time_warp(double duration, double frame_time, std::uint64_t seed,
                          const SmoothWarpOptions& options = {});

// The uniform slow-down by `factor` (> 0; 2 = twice as long): w(s) = s / factor.
TimeWarp slow_down_warp(double duration, double frame_time, double factor);

// The copy of `motion` under `warp` (same skeleton and frame time, warp.frame_count() frames):
// frame f is the original sampled at warp.source[f] by sample_pose() (slerp of rotations, lerp of
// translations). Precondition: motion.frame_count >= 1.
Motion apply_time_warp(const Motion& motion, const TimeWarp& warp);

}  // namespace kosei
