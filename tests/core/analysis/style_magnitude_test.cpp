// The per-segment style magnitude (core/analysis/style_magnitude.h) on hand-built decompositions.
#include "core/analysis/style_magnitude.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/math.h"

namespace kosei {
namespace {

// Four frames of two joints, all style identity.
Decomposition still_decomposition() {
  Decomposition d;
  d.frame_count = 4;
  d.joint_count = 2;
  d.style.assign(8, Quat::Identity());
  return d;
}

TEST(StyleMagnitude, IsTheRootMeanSquareAngleOfEachSegment) {
  Decomposition d = still_decomposition();
  // Segment 0 (frames 0 and 1): joint 0 turned by 0.2 rad. Segment 1 (frames 2 and 3, the last
  // frame included): both joints by 0.4 rad, with the quaternion's sign flipped on one.
  d.style[0] = d.style[2] = quat_axis_angle(Axis::X, 0.2);
  d.style[4] = d.style[5] = d.style[6] = quat_axis_angle(Axis::Y, 0.4);
  d.style[7] = Quat(-d.style[6].coeffs());
  const auto rms = segment_style_rms(d, {0, 2, 3});
  ASSERT_EQ(rms.size(), 2u);
  EXPECT_NEAR(rms[0], std::sqrt(2 * 0.2 * 0.2 / 4), 1e-12);
  EXPECT_NEAR(rms[1], 0.4, 1e-12);
}

TEST(StyleMagnitude, ASegmentWithoutFramesIsZero) {
  Decomposition d = still_decomposition();
  for (Quat& q : d.style) q = quat_axis_angle(Axis::Z, 0.3);
  d.style[6] = d.style[7] = Quat::Identity();  // frame 3
  const auto rms = segment_style_rms(d, {0, 2, 2, 3, 3});
  ASSERT_EQ(rms.size(), 4u);
  EXPECT_NEAR(rms[0], 0.3, 1e-12);
  EXPECT_EQ(rms[1], 0.0);
  EXPECT_NEAR(rms[2], 0.3, 1e-12);  // frame 2 only: the end frame 3 belongs to no segment
  EXPECT_EQ(rms[3], 0.0);
}

TEST(StyleMagnitude, IsZeroForTheBasicMotionItself) {
  const auto rms = segment_style_rms(still_decomposition(), {0, 1, 3});
  EXPECT_EQ(rms, (std::vector<double>{0.0, 0.0}));
}

TEST(StyleMagnitude, RefusesStopFramesThatDoNotFit) {
  const Decomposition d = still_decomposition();
  EXPECT_TRUE(segment_style_rms(d, {}).empty());
  EXPECT_TRUE(segment_style_rms(d, {0}).empty());
  EXPECT_TRUE(segment_style_rms(d, {0, 4}).empty());
  EXPECT_TRUE(segment_style_rms(d, {-1, 3}).empty());
  EXPECT_TRUE(segment_style_rms(d, {0, 2, 1, 3}).empty());
  Decomposition short_style = d;
  short_style.style.pop_back();
  EXPECT_TRUE(segment_style_rms(short_style, {0, 3}).empty());
}

}  // namespace
}  // namespace kosei
