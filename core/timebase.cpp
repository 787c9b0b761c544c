#include "core/timebase.h"

#include <algorithm>
#include <cmath>

namespace kosei {
namespace {

// Relative tolerance for "this is the input's own rate" and for snapping a sample time onto an
// input frame (so that t = k * dt lands exactly on frame k despite rounding).
constexpr double kSameTime = 1e-9;

// Where continuous time `t` falls between input frames: frames f0 <= f1 and weight w of f1.
struct Bracket {
  int f0 = 0;
  int f1 = 0;
  double w = 0.0;
};

Bracket bracket(const Motion& m, double t) {
  const int last = m.frame_count - 1;
  double u = std::clamp(t / m.frame_time, 0.0, static_cast<double>(last));
  if (const double r = std::round(u); std::abs(u - r) <= kSameTime * std::max(1.0, u)) u = r;
  Bracket b;
  b.f0 = std::min(static_cast<int>(std::floor(u)), last);
  b.f1 = std::min(b.f0 + 1, last);
  b.w = b.f1 == b.f0 ? 0.0 : u - b.f0;
  return b;
}

Vec3 lerp(const Vec3& a, const Vec3& b, double w) {
  return a + (b - a) * w;
}

}  // namespace

double normalise_frame_time(double frame_time) {
  if (!(frame_time > 0.0) || !std::isfinite(frame_time)) return frame_time;
  const double rate = 1.0 / frame_time;
  const double nearest = std::round(rate);
  if (nearest < 1.0 || std::abs(rate - nearest) > 0.0005 * nearest) return frame_time;
  return 1.0 / nearest;
}

void sample_pose(const Motion& m, double t, std::vector<Quat>& pose, Vec3& root,
                 std::vector<Vec3>* translations) {
  const int joints = m.joint_count();
  pose.resize(joints);
  if (translations != nullptr && m.translations.empty()) translations->clear();
  if (m.frame_count < 1) {
    std::fill(pose.begin(), pose.end(), Quat::Identity());
    root = joints > 0 ? m.skeleton.offsets[0] : Vec3::Zero();
    return;
  }
  const Bracket b = bracket(m, std::isfinite(t) ? t : 0.0);
  const auto p0 = m.pose(b.f0);
  const auto p1 = m.pose(b.f1);
  for (int j = 0; j < joints; ++j)
    pose[j] = b.w == 0.0 ? p0[j] : quat_slerp_shortest(p0[j], p1[j], b.w);
  root = b.w == 0.0 ? m.root_positions[b.f0]
                    : lerp(m.root_positions[b.f0], m.root_positions[b.f1], b.w);
  if (translations == nullptr || m.translations.empty()) return;
  translations->resize(joints);
  const size_t row0 = static_cast<size_t>(b.f0) * joints;
  const size_t row1 = static_cast<size_t>(b.f1) * joints;
  for (int j = 0; j < joints; ++j)
    (*translations)[j] = lerp(m.translations[row0 + j], m.translations[row1 + j], b.w);
}

Motion resample(const Motion& motion, double fps) {
  const double dt = 1.0 / fps;
  if (!(fps > 0.0) || !std::isfinite(fps) || motion.frame_count < 1) return motion;  // precondition
  if (std::abs(dt - motion.frame_time) <= kSameTime * motion.frame_time) return motion;
  const double steps = motion.duration() / dt;
  const int count = static_cast<int>(std::floor(steps + kSameTime * std::max(1.0, steps))) + 1;

  Motion out;
  out.skeleton = motion.skeleton;
  out.frame_time = dt;
  out.resize(count, !motion.translations.empty());
  std::vector<Quat> pose;
  std::vector<Vec3> translations;
  const int joints = motion.joint_count();
  for (int f = 0; f < count; ++f) {
    sample_pose(motion, f * dt, pose, out.root_positions[f], &translations);
    std::copy(pose.begin(), pose.end(), out.pose(f).begin());
    if (!translations.empty())
      std::copy(translations.begin(), translations.end(),
                out.translations.begin() + static_cast<std::ptrdiff_t>(f) * joints);
  }
  return out;
}

}  // namespace kosei
