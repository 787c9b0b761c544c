#include "core/math.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace kosei
