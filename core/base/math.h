// Math conventions used everywhere in kosei (written down once, tested in
// tests/core/base/math_test.cpp).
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

// The running maximum of quat_angle_between() over pairs of rotations, bit for bit equal to
// std::max over them, with the atan2 computed only for pairs that may beat the maximum so far. A
// pair is skipped when |vec| * |w|max < |vec|max * |w| * (1 - 1e-9) for the relative rotation
// (vec, w) and the maximum's (vec, w)max, while the maximum is at most a quarter turn and its
// |vec| is a normal number (above 1e-200): its ratio |vec| / |w| is then below the maximum's by
// a relative 1e-9 (less the products' rounding, ~1e-16), so its angle is smaller by more than a
// relative 5e-10 (atan has slope >= 1/2 on [0, 1]), far beyond atan2's error of an ulp or two.
// A pair equal to the maximum's (v, w) is skipped too (same inputs, same atan2). For measuring
// reconstruction errors, where nearly every angle is rounding noise at or below the largest one.
class LargestAngle {
 public:
  void add(const Quat& a, const Quat& b) {
    const Quat r = a.conjugate() * b;  // as quat_angle_between(a, b)
    const double v = r.vec().norm(), w = std::abs(r.w());
    if (v == max_v_ && w == max_w_) return;
    if (max_v_ > 1e-200 && max_v_ <= max_w_ && v * max_w_ < max_v_ * w * (1.0 - 1e-9)) return;
    const double angle = 2.0 * std::atan2(v, w);
    if (angle > angle_) {
      angle_ = angle;
      max_v_ = v;
      max_w_ = w;
    }
  }
  double value() const { return angle_; }

 private:
  double angle_ = 0.0;
  double max_v_ = 0.0, max_w_ = 1.0;  // |vec| and |w| of the pair giving angle_
};

// Returns q or -q, whichever lies on the same hemisphere as `reference` (dot >= 0).
inline Quat quat_same_hemisphere(const Quat& q, const Quat& reference) {
  return quat_dot(q, reference) < 0.0 ? Quat(-q.coeffs()) : q;
}

// The part of quat_slerp_shortest(a, b, t) that does not depend on t: `b` moved onto a's
// hemisphere, the angle between them and its sine. Interpolating many t along one arc with
// slerp_on() saves an acos and a sin per t and gives the same bits as quat_slerp_shortest().
struct SlerpArc {
  Quat a = Quat::Identity();
  Quat b = Quat::Identity();
  double theta = 0.0;      // acos of the clamped dot product
  double sin_theta = 0.0;  // sin(theta); 0 on the normalised-lerp path (theta < 1e-6)
};

inline SlerpArc slerp_arc(const Quat& a, const Quat& b_in) {
  SlerpArc arc;
  arc.a = a;
  arc.b = quat_same_hemisphere(b_in, a);
  arc.theta = std::acos(std::min(1.0, quat_dot(a, arc.b)));
  if (arc.theta >= 1e-6) arc.sin_theta = std::sin(arc.theta);
  return arc;
}

// The point at t on `arc`; see quat_slerp_shortest().
inline Quat slerp_on(const SlerpArc& arc, double t) {
  if (arc.theta < 1e-6) {
    Quat r(arc.a.coeffs() * (1.0 - t) + arc.b.coeffs() * t);
    return r.normalized();
  }
  const double wa = std::sin((1.0 - t) * arc.theta) / arc.sin_theta;
  const double wb = std::sin(t * arc.theta) / arc.sin_theta;
  Quat r(arc.a.coeffs() * wa + arc.b.coeffs() * wb);
  return r.normalized();
}

// Spherical interpolation along the shorter arc; t may lie outside [0, 1] (extrapolation).
// Falls back to normalised lerp for tiny angles, where sin(theta) loses precision.
inline Quat quat_slerp_shortest(const Quat& a, const Quat& b_in, double t) {
  return slerp_on(slerp_arc(a, b_in), t);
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
