#include "core/base/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace kosei {

namespace {

// The angle (radians, [0, pi]) between the bone directions u and v of a chain whose root and end
// are `reach` apart, for bone lengths a and b: pi minus the interior angle at the middle joint.
double bend_for_reach(double a, double b, double reach) {
  const double c = (a * a + b * b - reach * reach) / (2.0 * a * b);
  return kPi - std::acos(std::clamp(c, -1.0, 1.0));
}

// The angle between vectors u and v, accurate for small and large angles.
double angle_between(const Vec3& u, const Vec3& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// The rotation taking direction `from` to direction `to` about their common perpendicular (the
// identity for a vanishing vector; half a turn about any perpendicular for opposite ones).
Quat minimal_rotation(const Vec3& from, const Vec3& to) {
  if (from.norm() < 1e-300 || to.norm() < 1e-300) return Quat::Identity();
  return Quat::FromTwoVectors(from, to);
}

}  // namespace

TwoBoneSolution solve_two_bone(const TwoBoneInput& in) {
  TwoBoneSolution out;
  const Vec3 u = in.middle - in.root, v = in.end - in.middle;
  const double a = u.norm(), b = v.norm();
  const Vec3 axis = u.cross(v);
  if (axis.norm() > 1e-9 * std::max(a * b, 1e-300)) {
    out.hinge = axis.normalized();
  } else {
    // Straight chain: the hint, made perpendicular to the chain.
    const Vec3 dir = a > 0.0 ? Vec3(u / a) : Vec3::UnitY();
    const Vec3 h = in.hinge_hint - in.hinge_hint.dot(dir) * dir;
    out.hinge = h.norm() > 1e-12 ? Vec3(h.normalized()) : Vec3(dir.unitOrthogonal());
  }
  const double distance = (in.target - in.root).norm();
  const double lo = std::abs(a - b), hi = in.max_reach * (a + b);
  out.reached = distance >= lo && distance <= hi;
  const double reach = std::clamp(distance, lo, std::max(lo, hi));
  out.bend_angle = a > 0.0 && b > 0.0 ? bend_for_reach(a, b, reach) : 0.0;
  const double current = angle_between(u, v);
  out.bend = Quat(Eigen::AngleAxisd(out.bend_angle - current, out.hinge));
  const Vec3 bent_end = in.middle + out.bend * v;
  out.swing =
      distance > 0.0 ? minimal_rotation(bent_end - in.root, in.target - in.root) : Quat::Identity();
  return out;
}

}  // namespace kosei
