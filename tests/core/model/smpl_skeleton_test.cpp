// The built-in SMPL table against the published numbers in the shared data (the product itself
// never reads that file), and SMPL motions: the axis-angle convention, the root, bad input.
#include "core/model/smpl_skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

#include "core/model/smpl_motion.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

TEST(SmplSkeleton, TableEqualsTheSharedOffsetsFile) {
  const std::string path = testing::shared_data("smpl/smpl24_offsets.json");
  if (!std::filesystem::exists(path)) {
    if (testing::in_ci()) FAIL() << "missing " << path;
    GTEST_SKIP() << "missing " << path;
  }
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["names"].size(), static_cast<size_t>(kSmplJointCount));
  for (int i = 0; i < kSmplJointCount; ++i) {
    EXPECT_EQ(kSmplJoints[i].name, j["names"][i].get<std::string>()) << i;
    EXPECT_EQ(kSmplJoints[i].parent, j["parents"][i].get<int>()) << i;
    // Both are the same decimal text (8 decimals) parsed to the nearest double: exactly equal.
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(kSmplJoints[i].offset[a], j["offsets"][i][a].get<double>()) << i << " " << a;
  }
}

TEST(SmplSkeleton, IsAValidDepthFirstSkeletonWithBvhChannels) {
  const Skeleton s = smpl_skeleton();
  EXPECT_EQ(problem_of(validate_skeleton(s)), "");
  EXPECT_EQ(s.joint_count(), kSmplJointCount);
  EXPECT_EQ(s.channels[0].size(), 6u);
  EXPECT_TRUE(s.has_position_channels(0));
  for (int j = 1; j < s.joint_count(); ++j) EXPECT_FALSE(s.has_position_channels(j)) << j;
  EXPECT_EQ(s.names[7], "l_ankle");
  EXPECT_EQ(s.offsets[7], Vec3(-0.01479032, -0.42687458, -0.037428));
}

TEST(SmplMotion, AxisAngleIsTheRotationVectorAndTransIsThePelvis) {
  std::vector<double> poses(2 * 72, 0.0), trans = {0.1, 0.9, -0.2, 0.3, 1.0, 0.0};
  const double half_pi = std::numbers::pi / 2;
  poses[72 + 3 * 4 + 0] = half_pi;  // frame 1, l_knee: a quarter turn about +X
  poses[3 * 16 + 1] = -1e-14;       // frame 0, l_shoulder: a tiny turn about -Y
  auto m = smpl_motion(poses, trans, 60.0);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(problem_of(validate_motion(*m)), "");
  EXPECT_EQ(m->frame_count, 2);
  EXPECT_DOUBLE_EQ(m->fps(), 60.0);
  EXPECT_EQ(m->root_positions[1], Vec3(0.3, 1.0, 0.0));
  EXPECT_TRUE(m->rotation(0, 4).isApprox(Quat::Identity(), 0.0));
  const Vec3 y_turned = m->rotation(1, 4) * Vec3::UnitY();
  EXPECT_NEAR((y_turned - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m->rotation(0, 16).y(), -0.5e-14, 1e-30);
  EXPECT_NEAR(m->rotation(0, 16).w(), 1.0, 1e-15);
}

std::string refusal(std::vector<double> poses, std::vector<double> trans, double fps = 30.0) {
  auto m = smpl_motion(poses, trans, fps);
  return m ? "" : m.error().what();
}

TEST(SmplMotionValidity, RefusesBadSizesNumbersAndRates) {
  const std::vector<double> pose(72, 0.0), root(3, 0.0);
  EXPECT_EQ(refusal({}, {}),
            "smpl_motion: poses must hold 72 numbers (24 axis-angle rotations) per frame and at "
            "least one frame, got 0 numbers");
  EXPECT_EQ(refusal(std::vector<double>(71, 0.0), root),
            "smpl_motion: poses must hold 72 numbers (24 axis-angle rotations) per frame and at "
            "least one frame, got 71 numbers");
  EXPECT_EQ(refusal(pose, std::vector<double>(6, 0.0)),
            "smpl_motion: trans must hold 3 numbers for each of the poses' 1 frames (3), got 6");
  std::vector<double> bad = pose;
  bad[3 * 7 + 2] = NAN;
  EXPECT_EQ(refusal(bad, root), "smpl_motion: poses frame 0, joint 7 (l_ankle) is not finite");
  EXPECT_EQ(refusal(pose, {0.0, INFINITY, 0.0}), "smpl_motion: trans frame 0 is not finite");
  EXPECT_EQ(refusal(pose, root, 0.0), "smpl_motion: fps must be a finite number > 0, got 0");
  EXPECT_EQ(refusal(pose, root, NAN), "smpl_motion: fps must be a finite number > 0, got nan");
}

}  // namespace
}  // namespace kosei
