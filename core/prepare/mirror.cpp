#include "core/prepare/mirror.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "core/model/joint_names.h"

namespace kosei {
namespace {

// Reflection across the plane through the origin with unit normal n: p - 2 (n.p) n. Exact for a
// coordinate axis (one component negated), so mirroring twice gives the input back bit for bit.
Vec3 reflect(const Vec3& p, const Vec3& n) {
  return p - 2.0 * n.dot(p) * n;
}

// M R M for the reflection M: the rotation (w, v) becomes (w, -M v).
Quat reflect(const Quat& q, const Vec3& n) {
  const Vec3 v = -reflect(q.vec(), n);
  return Quat(q.w(), v.x(), v.y(), v.z());
}

// World positions of the rest pose (identity rotations, rest offsets).
std::vector<Vec3> rest_positions(const Skeleton& s) {
  std::vector<Vec3> out(s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j)
    out[j] = s.parents[j] < 0 ? s.offsets[j] : Vec3(out[s.parents[j]] + s.offsets[j]);
  return out;
}

// Sum of left-minus-right positions along two limb chains, from where they part to the shorter
// one's end; zero when a chain is missing.
Vec3 chain_difference(const std::vector<Vec3>& pos, const std::vector<int>& left,
                      const std::vector<int>& right) {
  Vec3 d = Vec3::Zero();
  const size_t n = std::min(left.size(), right.size());
  for (size_t k = 0; k < n; ++k)
    if (left[k] != right[k]) d += pos[left[k]] - pos[right[k]];
  return d;
}

// The body's left direction at the given positions: the legs' and arms' left-right directions
// added with equal weight, vertical component removed. Zero when no pair exists or the
// direction is mostly vertical (the pose is not upright).
Vec3 left_direction(const std::vector<Vec3>& pos, const BodyMap& map) {
  Vec3 sum = Vec3::Zero();
  const auto& c = map.chains;
  for (const Vec3& d : {chain_difference(pos, c[static_cast<int>(BodyPart::LeftFoot)],
                                         c[static_cast<int>(BodyPart::RightFoot)]),
                        chain_difference(pos, c[static_cast<int>(BodyPart::LeftHand)],
                                         c[static_cast<int>(BodyPart::RightHand)])})
    if (d.norm() > 0.0) sum += d.normalized();
  Vec3 horizontal = sum;
  horizontal.y() = 0.0;
  if (sum.norm() == 0.0 || horizontal.norm() < 0.5 * sum.norm()) return Vec3::Zero();
  return horizontal.normalized();
}

bool chains_fit(const Motion& motion, const BodyMap& map) {
  for (const auto& chain : map.chains)
    for (int j : chain)
      if (j < 0 || j >= motion.joint_count()) return false;
  return true;
}

// `n` snapped to the nearest coordinate axis when within 10 degrees of it.
Vec3 snap_to_axis(const Vec3& n) {
  const double cos10 = std::cos(deg_to_rad(10.0));
  for (int k = 0; k < 3; ++k)
    if (std::abs(n[k]) >= cos10) return Vec3::Unit(k) * (n[k] > 0.0 ? 1.0 : -1.0);
  return n;
}

// map.mirror_partner, repaired if it does not fit the skeleton (identity for a missing table).
std::vector<int> partners(const Skeleton& s, const BodyMap& map) {
  std::vector<int> p = map.mirror_partner;
  if (p.size() != static_cast<size_t>(s.joint_count())) p.clear();
  make_partners_consistent(s, p);
  return p;
}

}  // namespace

// The rest pose decides; a rest pose that is not upright (BVH files whose local frames follow the
// bones) is replaced by the first frame.
Vec3 sagittal_normal(const Motion& motion, const BodyMap& map) {
  if (!chains_fit(motion, map)) return Vec3::UnitX();
  Vec3 left = left_direction(rest_positions(motion.skeleton), map);
  if (left.norm() == 0.0 && motion.frame_count > 0)
    left = left_direction(world_positions(motion, 0), map);
  if (left.norm() == 0.0) return Vec3::UnitX();
  return snap_to_axis(left);
}

Motion mirror_motion(Motion motion, const BodyMap& map, const Vec3& normal) {
  const Vec3 n = normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3(Vec3::UnitX());
  Skeleton& s = motion.skeleton;
  const std::vector<int> partner = partners(s, map);
  const int joints = motion.joint_count();
  const std::vector<Vec3> offsets = s.offsets;
  const std::vector<std::optional<Vec3>> end_sites = s.end_sites;
  for (int j = 0; j < joints; ++j) {
    const int p = partner[j];
    s.offsets[j] = reflect(offsets[p], n);
    s.end_sites[j].reset();
    if (end_sites[p]) s.end_sites[j] = reflect(*end_sites[p], n);
  }
  // Joint j takes its partner's data, so each frame's row goes through a copy.
  std::vector<Quat> rotations(static_cast<size_t>(joints));
  std::vector<Vec3> translations(motion.translations.empty() ? 0 : static_cast<size_t>(joints));
  for (int f = 0; f < motion.frame_count; ++f) {
    motion.root_positions[f] = reflect(motion.root_positions[f], n);
    const auto row = static_cast<std::ptrdiff_t>(f) * joints;
    const auto rotation_row = motion.rotations.begin() + row;
    for (int j = 0; j < joints; ++j) rotations[j] = reflect(rotation_row[partner[j]], n);
    std::copy(rotations.begin(), rotations.end(), rotation_row);
    if (translations.empty()) continue;
    const auto translation_row = motion.translations.begin() + row;
    for (int j = 0; j < joints; ++j) translations[j] = reflect(translation_row[partner[j]], n);
    std::copy(translations.begin(), translations.end(), translation_row);
  }
  return motion;
}

Motion mirror_motion(Motion motion, const BodyMap& map) {
  const Vec3 normal = sagittal_normal(motion, map);
  return mirror_motion(std::move(motion), map, normal);
}

}  // namespace kosei
