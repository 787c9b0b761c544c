// Math conventions used everywhere in kosei (written down once, tested in tests/math_test.cpp).
//
// * Scalars are double. Vec3 is Eigen::Vector3d, Quat is Eigen::Quaterniond.
// * Quaternions: Eigen's constructor takes (w, x, y, z); Eigen *stores* x, y, z, w, which is also
//   glTF's order. Never pass a raw coefficient array between the two without naming the order.
// * Rotations act on column vectors: v' = q * v. Composition q_parent * q_child applies the child
//   first. A joint's world rotation is the product of its ancestors' local rotations, root first.
// * Coordinates are right-handed with Y up (the BVH convention). Lengths are in file units
//   (the Motion records no unit; glTF export converts to metres).
// * Euler angles follow BVH: the rotation channels of a joint are intrinsic rotations composed in
//   the order listed, R = R_c1(a1) * R_c2(a2) * R_c3(a3). Angles are radians in memory and degrees
//   only in files.
// * Quaternions have a double cover: compare rotations with |dot|, flip before blending.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>

namespace kosei {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kPi = std::numbers::pi;
inline double deg_to_rad(double d) {
  return d * (kPi / 180.0);
}
inline double rad_to_deg(double r) {
  return r * (180.0 / kPi);
}

enum class Axis : int { X = 0, Y = 1, Z = 2 };

inline Vec3 axis_vector(Axis a) {
  return Vec3::Unit(static_cast<int>(a));
}

inline Quat quat_identity() {
  return Quat::Identity();
}

// Rotation by `angle` radians about the unit axis `a`.
inline Quat quat_axis_angle(Axis a, double angle) {
  return Quat(Eigen::AngleAxisd(angle, axis_vector(a)));
}

inline double quat_dot(const Quat& a, const Quat& b) {
  return a.coeffs().dot(b.coeffs());
}

// The angle (radians, in [0, pi]) of the rotation taking a to b, independent of sign. Computed
// from the relative rotation with atan2, accurate to rounding even for tiny angles (acos of the
// dot product would lose half the digits there).
inline double quat_angle_between(const Quat& a, const Quat& b) {
  const Quat r = a.conjugate() * b;
  return 2.0 * std::atan2(r.vec().norm(), std::abs(r.w()));
}

// Returns q or -q, whichever lies on the same hemisphere as `reference` (dot >= 0).
inline Quat quat_same_hemisphere(const Quat& q, const Quat& reference) {
  return quat_dot(q, reference) < 0.0 ? Quat(-q.coeffs()) : q;
}

// Spherical interpolation along the shorter arc; t may lie outside [0, 1] (extrapolation).
// Falls back to normalised lerp for tiny angles, where sin(theta) loses precision.
inline Quat quat_slerp_shortest(const Quat& a, const Quat& b_in, double t) {
  const Quat b = quat_same_hemisphere(b_in, a);
  const double d = std::min(1.0, quat_dot(a, b));
  const double theta = std::acos(d);
  if (theta < 1e-6) {
    Quat r(a.coeffs() * (1.0 - t) + b.coeffs() * t);
    return r.normalized();
  }
  const double s = std::sin(theta);
  const double wa = std::sin((1.0 - t) * theta) / s;
  const double wb = std::sin(t * theta) / s;
  Quat r(a.coeffs() * wa + b.coeffs() * wb);
  return r.normalized();
}

// Exponential/logarithm maps between unit quaternions and rotation vectors (axis * angle).
inline Vec3 quat_log(const Quat& q_in) {
  const Quat q = q_in.w() < 0.0 ? Quat(-q_in.coeffs()) : q_in;
  const double vn = q.vec().norm();
  if (vn < 1e-12) return 2.0 * q.vec();
  return q.vec() * (2.0 * std::atan2(vn, q.w()) / vn);
}
inline Quat quat_exp(const Vec3& r) {
  const double angle = r.norm();
  if (angle < 1e-12) return Quat(1.0, 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z()).normalized();
  return Quat(Eigen::AngleAxisd(angle, r / angle));
}

// Rotation built from intrinsic Euler angles (radians) about `axes`, composed in the order given.
// `count` (0 to 3) says how many leading entries are used.
inline Quat quat_from_euler(const std::array<Axis, 3>& axes, const std::array<double, 3>& angles,
                            int count) {
  Quat q = Quat::Identity();
  for (int i = 0; i < count; ++i) q = q * quat_axis_angle(axes[i], angles[i]);
  return q;
}

}  // namespace kosei
