#include "core/demo/leg_ik.h"

#include <algorithm>
#include <cmath>

namespace kosei {
namespace {

// Unit vector of v without its component along unit `axis`; `fallback` when that vanishes.
Vec3 perpendicular(const Vec3& v, const Vec3& axis, const Vec3& fallback) {
  const Vec3 p = v - v.dot(axis) * axis;
  return p.norm() > 1e-9 ? Vec3(p.normalized()) : fallback;
}

// Interior angle (radians) opposite side c of a triangle with sides a, b, c.
double interior_angle(double a, double b, double c) {
  return std::acos(std::clamp((a * a + b * b - c * c) / (2.0 * a * b), -1.0, 1.0));
}

}  // namespace

DemoLegPose solve_demo_leg(const DemoLegInput& in) {
  DemoLegPose out;
  const Vec3 to_ankle = in.ankle_target - in.hip;
  const double max_reach = 0.9999 * (in.thigh + in.shin);
  const double min_reach = std::abs(in.thigh - in.shin) + 1e-6;
  const double raw = to_ankle.norm();
  out.reached = raw <= max_reach && raw >= min_reach;
  const double reach = std::clamp(raw, min_reach, max_reach);
  const Vec3 dir = raw > 1e-12 ? Vec3(to_ankle / raw) : Vec3(-Vec3::UnitY());

  // Knee position: rotate from the hip-ankle line towards the knee's forward direction.
  const Vec3 any_forward = perpendicular(Vec3::UnitZ(), dir, Vec3::UnitX());
  const Vec3 forward = perpendicular(in.knee_forward, dir, any_forward);
  const double hip_angle = interior_angle(in.thigh, reach, in.shin);
  const Vec3 down = std::cos(hip_angle) * dir + std::sin(hip_angle) * forward;  // thigh direction

  // Thigh frame: local -Y along the thigh, local X the knee hinge (forward x down, as at rest
  // where +Z x -Y = +X), local Z completing a right-handed frame.
  const Vec3 y_axis = -down;
  const Vec3 x_axis = perpendicular(in.knee_forward, down, forward).cross(down).normalized();
  const Vec3 z_axis = x_axis.cross(y_axis);
  Eigen::Matrix3d thigh_world;
  thigh_world.col(0) = x_axis;
  thigh_world.col(1) = y_axis;
  thigh_world.col(2) = z_axis;
  const Quat thigh_world_q(thigh_world);

  // Knee flexion: pi minus the knee's interior angle, about +X (the shin swings backwards).
  const double flexion = kPi - interior_angle(in.thigh, in.shin, reach);
  out.thigh = (in.parent_world.conjugate() * thigh_world_q).normalized();
  out.shin = quat_axis_angle(Axis::X, flexion);
  out.foot = ((thigh_world_q * out.shin).conjugate() * in.foot_world).normalized();
  return out;
}

}  // namespace kosei
