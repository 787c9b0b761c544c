// Known time warps (core/analysis/time_warp.h): bounds of the smooth warp, the inverse, and the
// warped copy.
#include "core/analysis/time_warp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/demo/demo.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

TEST(TimeWarp, SmoothWarpStaysWithinItsRatesAndOffset) {
  const double dt = 1.0 / 120.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TimeWarp w = smooth_time_warp(10.0, dt, seed);
    ASSERT_GT(w.frame_count(), 2);
    EXPECT_EQ(w.source.front(), 0.0);
    double largest_offset = 0.0, lowest = 9.0, highest = 0.0;
    for (int f = 1; f < w.frame_count(); ++f) {
      const double rate = (w.source[f] - w.source[f - 1]) / dt;
      lowest = std::min(lowest, rate);
      highest = std::max(highest, rate);
      largest_offset = std::max(largest_offset, std::abs(w.source[f] - f * dt));
    }
    EXPECT_GE(lowest, 0.8 - 1e-9) << seed;
    EXPECT_LE(highest, 1.25 + 1e-9) << seed;
    EXPECT_LE(largest_offset, 0.3 + 1e-9) << seed;
    // The warp uses its room: one of the three bounds is reached (to a frame's worth of rate).
    // A real warp: the rate moves well away from 1 both ways (to a fifth of its room at least).
    EXPECT_LT(lowest, 0.9) << seed;
    EXPECT_GT(highest, 1.05) << seed;
    EXPECT_GT(largest_offset, 0.05) << seed;
    // The copy ends within one of its frames of the original's end.
    EXPECT_LE(w.source.back(), 10.0);
    EXPECT_GT(w.source.back() + 1.25 * dt + 1e-9, 10.0) << seed;
  }
}

TEST(TimeWarp, CopyTimeInvertsSourceTime) {
  const TimeWarp w = smooth_time_warp(5.0, 1.0 / 60.0, 3);
  for (double s = 0.0; s < 5.0; s += 0.037) EXPECT_NEAR(w.copy_time(w.source_time(s)), s, 1e-9);
}

TEST(TimeWarp, SlowDownIsUniform) {
  const TimeWarp w = slow_down_warp(2.0, 0.01, 3.0);
  EXPECT_EQ(w.frame_count(), 601);
  EXPECT_NEAR(w.source_time(3.0), 1.0, 1e-12);
  EXPECT_NEAR(w.copy_time(2.0), 6.0, 1e-9);
}

TEST(TimeWarp, WarpedCopyShowsTheOriginalAtTheWarpedTime) {
  const Motion& m = testing::cached_demo_pair()[0].motion;
  const TimeWarp w = smooth_time_warp(m.duration(), m.frame_time, 9);
  const Motion copy = apply_time_warp(m, w);
  ASSERT_EQ(copy.frame_count, w.frame_count());
  EXPECT_EQ(copy.frame_time, m.frame_time);
  // Where the warp lands on an original frame, the copy holds that frame's pose.
  int exact = 0;
  for (int f = 0; f < copy.frame_count; ++f) {
    const double u = w.source[f] / m.frame_time;
    if (std::abs(u - std::round(u)) > 1e-9) continue;
    const int g = static_cast<int>(std::round(u));
    for (int j = 0; j < m.joint_count(); ++j)
      EXPECT_LT(quat_angle_between(copy.rotation(f, j), m.rotation(g, j)), 1e-9);
    ++exact;
  }
  EXPECT_GE(exact, 1);  // frame 0 at least
  EXPECT_TRUE(problem_of(validate_motion(copy)).empty());
}

}  // namespace
}  // namespace kosei
