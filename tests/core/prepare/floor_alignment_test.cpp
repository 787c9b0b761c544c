#include "core/prepare/floor_alignment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/demo/demo.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

const std::vector<Channel>& kRot = testing::kRotationChannels;
const std::vector<Channel>& kAll = testing::kAllChannels;
const auto& demo_pair = testing::cached_demo_pair;

// CMU ASF-style legs: LHipJoint and RHipJoint have zero offsets, so the hips are only apart one
// joint further down. Faces +Z, left = +X.
Skeleton cmu_like() {
  Skeleton s;
  const int hips = s.add_joint("Hips", -1, Vec3(0, 1, 0), kAll);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;
    const std::string p = side == 0 ? "Left" : "Right";
    const int hj = s.add_joint(side == 0 ? "LHipJoint" : "RHipJoint", hips, Vec3::Zero(), kRot);
    const int up = s.add_joint(p + "UpLeg", hj, Vec3(0.1 * x, -0.05, 0), kRot);
    const int leg = s.add_joint(p + "Leg", up, Vec3(0, -0.45, 0), kRot);
    const int foot = s.add_joint(p + "Foot", leg, Vec3(0, -0.45, 0), kRot);
    s.end_sites[foot] = Vec3(0, -0.05, 0.12);
  }
  const int spine = s.add_joint("Spine", hips, Vec3(0, 0.2, 0), kRot);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;
    const std::string p = side == 0 ? "Left" : "Right";
    const int arm = s.add_joint(p + "Arm", spine, Vec3(0.2 * x, 0.2, 0), kRot);
    s.add_joint(p + "Hand", arm, Vec3(0.5 * x, 0, 0), kRot);
  }
  EXPECT_EQ(problem_of(validate_skeleton(s)), "");
  return s;
}

double angle_difference(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi));
}

TEST(FloorAlignment, HeadingConvention) {
  EXPECT_NEAR(*heading_of(Vec3(0, 0, 1)), 0.0, 1e-15);
  EXPECT_NEAR(*heading_of(Vec3(1, 5, 0)), kPi / 2, 1e-15);
  EXPECT_FALSE(heading_of(Vec3(0, 1, 0)).has_value());
  // Left hip at +X: facing +Z.
  EXPECT_NEAR(*heading_from_hips(Vec3(0.1, 1, 0), Vec3(-0.1, 1, 0)), 0.0, 1e-15);
  for (double h : {0.3, 2.0, -2.9}) {
    const Quat yaw = quat_axis_angle(Axis::Y, h);
    const auto measured = heading_from_hips(yaw * Vec3(0.1, 0.02, 0), yaw * Vec3(-0.1, -0.02, 0));
    ASSERT_TRUE(measured.has_value());
    EXPECT_NEAR(*measured, h, 1e-12);
    // The heading rotates +Z onto the facing direction.
    EXPECT_NEAR((yaw * Vec3::UnitZ() - Vec3(std::sin(h), 0, std::cos(h))).norm(), 0.0, 1e-15);
  }
  EXPECT_FALSE(heading_from_hips(Vec3(0, 1, 0), Vec3(0, 0.8, 0)).has_value());
}

TEST(FloorAlignment, HipJointsSkipZeroOffsetHipJoints) {
  const Skeleton s = cmu_like();
  const std::array<int, 2> hips = hip_joints(s, find_body_map(s));
  EXPECT_EQ(hips[0], s.find("LeftUpLeg"));
  EXPECT_EQ(hips[1], s.find("RightUpLeg"));
  const Skeleton& demo = demo_pair()[0].motion.skeleton;
  const std::array<int, 2> demo_hips = hip_joints(demo, find_body_map(demo));
  EXPECT_EQ(demo_hips[0], demo.find("LHipJoint"));
  EXPECT_EQ(demo_hips[1], demo.find("RHipJoint"));
  EXPECT_EQ(hip_joints(s, BodyMap{}), (std::array<int, 2>{-1, -1}));
}

TEST(FloorAlignment, BodyHeadingsAreUnwrapped) {
  Motion m;
  m.skeleton = cmu_like();
  m.resize(300, false);
  for (int f = 0; f < m.frame_count; ++f)
    m.rotation(f, 0) = quat_axis_angle(Axis::Y, 3.0 * 2.0 * kPi * f / 299.0) *
                       quat_axis_angle(Axis::X, 0.2 * std::sin(0.1 * f));
  const std::vector<double> h = body_headings(m, find_body_map(m.skeleton));
  ASSERT_EQ(h.size(), 300u);
  EXPECT_NEAR(h.front(), 0.0, 1e-12);
  EXPECT_NEAR(h.back(), 6.0 * kPi, 1e-9);
  for (int f = 1; f < m.frame_count; ++f) EXPECT_GT(h[f], h[f - 1]);
}

TEST(FloorAlignment, DemoPlacementsMatchTheGenerator) {
  // The generator starts A at x = -0.75 m facing +Z and B at x = +0.75 m turned by -30 degrees.
  const FloorPlacement a =
      start_placement(demo_pair()[0].motion, find_body_map(demo_pair()[0].motion.skeleton));
  const FloorPlacement b =
      start_placement(demo_pair()[1].motion, find_body_map(demo_pair()[1].motion.skeleton));
  EXPECT_LT(angle_difference(a.heading, 0.0), deg_to_rad(3.0)) << rad_to_deg(a.heading);
  EXPECT_LT(angle_difference(b.heading, deg_to_rad(-30.0)), deg_to_rad(3.0))
      << rad_to_deg(b.heading);
  EXPECT_NEAR((b.position - a.position).norm(), 1.5, 0.1);
  EXPECT_EQ(a.position.y(), 0.0);
}

TEST(FloorAlignment, DemoPairStartPlacementsCoincideAfterAlignment) {
  const Motion& a = demo_pair()[0].motion;
  const Motion& b = demo_pair()[1].motion;
  const BodyMap map_a = find_body_map(a.skeleton), map_b = find_body_map(b.skeleton);
  const FloorPlacement ref = start_placement(a, map_a);
  const FloorPlacement before = start_placement(b, map_b);
  ASSERT_GT(angle_difference(before.heading, ref.heading), deg_to_rad(20.0));
  ASSERT_GT((before.position - ref.position).norm(), 1.0);
  const Motion aligned = align_start_on(b, map_b, ref);
  const FloorPlacement after = start_placement(aligned, map_b);
  EXPECT_LT((after.position - ref.position).norm(), 1e-3);
  EXPECT_LT(angle_difference(after.heading, ref.heading), deg_to_rad(0.1));
}

TEST(FloorAlignment, AlignmentIsRigidVerticalAndInvertible) {
  const Motion& b = demo_pair()[1].motion;
  const FloorPlacement from{0.4, Vec3(0.75, 0, 0.1)}, to{-2.5, Vec3(-3, 0, 2)};
  const Motion moved = align_on_floor(b, from, to);
  const Motion back = align_on_floor(moved, to, from);
  const Quat yaw = quat_axis_angle(Axis::Y, to.heading - from.heading);
  for (int f = 0; f < b.frame_count; f += 37) {
    const auto p = world_positions(b, f), q = world_positions(moved, f),
               r = world_positions(back, f);
    for (int i = 0; i < b.joint_count(); ++i) {
      EXPECT_NEAR(q[i].y(), p[i].y(), 1e-12);
      EXPECT_LT((r[i] - p[i]).norm(), 1e-9);
      // The rigid motion itself: rotation about the pivot, then onto the target.
      EXPECT_LT((q[i] - (to.position + yaw * (p[i] - from.position))).norm(), 1e-9);
      for (int k = 0; k < i; ++k) ASSERT_NEAR((q[i] - q[k]).norm(), (p[i] - p[k]).norm(), 1e-9);
    }
  }
  // Headings shift by exactly the yaw.
  const std::vector<double> h0 = body_headings(b, find_body_map(b.skeleton));
  const std::vector<double> h1 = body_headings(moved, find_body_map(b.skeleton));
  for (int f = 0; f < b.frame_count; f += 37)
    EXPECT_LT(angle_difference(h1[f] - h0[f], to.heading - from.heading), 1e-9);
}

TEST(FloorAlignment, PlacementIgnoresGlitchFrames) {
  Motion m;
  m.skeleton = cmu_like();
  m.resize(60, false);
  for (int f = 0; f < m.frame_count; ++f) {
    m.root_positions[f] = Vec3(1.0 + 0.001 * f, 1.0, 2.0);
    m.rotation(f, 0) = quat_axis_angle(Axis::Y, 0.5);
  }
  const BodyMap map = find_body_map(m.skeleton);
  const FloorPlacement clean = floor_placement(m, map, 0, 60);
  for (int f : {0, 1, 2}) {  // a start-up transient: three frames far away, facing backwards
    m.root_positions[f] += Vec3(3.0, 0.0, -2.0);
    m.rotation(f, 0) = quat_axis_angle(Axis::Y, 0.5 + kPi);
  }
  const FloorPlacement glitched = floor_placement(m, map, 0, 60);
  EXPECT_NEAR(clean.heading, 0.5, 1e-12);
  EXPECT_LT((glitched.position - clean.position).norm(), 0.005);  // a mean would move 18 cm
  EXPECT_LT(std::abs(glitched.heading - clean.heading), 1e-9);    // symmetric flips cancel here
  EXPECT_NEAR(clean.position.x(), 1.0295, 1e-3);
  EXPECT_EQ(clean.position.y(), 0.0);
  // Windows are clipped to the motion; an empty window gives the default placement.
  EXPECT_EQ(floor_placement(m, map, 100, 5).position, Vec3::Zero());
}

}  // namespace
}  // namespace kosei
