#include "core/prepare/floor_alignment.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kosei {
namespace {

// Rest-pose (identity rotations) positions of every joint.
std::vector<Vec3> rest_positions(const Skeleton& s) {
  std::vector<Vec3> out(s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j)
    out[j] = s.parents[j] < 0 ? s.offsets[j] : Vec3(out[s.parents[j]] + s.offsets[j]);
  return out;
}

double chain_length(const Skeleton& s, const std::vector<int>& chain) {
  double sum = 0.0;
  for (int j : chain) sum += s.offsets[j].norm();
  return sum;
}

// Wraps an angle difference into [-pi, pi).
double wrap_angle(double a) {
  return a - 2.0 * kPi * std::floor((a + kPi) / (2.0 * kPi));
}

Vec3 on_floor(const Vec3& p) {
  return Vec3(p.x(), 0.0, p.z());
}

// Weiszfeld's iteration for the geometric median of floor points (y = 0), from their mean.
Vec3 geometric_median(const std::vector<Vec3>& points) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& p : points) m += p;
  m /= static_cast<double>(points.size());
  double spread = 0.0;
  for (const Vec3& p : points) spread = std::max(spread, (p - m).norm());
  const double eps = 1e-12 * (spread + 1.0);
  for (int it = 0; it < 200; ++it) {
    Vec3 num = Vec3::Zero();
    double den = 0.0;
    for (const Vec3& p : points) {
      const double d = (p - m).norm();
      if (d < eps) continue;  // a point on the estimate: skipping it keeps the iteration defined
      num += p / d;
      den += 1.0 / d;
    }
    if (den == 0.0) break;
    const Vec3 next = num / den;
    const double step = (next - m).norm();
    m = next;
    if (step < eps) break;
  }
  return m;
}

}  // namespace

std::optional<double> heading_of(const Vec3& direction) {
  if (direction.x() == 0.0 && direction.z() == 0.0) return std::nullopt;
  return std::atan2(direction.x(), direction.z());
}

std::optional<double> heading_from_hips(const Vec3& left_hip, const Vec3& right_hip) {
  const Vec3 left = left_hip - right_hip;
  const Vec3 flat = on_floor(left);
  if (!(flat.norm() > 1e-6 * left.norm())) return std::nullopt;
  return heading_of(flat.cross(Vec3::UnitY()));
}

std::array<int, 2> hip_joints(const Skeleton& s, const BodyMap& map) {
  const std::vector<int>& l = map.chains[static_cast<int>(BodyPart::LeftFoot)];
  const std::vector<int>& r = map.chains[static_cast<int>(BodyPart::RightFoot)];
  if (l.empty() || r.empty()) return {-1, -1};
  const std::vector<Vec3> rest = rest_positions(s);
  const double scale = std::max(chain_length(s, l), chain_length(s, r));
  for (size_t k = 0; k < std::min(l.size(), r.size()); ++k)
    if ((rest[l[k]] - rest[r[k]]).norm() > 1e-6 * scale) return {l[k], r[k]};
  return {-1, -1};
}

std::vector<double> body_headings(const Motion& motion, const BodyMap& map) {
  const int frames = motion.frame_count;
  std::vector<double> out(frames, 0.0);
  const std::array<int, 2> hips = hip_joints(motion.skeleton, map);
  if (hips[0] < 0) return out;
  std::vector<std::optional<double>> raw(frames);
  // Only the hips and their ancestors: the other joints' transforms are not needed.
  const std::vector<int> chain = with_ancestors(motion.skeleton, hips);
  std::vector<Transform> xf;
  for (int f = 0; f < frames; ++f) {
    world_transforms_of(motion, f, chain, xf);
    raw[f] = heading_from_hips(xf[hips[0]].translation, xf[hips[1]].translation);
  }
  const auto first =
      std::find_if(raw.begin(), raw.end(), [](const auto& h) { return h.has_value(); });
  double h = first == raw.end() ? 0.0 : **first;
  for (int f = 0; f < frames; ++f) {
    if (raw[f]) h += wrap_angle(*raw[f] - h);
    out[f] = h;
  }
  return out;
}

FloorPlacement floor_placement(const Motion& motion, const BodyMap& map, int first_frame,
                               int frame_count) {
  const int begin = std::max(0, first_frame);
  const int end = std::min(motion.frame_count, first_frame + std::max(0, frame_count));
  FloorPlacement out;
  if (begin >= end) return out;
  const std::array<int, 2> hips = hip_joints(motion.skeleton, map);
  const int waist = std::max(0, map.joint(BodyPart::Waist));
  std::vector<Vec3> feet;
  double s = 0.0, c = 0.0;
  const std::array<int, 3> used = {waist, std::max(0, hips[0]), std::max(0, hips[1])};
  const std::vector<int> chain = with_ancestors(motion.skeleton, used);
  std::vector<Transform> xf;
  for (int f = begin; f < end; ++f) {
    world_transforms_of(motion, f, chain, xf);
    feet.push_back(on_floor(xf[waist].translation));
    if (hips[0] < 0) continue;
    if (const auto h = heading_from_hips(xf[hips[0]].translation, xf[hips[1]].translation)) {
      s += std::sin(*h);
      c += std::cos(*h);
    }
  }
  out.heading = (s == 0.0 && c == 0.0) ? 0.0 : std::atan2(s, c);
  out.position = on_floor(geometric_median(feet));
  return out;
}

FloorPlacement start_placement(const Motion& motion, const BodyMap& map, double window_s) {
  const int frames = std::max(1, static_cast<int>(std::lround(window_s / motion.frame_time)));
  return floor_placement(motion, map, 0, frames);
}

Motion align_on_floor(Motion motion, const FloorPlacement& from, const FloorPlacement& to) {
  const Quat yaw = quat_axis_angle(Axis::Y, to.heading - from.heading);
  const Vec3 pivot = on_floor(from.position), target = on_floor(to.position);
  for (int f = 0; f < motion.frame_count; ++f) {
    const Vec3 p = motion.root_positions[f];
    motion.root_positions[f] = target + yaw * (p - pivot);
    motion.root_positions[f].y() =
        p.y();  // exact: the yaw keeps y up to rounding, this keeps it bit for bit
    if (motion.joint_count() > 0)
      motion.rotation(f, 0) = (yaw * motion.rotation(f, 0)).normalized();
  }
  return motion;
}

Motion align_start_on(Motion motion, const BodyMap& map, const FloorPlacement& reference,
                      double window_s) {
  const FloorPlacement from = start_placement(motion, map, window_s);
  return align_on_floor(std::move(motion), from, reference);
}

}  // namespace kosei
