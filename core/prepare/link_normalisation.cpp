#include "core/prepare/link_normalisation.h"

#include <algorithm>
#include <string>

namespace kosei {
namespace {

// `v` with length `length`; the zero vector stays zero (it has no direction).
Vec3 with_length(const Vec3& v, double length) {
  const double n = v.norm();
  return n == 0.0 ? Vec3::Zero() : Vec3(v * (length / n));
}

// For every joint of `s`, the index of the joint of the same name in `ref`.
Result<std::vector<int>> match_joints(const Skeleton& s, const Skeleton& ref) {
  std::vector<int> match(s.joint_count(), -1);
  for (int j = 0; j < s.joint_count(); ++j) {
    match[j] = ref.find(s.names[j]);
    if (match[j] < 0)
      return Error{"", 0,
                   "joint '" + s.names[j] +
                       "' of the motion has no counterpart in the reference "
                       "skeleton"};
    const int p = s.parents[j];
    const int expected = p < 0 ? -1 : match[p];
    if (ref.parents[match[j]] != expected) {
      const std::string own = p < 0 ? "no parent" : "parent '" + s.names[p] + "'";
      const std::string theirs = ref.parents[match[j]] < 0
                                     ? "no parent"
                                     : "parent '" + ref.names[ref.parents[match[j]]] + "'";
      return Error{"", 0,
                   "joint '" + s.names[j] + "' has " + own + " in the motion but " + theirs +
                       " in the reference skeleton"};
    }
  }
  if (ref.joint_count() != s.joint_count())
    return Error{"", 0,
                 "the reference skeleton has " + std::to_string(ref.joint_count()) +
                     " joints, the motion " + std::to_string(s.joint_count())};
  return match;
}

// The new offsets and translations: scaled by the leg ratio on the trajectory, elsewhere the
// reference length (offsets) or the bone's own scale factor (animated translations).
struct Rescale {
  std::vector<char> on_path;
  std::vector<double> length;  // reference bone length per joint of the motion
  std::vector<double> factor;  // reference length / own length (1 for a zero-length own bone)
  double ratio = 1.0;

  Vec3 offset(int j, const Vec3& v) const {
    return on_path[j] ? Vec3(v * ratio) : with_length(v, length[j]);
  }
  Vec3 translation(int j, const Vec3& v) const { return v * (on_path[j] ? ratio : factor[j]); }
};

}  // namespace

std::vector<int> root_to_waist(const Skeleton& s, const BodyMap& map) {
  if (s.joint_count() == 0) return {};
  const int waist = map.joint(BodyPart::Waist);
  if (waist < 0 || waist >= s.joint_count()) return {0};
  std::vector<int> path;
  for (int j = waist; j >= 0; j = s.parents[j]) path.push_back(j);
  std::reverse(path.begin(), path.end());
  return path;
}

double leg_length(const Skeleton& s, const BodyMap& map) {
  double sum = 0.0;
  for (BodyPart foot : {BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const std::vector<int>& chain = map.chains[static_cast<int>(foot)];
    if (chain.empty()) return 0.0;
    for (int j : chain) sum += s.offsets[j].norm();
  }
  return 0.5 * sum;
}

Result<Motion> normalise_link_lengths(Motion motion, const BodyMap& map, const Skeleton& reference,
                                      const BodyMap& reference_map) {
  Skeleton& s = motion.skeleton;
  Result<std::vector<int>> match = match_joints(s, reference);
  if (!match) return match.error();
  const double own_leg = leg_length(s, map), ref_leg = leg_length(reference, reference_map);
  if (!(own_leg > 0.0)) return Error{"", 0, "the motion's body map has no legs to measure"};
  if (!(ref_leg > 0.0)) return Error{"", 0, "the reference skeleton's body map has no legs"};

  const int joints = s.joint_count();
  Rescale rescale;
  rescale.ratio = ref_leg / own_leg;
  rescale.on_path.assign(joints, 0);
  for (int j : root_to_waist(s, map)) rescale.on_path[j] = 1;
  rescale.length.resize(joints);
  rescale.factor.resize(joints);
  for (int j = 0; j < joints; ++j) {
    const double own = s.offsets[j].norm();
    rescale.length[j] = reference.offsets[(*match)[j]].norm();
    rescale.factor[j] = own > 0.0 ? rescale.length[j] / own : 1.0;
  }

  for (int j = 0; j < joints; ++j) {
    s.offsets[j] = rescale.offset(j, s.offsets[j]);
    const auto& ref_site = reference.end_sites[(*match)[j]];
    if (s.end_sites[j] && ref_site) s.end_sites[j] = with_length(*s.end_sites[j], ref_site->norm());
  }
  for (Vec3& p : motion.root_positions) p *= rescale.ratio;
  for (size_t row = 0; row < motion.translations.size(); row += static_cast<size_t>(joints))
    for (int j = 0; j < joints; ++j)
      motion.translations[row + j] = rescale.translation(j, motion.translations[row + j]);
  return motion;
}

}  // namespace kosei
