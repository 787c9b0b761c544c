// The synthesis setup: which boundaries of the performers correspond, which list every joint
// follows, the joints matched by name and the decompositions checked against them.
#include "core/synthesis/synthesis.h"

#include <algorithm>
#include <cmath>

namespace kosei {
namespace {

// --- Correspondence ---

// Performer k's frame at every boundary of `seg` (TimelineSegmentation::stop_frames, repeats
// included), checked against its own boundary list.
Result<std::vector<int>> performer_boundaries(const Analysis& a, const TimelineSegmentation& seg,
                                              int k) {
  const int last = a.performers[k].motion.frame_count - 1;
  const size_t count = std::max<size_t>(seg.boundaries.position.size(), 2);
  if (seg.stop_frames.size() != a.performers.size() || seg.stop_frames[k].size() != count ||
      unique_stop_frames(seg.stop_frames[k], last) != seg.performer_frames[k])
    return Error{a.performers[k].name, 0,
                 "its stop frames do not follow the common segmentation; cannot blend"};
  return seg.stop_frames[k];
}

// The correspondence of one list: every performer's frames, consecutive boundaries that are equal
// for every performer merged, and the index of each frame among the performer's own list.
Result<CorrespondingBoundaries> correspond(const Analysis& a, const TimelineSegmentation& seg) {
  const int k_count = static_cast<int>(a.performers.size());
  std::vector<std::vector<int>> per(k_count);
  for (int k = 0; k < k_count; ++k) {
    auto u = performer_boundaries(a, seg, k);
    if (!u) return u.error();
    per[k] = std::move(u.value());
  }
  CorrespondingBoundaries c;
  c.performers = k_count;
  std::vector<int> row(k_count), previous;
  for (size_t b = 0; b < per[0].size(); ++b) {
    for (int k = 0; k < k_count; ++k) row[k] = per[k][b];
    if (row == previous) continue;
    c.frames.insert(c.frames.end(), row.begin(), row.end());
    for (int k = 0; k < k_count; ++k) {
      const std::vector<int>& own = seg.performer_frames[k];
      c.key_index.push_back(
          static_cast<int>(std::lower_bound(own.begin(), own.end(), row[k]) - own.begin()));
    }
    previous = row;
  }
  return c;
}

// Which list every joint of the reference uses: part_boundaries() with one marker list per body
// part (a list holding just the part's index) tells which part's list each joint follows.
std::vector<int> joint_lists(const PerformerAnalysis& ref, bool per_part) {
  const int joints = ref.motion.joint_count();
  std::vector<int> out(joints, 0);
  if (!per_part) return out;
  std::array<std::vector<int>, kBodyPartCount> markers;
  for (int p = 0; p < kBodyPartCount; ++p) markers[p] = {p};
  const JointBoundaries b = part_boundaries(ref.motion.skeleton, ref.map, markers);
  for (int j = 0; j < joints; ++j) {
    const int part = b.lists[b.list_of_joint[j]].front();
    for (size_t l = 0; l < kLimbParts.size(); ++l)
      if (part == static_cast<int>(kLimbParts[l])) out[j] = static_cast<int>(l) + 1;
  }
  return out;
}

// Matches every performer's joints to the reference's by name.
Status match_joints(const Analysis& a, SynthesisSetup& s) {
  const Skeleton& ref = a.performers[a.reference].motion.skeleton;
  const int joints = ref.joint_count();
  s.performer_joint.assign(static_cast<size_t>(s.performers) * joints, 0);
  for (int k = 0; k < s.performers; ++k) {
    const PerformerAnalysis& p = a.performers[k];
    if (p.motion.joint_count() != joints)
      return Error{p.name, 0,
                   "has " + std::to_string(p.motion.joint_count()) + " joints, the reference has " +
                       std::to_string(joints)};
    for (int j = 0; j < joints; ++j) {
      const int pj = p.motion.skeleton.find(ref.names[j]);
      if (pj < 0) return Error{p.name, 0, "has no joint '" + ref.names[j] + "' to blend"};
      s.performer_joint[static_cast<size_t>(k) * joints + j] = pj;
    }
  }
  return Ok{};
}

// Checks that every performer's keys of every joint sit at the frames of its list, and that the
// heading joints agree; fills the heading offsets.
Status check_decompositions(const Analysis& a, SynthesisSetup& s) {
  const int joints = static_cast<int>(s.list_of_joint.size());
  const Decomposition& ref = a.performers[a.reference].decomposition;
  s.heading_joint.assign(joints, 0);
  s.heading_offset.assign(static_cast<size_t>(s.performers) * joints, 0.0);
  for (int j = 0; j < joints; ++j) s.heading_joint[j] = ref.heading_joint[j];
  for (int k = 0; k < s.performers; ++k) {
    const PerformerAnalysis& p = a.performers[k];
    const Decomposition& d = p.decomposition;
    if (!validate_decomposition(d).ok() || d.frame_count != p.motion.frame_count)
      return Error{p.name, 0, "its decomposition does not match its motion"};
    for (int j = 0; j < joints; ++j) {
      const size_t kj = static_cast<size_t>(k) * joints + j;
      const int pj = s.performer_joint[kj];
      const int list = s.list_of_joint[j];
      const TimelineSegmentation& seg = list == 0 ? a.body : a.limbs[list - 1];
      const std::vector<int>& own = seg.performer_frames[k];
      const std::vector<BoundaryKey>& keys = d.keys[pj];
      bool same = keys.size() == own.size();
      for (size_t b = 0; same && b < own.size(); ++b) same = keys[b].frame == own[b];
      if (!same)
        return Error{p.name, 0,
                     "the stop poses of joint '" + p.motion.skeleton.names[pj] +
                         "' are not at its stop frames"};
      if (d.heading_joint[pj] != s.heading_joint[j])
        return Error{p.name, 0,
                     "joint '" + p.motion.skeleton.names[pj] +
                         "' is split into heading and tilt for one performer only"};
      if (s.heading_joint[j]) {
        const double gap = ref.keys[j].front().heading - keys.front().heading;
        s.heading_offset[kj] = 2.0 * kPi * std::round(gap / (2.0 * kPi));
      }
    }
  }
  return Ok{};
}

}  // namespace

// --- Setup ---

Result<SynthesisSetup> synthesis_setup(const Analysis& a) {
  SynthesisSetup s;
  s.performers = static_cast<int>(a.performers.size());
  s.reference = a.reference;
  if (s.performers < 2) return Error{"", 0, "synthesis needs at least two analysed performers"};
  const bool per_part = a.limbs.size() == kLimbParts.size();
  std::vector<const TimelineSegmentation*> segs = {&a.body};
  if (per_part)
    for (const TimelineSegmentation& l : a.limbs) segs.push_back(&l);
  for (const TimelineSegmentation* seg : segs) {
    auto c = correspond(a, *seg);
    if (!c) return c.error();
    s.lists.push_back(std::move(c.value()));
  }
  const PerformerAnalysis& ref = a.performers[a.reference];
  s.list_of_joint = joint_lists(ref, per_part);
  s.joints_of_list.resize(s.lists.size());
  for (int j = 0; j < ref.motion.joint_count(); ++j)
    s.joints_of_list[s.list_of_joint[j]].push_back(j);
  if (Status st = match_joints(a, s); !st) return st.error();
  if (Status st = check_decompositions(a, s); !st) return st.error();
  s.translations = !ref.motion.translations.empty();
  s.shape.performers = s.performers;
  s.shape.body_segments = s.lists[0].segment_count();
  for (size_t l = 1; l < s.lists.size(); ++l)
    s.shape.limb_segments.push_back(s.lists[l].segment_count());
  return s;
}

Result<RatioShape> ratio_shape(const Analysis& analysis) {
  auto s = synthesis_setup(analysis);
  if (!s) return s.error();
  return s->shape;
}

}  // namespace kosei
