#include "core/prepare/retarget.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "core/model/joint_names.h"
#include "core/prepare/chain_segments.h"
#include "core/prepare/link_normalisation.h"

namespace kosei {
namespace {

using retarget_detail::chain;
using retarget_detail::kRequired;
using retarget_detail::limb_segment;
using retarget_detail::Segment;

// --- Retargeting, frame by frame ----------------------------------------------------------------

// How a reference joint gets its world rotation (see retarget.h): unmatched, framed by two limbs,
// along its bone, along its tip, or following its source joint.
enum class Rule { Rest, Framed, Bone, Tip, Follow };

constexpr int kNoTip = -2, kEndSiteTip = -1;

// The tip of joint j: its End Site (kEndSiteTip) when it has a non-zero one, else its only child
// when that has a non-zero offset and `allowed` says so, else kNoTip.
template <typename Allowed>
int tip_of(const Skeleton& s, const std::vector<std::vector<int>>& children, int j,
           const Allowed& allowed) {
  if (s.end_sites[j] && s.end_sites[j]->norm() > 0.0) return kEndSiteTip;
  if (children[j].size() == 1 && s.offsets[children[j][0]].norm() > 0.0 && allowed(children[j][0]))
    return children[j][0];
  return kNoTip;
}

// The joints that frame a joint with two limbs (the waist with the legs, the chest with the
// arms): its bone points at `up`, its left-right axis runs from `right` to `left`.
struct Framing {
  int up = -1, left = -1, right = -1;
};

// Everything about the reference's joints that does not change from frame to frame.
struct Plan {
  JointCorrespondence map;
  std::vector<Rule> rule;
  std::vector<int> ref_tip, src_tip;  // Rule::Tip: child index or kEndSiteTip
  std::vector<int> follow_from;       // nearest matched ancestor, or -1
  std::vector<char> identical;        // same name and rest offset: translations copied
  std::vector<Framing> framing;       // Rule::Framed
  std::vector<int> trajectory;        // root_to_waist of the reference
  int waist = -1;
  double ratio = 1.0;
};

// The first joint of `seq` with a source joint, or -1.
int first_matched(const std::vector<int>& seq, const JointCorrespondence& map) {
  for (int j : seq)
    if (map.source[j] >= 0) return j;
  return -1;
}

// The first matched joints of a limb segment (its interior, then its end).
int first_matched(const Segment& seg, const JointCorrespondence& map) {
  std::vector<int> seq = seg.interior;
  seq.push_back(seg.end);
  return first_matched(seq, map);
}

// Frames the waist by its legs and, when both arms leave the spine at one matched joint with a
// bone, that joint by the arms.
void frame_joints(const BodyMap& rmap, Plan& p) {
  const JointCorrespondence& map = p.map;
  p.framing[p.waist] = {first_matched(chain(rmap, BodyPart::Head), map),
                        first_matched(limb_segment(rmap, BodyPart::LeftFoot), map),
                        first_matched(limb_segment(rmap, BodyPart::RightFoot), map)};
  const Segment left = limb_segment(rmap, BodyPart::LeftHand);
  const Segment right = limb_segment(rmap, BodyPart::RightHand);
  const int a = left.anchor;
  if (a == right.anchor && a != p.waist && map.source[a] >= 0 && map.bone_end[a] >= 0) {
    p.framing[a] = {map.bone_end[a], first_matched(left, map), first_matched(right, map)};
    p.rule[a] = Rule::Framed;
  }
}

// The plan of retargeting `src` onto `ref` with the correspondence `map`.
Plan make_plan(const Skeleton& src, const Skeleton& ref, const BodyMap& rmap,
               JointCorrespondence map) {
  Plan p;
  const int n = ref.joint_count();
  const auto ref_children = ref.children(), src_children = src.children();
  p.waist = rmap.joint(BodyPart::Waist);
  p.trajectory = root_to_waist(ref, rmap);
  std::vector<char> tip_allowed(static_cast<size_t>(n), 0);
  for (BodyPart part : kRequired) tip_allowed[rmap.joint(part)] = 1;
  for (int r = 0; r < n; ++r)
    if (map.source[r] >= 0 && classify_joint_name(ref.names[r]).kind == JointKind::Toe)
      tip_allowed[r] = 1;
  p.rule.assign(n, Rule::Rest);
  p.ref_tip.assign(n, kNoTip);
  p.src_tip.assign(n, kNoTip);
  p.follow_from.assign(n, -1);
  p.identical.assign(n, 0);
  for (int r = 0; r < n; ++r) {
    const int s = map.source[r];
    if (ref.parents[r] >= 0) {
      const int parent = ref.parents[r];
      p.follow_from[r] = map.source[parent] >= 0 ? parent : p.follow_from[parent];
    }
    if (s < 0) continue;
    p.identical[r] = ref.names[r] == src.names[s] && ref.offsets[r] == src.offsets[s];
    if (r == p.waist) {
      p.rule[r] = Rule::Framed;
    } else if (map.bone_end[r] >= 0) {
      p.rule[r] = Rule::Bone;
    } else {
      p.rule[r] = Rule::Follow;
      if (!tip_allowed[r]) continue;
      p.ref_tip[r] = tip_of(ref, ref_children, r, [&](int c) { return map.source[c] < 0; });
      p.src_tip[r] = tip_of(src, src_children, s, [](int) { return true; });
      if (p.ref_tip[r] != kNoTip && p.src_tip[r] != kNoTip) p.rule[r] = Rule::Tip;
    }
  }
  p.map = std::move(map);
  p.framing.assign(n, Framing{});
  frame_joints(rmap, p);
  return p;
}

// The rotation whose Y axis is `up` and whose X axis is the part of `lateral` orthogonal to it;
// nullopt when either is degenerate.
std::optional<Quat> body_frame(const Vec3& up, const Vec3& lateral) {
  const double nu = up.norm();
  if (!(nu > 0.0)) return std::nullopt;
  const Vec3 y = up / nu;
  Vec3 x = lateral - lateral.dot(y) * y;
  const double nx = x.norm();
  if (!(nx > 1e-9 * lateral.norm()) || !(nx > 0.0)) return std::nullopt;
  x /= nx;
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = x.cross(y);
  return Quat(m).normalized();
}

// The smallest rotation taking direction `from` onto direction `to` (identity when either is 0).
Quat swing(const Vec3& from, const Vec3& to) {
  if (!(from.norm() > 0.0) || !(to.norm() > 0.0)) return Quat::Identity();
  return Quat::FromTwoVectors(from, to).normalized();
}

// Retargets one frame after another; frame 0 first, which calibrates the alignments.
class Retargeter {
 public:
  Retargeter(const Motion& source, Plan plan, Motion& out)
      : src_(source), plan_(std::move(plan)), out_(out) {
    const size_t n = static_cast<size_t>(out.joint_count());
    align_.assign(n, Quat::Identity());
    world_.assign(n, Quat::Identity());
    last_.assign(n, Quat::Identity());
  }

  // Retargets frame f (frames in increasing order, starting at 0).
  Status frame(int f) {
    world_transforms(src_, f, src_world_);
    copy_translations(f);
    for (int r = 0; r < out_.joint_count(); ++r) {
      Status s = rotate(f, r);
      if (!s) return s;
      const int parent = out_.skeleton.parents[r];
      out_.rotation(f, r) =
          plan_.rule[r] == Rule::Rest
              ? Quat::Identity()
              : (parent < 0 ? world_[r] : Quat(world_[parent].conjugate() * world_[r]))
                    .normalized();
    }
    place_waist(f);
    return Ok{};
  }

 private:
  const JointCorrespondence& map() const { return plan_.map; }
  Vec3 src_position(int s) const { return src_world_[s].translation; }

  // The source's translations of the joints identical in both skeletons.
  void copy_translations(int f) {
    if (plan_.identical[0]) out_.root_positions[f] = src_.root_positions[f];
    if (out_.translations.empty()) return;
    const size_t base = static_cast<size_t>(f) * out_.joint_count();
    for (int r = 1; r < out_.joint_count(); ++r)
      if (plan_.identical[r])
        out_.translations[base + r] = src_.local_translation(f, map().source[r]);
  }

  // The output's vector from joint `from` down to its descendant `to` in from's frame, through
  // joints that keep their rest rotation.
  Vec3 local_path(int f, int from, int to) const {
    Vec3 v = Vec3::Zero();
    for (int k = to; k != from; k = out_.skeleton.parents[k]) v += out_.local_translation(f, k);
    return v;
  }

  // The reference's bone or tip of joint r (in r's frame) and the source's (in world space).
  std::pair<Vec3, Vec3> bone(int f, int r) const {
    const int s = map().source[r];
    if (plan_.rule[r] == Rule::Bone) {
      const int end = map().bone_end[r];
      return {local_path(f, r, end), src_position(map().source[end]) - src_position(s)};
    }
    const int rt = plan_.ref_tip[r], st = plan_.src_tip[r];
    const Vec3 v = rt == kEndSiteTip ? *out_.skeleton.end_sites[r] : out_.local_translation(f, rt);
    const Vec3 d = st == kEndSiteTip ? Vec3(src_world_[s].rotation * *src_.skeleton.end_sites[s])
                                     : Vec3(src_position(st) - src_position(s));
    return {v, d};
  }

  // Sets world_[r] by the joint's rule; on frame 0 also its alignment.
  Status rotate(int f, int r) {
    const int parent = out_.skeleton.parents[r];
    const int s = map().source[r];
    switch (plan_.rule[r]) {
      case Rule::Rest:
        world_[r] = parent < 0 ? Quat::Identity() : world_[parent];
        return Ok{};
      case Rule::Framed:
        return rotate_framed(f, r, parent);
      case Rule::Bone:
      case Rule::Tip: {
        const auto [v, d] = bone(f, r);
        const Quat& ws = src_world_[s].rotation;
        if (f == 0) {
          if (!(v.norm() > 0.0) || !(d.norm() > 0.0)) {
            plan_.rule[r] = Rule::Follow;
            return rotate(f, r);
          }
          // The alignment of the nearest matched ancestor, then the smallest swing onto the bone.
          const Quat q0 = ws * inherited_alignment(r);
          align_[r] = (ws.conjugate() * swing(q0 * v, d) * q0).normalized();
        }
        const Quat q = ws * align_[r];
        world_[r] = (swing(q * v, d) * q).normalized();
        return Ok{};
      }
      case Rule::Follow: {
        if (f == 0) align_[r] = inherited_alignment(r);
        world_[r] = (src_world_[s].rotation * align_[r]).normalized();
        return Ok{};
      }
    }
    return Ok{};
  }

  // The alignment of the nearest matched ancestor of r (identity when there is none).
  Quat inherited_alignment(int r) const {
    const int from = plan_.follow_from[r];
    return from >= 0 ? align_[from] : Quat::Identity();
  }

  // A framed joint: the frame of its bone and its limbs' left-right axis is the source's.
  Status rotate_framed(int f, int r, int parent) {
    const Framing& k = plan_.framing[r];
    const int s = map().source[r];
    const auto source_of = [&](int j) { return src_position(map().source[j]); };
    const Vec3 up_ref = local_path(f, r, k.up);
    const Vec3 up_src = source_of(k.up) - src_position(s);
    const std::optional<Quat> ref_frame =
        body_frame(up_ref, local_path(f, r, k.left) - local_path(f, r, k.right));
    const std::optional<Quat> src_frame =
        body_frame(up_src, source_of(k.left) - source_of(k.right));
    if (!ref_frame && r == plan_.waist)
      return Error{"", 0,
                   "cannot retarget: the reference skeleton's hips have no left-right extent"};
    if (ref_frame && src_frame) {
      world_[r] = (*src_frame * ref_frame->conjugate()).normalized();
    } else {
      // Degenerate on this frame: keep the last twist, follow the bone.
      const Quat last = f == 0 ? (parent < 0 ? Quat::Identity() : world_[parent]) : last_[r];
      world_[r] = (swing(last * up_ref, up_src) * last).normalized();
    }
    last_[r] = world_[r];
    if (f == 0) align_[r] = (src_world_[s].rotation.conjugate() * world_[r]).normalized();
    return Ok{};
  }

  // Puts the waist at the source waist's position scaled by the leg ratio.
  void place_waist(int f) {
    const Vec3 target = plan_.ratio * src_position(map().source[plan_.waist]);
    const std::vector<int>& path = plan_.trajectory;
    if (path.back() == 0) {
      out_.root_positions[f] = target;
      return;
    }
    Vec3 p = out_.root_positions[f], parent_p = p;
    Quat w = out_.rotation(f, 0), parent_w = w;
    for (size_t i = 1; i < path.size(); ++i) {
      parent_p = p;
      parent_w = w;
      p = p + w * out_.local_translation(f, path[i]);
      w = w * out_.rotation(f, path[i]);
    }
    const Vec3 miss = target - p;
    const int waist = path.back();
    if (!out_.translations.empty() && out_.skeleton.has_position_channels(waist))
      out_.translations[static_cast<size_t>(f) * out_.joint_count() + waist] +=
          parent_w.conjugate() * miss;
    else
      out_.root_positions[f] += miss;
  }

  const Motion& src_;
  Plan plan_;
  Motion& out_;
  std::vector<Transform> src_world_;
  std::vector<Quat> align_;  // per reference joint: its constant alignment, set on frame 0
  std::vector<Quat> world_;  // per reference joint: its world rotation on the current frame
  std::vector<Quat> last_;   // per framed joint: its world rotation on the previous frame
};

// True when a joint other than the root has position channels (Motion::translations is used).
bool any_joint_translated(const Skeleton& s) {
  for (int j = 1; j < s.joint_count(); ++j)
    if (s.has_position_channels(j)) return true;
  return false;
}

}  // namespace

Result<Motion> retarget(const Motion& motion, const BodyMap& map, const Skeleton& reference,
                        const BodyMap& reference_map) {
  if (std::string bad = problem_of(validate_motion(motion)); !bad.empty())
    return Error{"", 0, "cannot retarget: " + bad};
  if (std::string bad = problem_of(validate_skeleton(reference)); !bad.empty())
    return Error{"", 0, "cannot retarget onto the reference skeleton: " + bad};
  Result<JointCorrespondence> c = correspond_joints(motion.skeleton, map, reference, reference_map);
  if (!c) return c.error();
  const double own_leg = leg_length(motion.skeleton, map);
  const double ref_leg = leg_length(reference, reference_map);
  if (!(own_leg > 0.0) || !(ref_leg > 0.0))
    return Error{"", 0, "cannot retarget: a skeleton has legs of zero length"};
  Plan plan = make_plan(motion.skeleton, reference, reference_map, std::move(c.value()));
  plan.ratio = ref_leg / own_leg;

  Motion out;
  out.skeleton = reference;
  out.frame_time = motion.frame_time;
  out.resize(motion.frame_count, any_joint_translated(reference));
  Retargeter retargeter(motion, std::move(plan), out);
  for (int f = 0; f < motion.frame_count; ++f)
    if (Status s = retargeter.frame(f); !s) return s.error();
  return out;
}

}  // namespace kosei
