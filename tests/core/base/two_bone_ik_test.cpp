#include "core/base/two_bone_ik.h"

#include <gtest/gtest.h>

#include <random>

namespace kosei {
namespace {

// The chain of `in` after `s`: {middle, end}.
std::pair<Vec3, Vec3> posed(const TwoBoneInput& in, const TwoBoneSolution& s) {
  const Vec3 middle = in.root + s.swing * (in.middle - in.root);
  const Vec3 end = middle + s.swing * (s.bend * (in.end - in.middle));
  return {middle, end};
}

Vec3 random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(u(rng), u(rng), u(rng)) * scale;
}

TEST(TwoBoneIk, ReachesReachableTargetsExactlyWithoutFlippingTheKnee) {
  std::mt19937 rng(3);
  for (int i = 0; i < 500; ++i) {
    TwoBoneInput in;
    in.root = random_vector(rng, 2.0);
    in.middle = in.root + random_vector(rng, 0.5);
    in.end = in.middle + random_vector(rng, 0.5);
    const double a = (in.middle - in.root).norm(), b = (in.end - in.middle).norm();
    // A target at a distance inside [|a - b|, 0.999 (a + b)], in a random direction.
    std::uniform_real_distribution<double> t(0.02, 0.98);
    const double distance = std::abs(a - b) + t(rng) * (0.999 * (a + b) - std::abs(a - b));
    in.target = in.root + random_vector(rng, 1.0).normalized() * distance;
    const TwoBoneSolution s = solve_two_bone(in);
    EXPECT_TRUE(s.reached);
    const auto [middle, end] = posed(in, s);
    EXPECT_LT((end - in.target).norm(), 1e-12 * (1.0 + in.root.norm())) << i;
    // The bones keep their lengths and the knee bends about the same (swung) hinge, same side.
    EXPECT_NEAR((middle - in.root).norm(), a, 1e-12);
    const Vec3 bend_axis = (middle - in.root).cross(end - middle);
    if (bend_axis.norm() > 1e-9) {
      EXPECT_GT(bend_axis.normalized().dot(s.swing * s.hinge), 0.999);
    }
  }
}

TEST(TwoBoneIk, WorksWhateverTheRestAxis) {
  // A leg whose bones lie along +X (Bandai-like rest axes), bent 30 degrees at the knee, reaching
  // for a point below the hip.
  TwoBoneInput in;
  in.root = Vec3(0, 1, 0);
  in.middle = in.root + Vec3(0.45, 0, 0);
  in.end = in.middle + Quat(Eigen::AngleAxisd(deg_to_rad(30), Vec3::UnitY())) * Vec3(0.42, 0, 0);
  in.target = Vec3(0.05, 0.25, 0.2);
  const TwoBoneSolution s = solve_two_bone(in);
  ASSERT_TRUE(s.reached);
  EXPECT_LT((posed(in, s).second - in.target).norm(), 1e-12);
}

TEST(TwoBoneIk, ClampsUnreachableTargets) {
  TwoBoneInput in;
  in.root = Vec3(0, 1, 0);
  in.middle = Vec3(0, 0.55, 0.05);
  in.end = Vec3(0, 0.1, 0);
  in.target = Vec3(0.2, -0.5, 0.1);
  const TwoBoneSolution s = solve_two_bone(in);
  EXPECT_FALSE(s.reached);
  const double a = (in.middle - in.root).norm(), b = (in.end - in.middle).norm();
  const Vec3 end = posed(in, s).second;
  EXPECT_NEAR((end - in.root).norm(), 0.999 * (a + b), 1e-12);
  EXPECT_GT((end - in.root).normalized().dot((in.target - in.root).normalized()), 1.0 - 1e-12);
}

TEST(TwoBoneIk, StraightChainBendsTowardsTheHint) {
  TwoBoneInput in;
  in.root = Vec3(0, 1, 0);
  in.middle = Vec3(0, 0.5, 0);
  in.end = Vec3(0, 0, 0);
  in.target = Vec3(0, 0.2, 0);
  // Forward (+Z) x down: the knee comes forward.
  in.hinge_hint = Vec3::UnitZ().cross(-Vec3::UnitY());
  const TwoBoneSolution s = solve_two_bone(in);
  const auto [middle, end] = posed(in, s);
  EXPECT_LT((end - in.target).norm(), 1e-12);
  EXPECT_GT(middle.z(), 0.1);
}

}  // namespace
}  // namespace kosei
