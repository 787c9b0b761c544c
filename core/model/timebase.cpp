#include "core/model/timebase.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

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

// Per joint, the slerp arcs from input frame `from` to the next: remade only when a sample falls
// between other frames, so the outputs of an upsampling that share an input interval share the
// arcs' acos and sin (slerp_on() of an arc is quat_slerp_shortest(), bit for bit).
struct ArcCache {
  std::vector<SlerpArc> arcs;
  int from = -1;
};

// The rotations of every joint at `b` into `pose` (joint_count entries).
void sample_rotations(const Motion& m, const Bracket& b, std::span<Quat> pose, ArcCache& cache) {
  const auto p0 = m.pose(b.f0);
  if (b.w == 0.0) {
    std::copy(p0.begin(), p0.end(), pose.begin());
    return;
  }
  const auto p1 = m.pose(b.f1);
  if (cache.from != b.f0) {
    cache.arcs.resize(p0.size());
    for (size_t j = 0; j < p0.size(); ++j) cache.arcs[j] = slerp_arc(p0[j], p1[j]);
    cache.from = b.f0;
  }
  for (size_t j = 0; j < p0.size(); ++j) pose[j] = slerp_on(cache.arcs[j], b.w);
}

// The root position at `b`, and the animated joint translations into `translations`
// (joint_count entries) when the motion has them.
void sample_translations(const Motion& m, const Bracket& b, Vec3& root,
                         std::span<Vec3> translations) {
  root = b.w == 0.0 ? m.root_positions[b.f0]
                    : lerp(m.root_positions[b.f0], m.root_positions[b.f1], b.w);
  if (m.translations.empty()) return;
  const size_t joints = translations.size();
  const size_t row0 = static_cast<size_t>(b.f0) * joints;
  const size_t row1 = static_cast<size_t>(b.f1) * joints;
  for (size_t j = 0; j < joints; ++j)
    translations[j] = lerp(m.translations[row0 + j], m.translations[row1 + j], b.w);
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
  ArcCache arcs;
  sample_rotations(m, b, pose, arcs);
  if (translations == nullptr || m.translations.empty()) {
    sample_translations(m, b, root, {});
    return;
  }
  translations->resize(joints);
  sample_translations(m, b, root, *translations);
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
  const auto joints = static_cast<size_t>(motion.joint_count());
  ArcCache arcs;
  for (int f = 0; f < count; ++f) {
    const Bracket b = bracket(motion, f * dt);  // as sample_pose(motion, f * dt, ...)
    sample_rotations(motion, b, out.pose(f), arcs);
    const std::span<Vec3> translations =
        out.translations.empty()
            ? std::span<Vec3>()
            : std::span<Vec3>(out.translations.data() + static_cast<size_t>(f) * joints, joints);
    sample_translations(motion, b, out.root_positions[f], translations);
  }
  return out;
}

}  // namespace kosei
