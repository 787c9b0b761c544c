// Euler decomposition: the six Tait-Bryan orders against hand-written matrices, exact
// recomposition, gimbal lock, two- and one-axis layouts, and continuity across wraps.
#include "core/base/euler.h"

#include <gtest/gtest.h>

#include <random>

namespace kosei {
namespace {

using Matrix = Eigen::Matrix3d;

// Elementary rotations written out entry by entry (column vectors, right-handed).
Matrix rx(double a) {
  Matrix m;
  m << 1, 0, 0,                      //
      0, std::cos(a), -std::sin(a),  //
      0, std::sin(a), std::cos(a);
  return m;
}
Matrix ry(double a) {
  Matrix m;
  m << std::cos(a), 0, std::sin(a),  //
      0, 1, 0,                       //
      -std::sin(a), 0, std::cos(a);
  return m;
}
Matrix rz(double a) {
  Matrix m;
  m << std::cos(a), -std::sin(a), 0,  //
      std::sin(a), std::cos(a), 0,    //
      0, 0, 1;
  return m;
}

struct Order {
  const char* name;
  EulerAxes axes;
  Matrix (*expected)(double, double, double);  // R_first(a) * R_second(b) * R_third(c)
};

const Order kOrders[] = {
    {"XYZ",
     {Axis::X, Axis::Y, Axis::Z},
     [](double a, double b, double c) { return Matrix(rx(a) * ry(b) * rz(c)); }},
    {"XZY",
     {Axis::X, Axis::Z, Axis::Y},
     [](double a, double b, double c) { return Matrix(rx(a) * rz(b) * ry(c)); }},
    {"YXZ",
     {Axis::Y, Axis::X, Axis::Z},
     [](double a, double b, double c) { return Matrix(ry(a) * rx(b) * rz(c)); }},
    {"YZX",
     {Axis::Y, Axis::Z, Axis::X},
     [](double a, double b, double c) { return Matrix(ry(a) * rz(b) * rx(c)); }},
    {"ZXY",
     {Axis::Z, Axis::X, Axis::Y},
     [](double a, double b, double c) { return Matrix(rz(a) * rx(b) * ry(c)); }},
    {"ZYX",
     {Axis::Z, Axis::Y, Axis::X},
     [](double a, double b, double c) { return Matrix(rz(a) * ry(b) * rx(c)); }},
};

Quat compose(const EulerAxes& axes, const EulerAngles& angles, int count = 3) {
  return quat_from_euler(axes, angles, count);
}

TEST(Euler, AllSixOrdersMatchHandWrittenMatrices) {
  const EulerAngles angles = {deg_to_rad(30), deg_to_rad(-40), deg_to_rad(70)};
  for (const Order& o : kOrders) {
    const Matrix expected = o.expected(angles[0], angles[1], angles[2]);
    // The convention of core/base/math.h: intrinsic, composed in the order listed.
    EXPECT_LT((compose(o.axes, angles).toRotationMatrix() - expected).norm(), 1e-14) << o.name;
    // Decomposing the hand-written matrix returns the angles it was built from.
    const EulerAngles got = euler_from_quat(Quat(expected), o.axes, 3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], angles[i], 1e-12) << o.name << " angle " << i;
  }
}

TEST(Euler, DecomposeThenComposeIsIdentityOnRandomRotations) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (const Order& o : kOrders) {
    for (int trial = 0; trial < 2000; ++trial) {
      const Quat q = Quat(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      const EulerAngles a = euler_from_quat(q, o.axes, 3);
      ASSERT_LT(quat_angle_between(compose(o.axes, a), q), 1e-7) << o.name;
      EXPECT_LE(std::abs(a[0]), kPi);
      EXPECT_LE(std::abs(a[1]), kPi / 2);
      EXPECT_LE(std::abs(a[2]), kPi);
      // The matrix difference is a tighter measure than the angle (acos loses half the digits).
      EXPECT_LT((compose(o.axes, a).toRotationMatrix() - q.toRotationMatrix()).norm(), 1e-13);
    }
  }
}

TEST(Euler, GimbalLockRecomposesExactly) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const Order& o : kOrders) {
    for (double middle : {kPi / 2, -kPi / 2, kPi / 2 - 1e-10, -kPi / 2 + 1e-8}) {
      for (int trial = 0; trial < 50; ++trial) {
        const Matrix m = o.expected(angle(rng), middle, angle(rng));
        const EulerAngles a = euler_from_quat(Quat(m), o.axes, 3);
        EXPECT_LT((compose(o.axes, a).toRotationMatrix() - m).norm(), 1e-9) << o.name;
        EXPECT_NEAR(a[1], middle, 1e-7) << o.name;
        EXPECT_TRUE(std::isfinite(a[0]) && std::isfinite(a[2]));
      }
    }
  }
}

TEST(Euler, ContinuityKeepsTheFirstAngleAtGimbalLock) {
  // At exact gimbal lock only a0 + a2 (or a0 - a2) is defined; the previous a0 is kept.
  const Order& o = kOrders[4];  // ZXY
  const Matrix m = o.expected(deg_to_rad(40), kPi / 2, deg_to_rad(10));
  const EulerAngles previous = {deg_to_rad(35), deg_to_rad(88), deg_to_rad(14)};
  const EulerAngles a = euler_from_quat_near(Quat(m), o.axes, 3, previous);
  EXPECT_NEAR(a[0], previous[0], 1e-9);
  EXPECT_NEAR(a[1], kPi / 2, 1e-9);
  EXPECT_NEAR(a[2], deg_to_rad(15), 1e-9);
  EXPECT_LT((compose(o.axes, a).toRotationMatrix() - m).norm(), 1e-9);
}

TEST(Euler, TwoAndOneAxisLayoutsAreExactForTheirRotations) {
  for (const Order& o : kOrders) {
    const EulerAngles two = {deg_to_rad(-120), deg_to_rad(75), 0.0};
    const EulerAngles got = euler_from_quat(compose(o.axes, two, 2), o.axes, 2);
    EXPECT_NEAR(got[0], two[0], 1e-12) << o.name;
    EXPECT_NEAR(got[1], two[1], 1e-12) << o.name;
    EXPECT_EQ(got[2], 0.0);
    // Two axes cannot express everything; the middle angle may exceed 90 degrees here.
    const EulerAngles wide = {deg_to_rad(20), deg_to_rad(150), 0.0};
    const EulerAngles got_wide = euler_from_quat(compose(o.axes, wide, 2), o.axes, 2);
    EXPECT_NEAR(got_wide[1], wide[1], 1e-12) << o.name;
    for (double deg : {0.0, 37.0, -179.0, 180.0}) {
      const EulerAngles one = {deg_to_rad(deg), 0.0, 0.0};
      const EulerAngles g = euler_from_quat(compose(o.axes, one, 1), o.axes, 1);
      EXPECT_NEAR(std::remainder(g[0] - one[0], 2 * kPi), 0.0, 1e-12) << o.name << " " << deg;
      EXPECT_LE(std::abs(g[0]), kPi + 1e-15);
    }
  }
}

TEST(Euler, ContinuityAcrossTheHalfTurnWrap) {
  // A joint turning about its first axis from 150 to 250 degrees: the principal decomposition
  // jumps from +180 to -180; the continuous one keeps counting.
  for (const Order& o : kOrders) {
    EulerAngles previous = {0, 0, 0};
    for (int deg = 150; deg <= 250; deg += 2) {
      const EulerAngles truth = {deg_to_rad(deg), deg_to_rad(10), deg_to_rad(-20)};
      const EulerAngles a = euler_from_quat_near(compose(o.axes, truth), o.axes, 3, previous);
      if (deg > 150) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], truth[i], 1e-9) << o.name << " " << deg;
      }
      previous = a;
    }
  }
}

TEST(Euler, ContinuityChoosesTheFlippedSolutionWhenTheMiddleAnglePassesNinety) {
  // The middle angle going 60 -> 120 degrees: the principal solution turns into
  // (a + 180, 180 - b, c + 180) beyond 90; the continuous one follows the true angles.
  for (const Order& o : kOrders) {
    EulerAngles previous = {deg_to_rad(5), deg_to_rad(60), deg_to_rad(-5)};
    for (int deg = 60; deg <= 120; deg += 3) {
      const EulerAngles truth = {deg_to_rad(5), deg_to_rad(deg), deg_to_rad(-5)};
      const EulerAngles a = euler_from_quat_near(compose(o.axes, truth), o.axes, 3, previous);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], truth[i], 1e-7) << o.name << " " << deg;
      EXPECT_LT(quat_angle_between(compose(o.axes, a), compose(o.axes, truth)), 1e-7);
      previous = a;
    }
  }
}

TEST(Euler, ClosestIsEquivalentAndWithinHalfATurnOfThePrevious) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> wide(-20.0, 20.0);
  std::normal_distribution<double> normal;
  for (const Order& o : kOrders) {
    for (int trial = 0; trial < 500; ++trial) {
      const Quat q = Quat(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
      const EulerAngles previous = {wide(rng), wide(rng), wide(rng)};
      const EulerAngles a = euler_closest(euler_from_quat(q, o.axes, 3), previous, 3);
      EXPECT_LT((compose(o.axes, a).toRotationMatrix() - q.toRotationMatrix()).norm(), 1e-12);
      for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(a[i] - previous[i]), kPi + 1e-12);
    }
  }
  // The flipped set wins when it is nearer: (10, 100, 20) degrees written as (-170, 80, -160).
  const EulerAngles principal = {deg_to_rad(-170), deg_to_rad(80), deg_to_rad(-160)};
  const EulerAngles near = {deg_to_rad(12), deg_to_rad(95), deg_to_rad(18)};
  const EulerAngles a = euler_closest(principal, near, 3);
  EXPECT_NEAR(rad_to_deg(a[0]), 10, 1e-12);
  EXPECT_NEAR(rad_to_deg(a[1]), 100, 1e-12);
  EXPECT_NEAR(rad_to_deg(a[2]), 20, 1e-12);
}

}  // namespace
}  // namespace kosei
