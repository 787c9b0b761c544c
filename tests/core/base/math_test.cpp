#include "core/base/math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace kosei {
namespace {

TEST(Math, QuaternionConstructorIsWxyzAndStorageIsXyzw) {
  Quat q(0.1, 0.2, 0.3, 0.4);  // w, x, y, z
  EXPECT_DOUBLE_EQ(q.w(), 0.1);
  EXPECT_DOUBLE_EQ(q.coeffs()[0], 0.2);  // x first in storage, as in glTF
  EXPECT_DOUBLE_EQ(q.coeffs()[3], 0.1);
}

TEST(Math, CompositionAppliesChildFirst) {
  const Quat a = quat_axis_angle(Axis::Z, kPi / 2);
  const Quat b = quat_axis_angle(Axis::X, kPi / 2);
  // (a * b) v = a (b v): X-rotation of +Y gives +Z, then Z-rotation keeps +Z.
  const Vec3 v = (a * b) * Vec3::UnitY();
  EXPECT_NEAR((v - Vec3::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(Math, SlerpTakesShorterArcAndHitsEnds) {
  const Quat a = quat_axis_angle(Axis::Y, 0.3);
  const Quat b(-quat_axis_angle(Axis::Y, 1.1).coeffs());  // same rotation, other hemisphere
  EXPECT_NEAR(quat_angle_between(quat_slerp_shortest(a, b, 0.0), a), 0.0, 1e-7);
  EXPECT_NEAR(quat_angle_between(quat_slerp_shortest(a, b, 1.0), b), 0.0, 1e-7);
  EXPECT_NEAR(quat_angle_between(quat_slerp_shortest(a, b, 0.5), quat_axis_angle(Axis::Y, 0.7)),
              0.0, 1e-7);
  // Extrapolation continues along the same great circle.
  EXPECT_NEAR(quat_angle_between(quat_slerp_shortest(a, b, 1.5), quat_axis_angle(Axis::Y, 1.5)),
              0.0, 1e-7);
}

TEST(Math, SlerpOfNearlyEqualQuaternionsIsStable) {
  const Quat a = quat_axis_angle(Axis::X, 0.5);
  const Quat b = quat_axis_angle(Axis::X, 0.5 + 1e-9);
  const Quat m = quat_slerp_shortest(a, b, 0.5);
  EXPECT_TRUE(m.coeffs().allFinite());
  EXPECT_NEAR(m.norm(), 1.0, 1e-12);
}

TEST(Math, LogExpRoundTrip) {
  const Vec3 r(0.3, -1.2, 0.7);
  EXPECT_NEAR((quat_log(quat_exp(r)) - r).norm(), 0.0, 1e-12);
  EXPECT_NEAR(quat_log(Quat::Identity()).norm(), 0.0, 1e-15);
}

TEST(Math, LargestAngleIsTheMaximumOfTheAnglesBitForBit) {
  // Mostly rounding noise (a rotation against itself turned a little and back), with repeats,
  // then a real angle below a quarter turn (pair 2000) and one above (pair 3000).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::pair<Quat, Quat>> pairs;
  while (pairs.size() < 4000) {
    const Quat a = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Quat turn = quat_exp(Vec3(u(rng), u(rng), u(rng)) * 1e-3);
    pairs.push_back({a, ((a * turn).normalized() * turn.conjugate()).normalized()});
    if (pairs.size() % 13 == 0) pairs.push_back(pairs.back());
    if (pairs.size() == 2000) pairs.push_back({a, a * quat_axis_angle(Axis::X, 0.5)});
    if (pairs.size() == 3000) pairs.push_back({a, a * quat_axis_angle(Axis::Y, 2.5)});
  }
  pairs.push_back({Quat::Identity(), Quat::Identity()});
  for (size_t prefix : {size_t{1}, size_t{50}, size_t{2500}, pairs.size()}) {
    LargestAngle largest;
    double expected = 0.0;
    for (size_t i = 0; i < prefix; ++i) {
      largest.add(pairs[i].first, pairs[i].second);
      expected = std::max(expected, quat_angle_between(pairs[i].first, pairs[i].second));
    }
    EXPECT_EQ(largest.value(), expected) << prefix;
  }
  // Rounding noise alone: the maximum of the small angles, not zero.
  LargestAngle noise;
  double expected = 0.0;
  for (const auto& [a, b] : pairs)
    if (quat_angle_between(a, b) < 1e-6) {
      noise.add(a, b);
      expected = std::max(expected, quat_angle_between(a, b));
    }
  EXPECT_EQ(noise.value(), expected);
  EXPECT_GT(expected, 0.0);
}

}  // namespace
}  // namespace kosei
