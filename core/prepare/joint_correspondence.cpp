// Joint correspondence: the torso and limb chains of two skeletons matched segment by segment,
// toes and the joints off the chains by name, and the bones linked along the chains.
#include "core/prepare/retarget.h"

#include <algorithm>
#include <array>
#include <limits>
#include <string>

#include "core/model/joint_names.h"
#include "core/prepare/chain_segments.h"

namespace kosei {

namespace retarget_detail {

// The joints from the waist (exclusive) down to `part`.
const std::vector<int>& chain(const BodyMap& map, BodyPart part) {
  return map.chains[static_cast<int>(part)];
}

// A limb from where its chain leaves the chain to the head down to its end.
Segment limb_segment(const BodyMap& map, BodyPart part) {
  const std::vector<int>& h = chain(map, BodyPart::Head);
  const std::vector<int>& c = chain(map, part);
  int anchor = map.joint(BodyPart::Waist);
  size_t first = 0;
  while (first + 1 < c.size() && first < h.size() && c[first] == h[first]) anchor = c[first++];
  return Segment{anchor, {c.begin() + static_cast<std::ptrdiff_t>(first), c.end() - 1}, c.back()};
}
}  // namespace retarget_detail

namespace {

using retarget_detail::chain;
using retarget_detail::kRequired;
using retarget_detail::limb_segment;
using retarget_detail::Segment;

constexpr std::array<BodyPart, 4> kLimbs = {BodyPart::LeftHand, BodyPart::RightHand,
                                            BodyPart::LeftFoot, BodyPart::RightFoot};

bool contains(const std::vector<int>& v, int j) {
  return std::find(v.begin(), v.end(), j) != v.end();
}

// "left_hand" -> "left hand", for messages.
std::string part_words(BodyPart part) {
  std::string s = body_part_name(part);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

// Errors unless the map has a waist and, below it, the head, both hands and both feet.
Status check_map(const Skeleton& s, const BodyMap& map, const std::string& which) {
  const auto valid = [&](int j) { return j >= 0 && j < s.joint_count(); };
  if (!valid(map.joint(BodyPart::Waist)))
    return Error{"", 0, "cannot retarget: the " + which + " skeleton has no waist"};
  for (BodyPart part : kRequired)
    if (!valid(map.joint(part)) || map.chains[static_cast<int>(part)].empty())
      return Error{"", 0, "cannot retarget: the " + which + " skeleton has no " + part_words(part)};
  return Ok{};
}

// True when the map's chest lies on the chain to the head, above the head.
bool has_chest(const BodyMap& map) {
  const int chest = map.joint(BodyPart::Chest);
  const std::vector<int>& h = chain(map, BodyPart::Head);
  return chest >= 0 && chest != h.back() && contains(h, chest);
}

// The torso as one segment from the waist to the head, or two split at the chest.
std::vector<Segment> torso_segments(const BodyMap& map, bool use_chest) {
  const std::vector<int>& h = chain(map, BodyPart::Head);
  const int waist = map.joint(BodyPart::Waist);
  if (!use_chest) return {Segment{waist, {h.begin(), h.end() - 1}, h.back()}};
  const int chest = map.joint(BodyPart::Chest);
  const auto at = std::find(h.begin(), h.end(), chest);
  return {Segment{waist, {h.begin(), at}, chest}, Segment{chest, {at + 1, h.end() - 1}, h.back()}};
}
// The midpoints of the interior joints' bones (each to the next joint of the segment) as fractions
// of the segment's rest length from its anchor.
std::vector<double> bone_midpoints(const Skeleton& s, const Segment& seg) {
  std::vector<double> at;  // rest length from the anchor to each interior joint, then the end
  double sum = 0.0;
  for (int j : seg.interior) at.push_back(sum += s.offsets[j].norm());
  at.push_back(sum += s.offsets[seg.end].norm());
  std::vector<double> mid;
  for (size_t i = 0; i + 1 < at.size(); ++i)
    mid.push_back(sum > 0.0 ? 0.5 * (at[i] + at[i + 1]) / sum : 0.0);
  return mid;
}

// An order-preserving matching pairing every entry of the shorter list with one of the longer,
// minimising the summed |a - b|. Per entry of `a`: its partner in `b`, or -1.
std::vector<int> match_in_order(const std::vector<double>& a, const std::vector<double>& b) {
  const bool flip = a.size() > b.size();
  const std::vector<double>& s = flip ? b : a;
  const std::vector<double>& l = flip ? a : b;
  const size_t n = s.size(), m = l.size();
  const double inf = std::numeric_limits<double>::infinity();
  // cost[i][k]: the best matching of the first i entries of s into the first k of l.
  std::vector<std::vector<double>> cost(n + 1, std::vector<double>(m + 1, inf));
  std::fill(cost[0].begin(), cost[0].end(), 0.0);
  for (size_t i = 1; i <= n; ++i)
    for (size_t k = i; k <= m; ++k)
      cost[i][k] = std::min(k > i ? cost[i][k - 1] : inf,
                            cost[i - 1][k - 1] + std::abs(s[i - 1] - l[k - 1]));
  std::vector<int> partner(a.size(), -1);
  for (size_t i = n, k = m; i > 0; --k) {
    if (k > i && cost[i][k] == cost[i][k - 1]) continue;
    if (flip)
      partner[k - 1] = static_cast<int>(i - 1);
    else
      partner[i - 1] = static_cast<int>(k - 1);
    --i;
  }
  return partner;
}

// The first child of `j` named as a toe, or -1.
int toe_of(const Skeleton& s, const std::vector<std::vector<int>>& children, int j) {
  for (int c : children[j])
    if (classify_joint_name(s.names[c]).kind == JointKind::Toe) return c;
  return -1;
}

// Per joint: on the chain to the waist, head, a hand or a foot.
std::vector<char> on_chains(const Skeleton& s, const BodyMap& map) {
  std::vector<char> on(static_cast<size_t>(s.joint_count()), 0);
  on[map.joint(BodyPart::Waist)] = 1;
  for (const std::vector<int>& c : map.chains)
    for (int j : c) on[j] = 1;
  return on;
}

// Sets bone_end along `seq` (joints in chain order): each matched joint points at the next one.
void link_bones(const std::vector<int>& seq, JointCorrespondence& out) {
  int previous = -1;
  for (int j : seq) {
    if (out.source[j] < 0) continue;
    if (previous >= 0) out.bone_end[previous] = j;
    previous = j;
  }
}

// Matches the joints off the chains by name where their parents correspond.
void match_by_name(const Skeleton& src, const BodyMap& smap, const Skeleton& ref,
                   const BodyMap& rmap, JointCorrespondence& out) {
  const std::vector<char> ref_on = on_chains(ref, rmap), src_on = on_chains(src, smap);
  std::vector<char> used(static_cast<size_t>(src.joint_count()), 0);
  for (int s : out.source)
    if (s >= 0) used[s] = 1;
  for (int r = 0; r < ref.joint_count(); ++r) {
    if (out.source[r] >= 0 || ref_on[r]) continue;
    const int s = src.find(ref.names[r]);
    if (s < 0 || used[s] || src_on[s]) continue;
    const int pr = ref.parents[r], ps = src.parents[s];
    if ((pr < 0) != (ps < 0) || (pr >= 0 && out.source[pr] != ps)) continue;
    out.source[r] = s;
    used[s] = 1;
  }
}

}  // namespace

bool joints_match_by_name(const Skeleton& motion, const Skeleton& reference) {
  if (motion.joint_count() != reference.joint_count()) return false;
  for (int j = 0; j < motion.joint_count(); ++j) {
    const int r = reference.find(motion.names[j]);
    if (r < 0) return false;
    const int p = motion.parents[j], rp = reference.parents[r];
    if ((p < 0) != (rp < 0)) return false;
    if (p >= 0 && reference.names[rp] != motion.names[p]) return false;
  }
  return true;
}

Result<JointCorrespondence> correspond_joints(const Skeleton& source, const BodyMap& source_map,
                                              const Skeleton& reference,
                                              const BodyMap& reference_map) {
  if (Status ok = check_map(source, source_map, "source"); !ok) return ok.error();
  if (Status ok = check_map(reference, reference_map, "reference"); !ok) return ok.error();
  JointCorrespondence out;
  out.source.assign(static_cast<size_t>(reference.joint_count()), -1);
  out.bone_end.assign(static_cast<size_t>(reference.joint_count()), -1);
  out.source[reference_map.joint(BodyPart::Waist)] = source_map.joint(BodyPart::Waist);

  const bool use_chest = has_chest(source_map) && has_chest(reference_map);
  std::vector<Segment> ref_segments = torso_segments(reference_map, use_chest);
  std::vector<Segment> src_segments = torso_segments(source_map, use_chest);
  for (BodyPart part : kLimbs) {
    ref_segments.push_back(limb_segment(reference_map, part));
    src_segments.push_back(limb_segment(source_map, part));
  }
  for (size_t i = 0; i < ref_segments.size(); ++i) {
    const Segment &r = ref_segments[i], &s = src_segments[i];
    out.source[r.end] = s.end;
    const std::vector<int> partner =
        match_in_order(bone_midpoints(reference, r), bone_midpoints(source, s));
    for (size_t k = 0; k < partner.size(); ++k)
      if (partner[k] >= 0) out.source[r.interior[k]] = s.interior[partner[k]];
  }
  const auto ref_children = reference.children(), src_children = source.children();
  for (BodyPart foot : {BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const int rt = toe_of(reference, ref_children, reference_map.joint(foot));
    const int st = toe_of(source, src_children, source_map.joint(foot));
    if (rt >= 0 && st >= 0 && out.source[rt] < 0) out.source[rt] = st;
  }
  match_by_name(source, source_map, reference, reference_map, out);

  link_bones(chain(reference_map, BodyPart::Head), out);
  for (BodyPart part : kLimbs) {
    const Segment seg = limb_segment(reference_map, part);
    std::vector<int> seq = seg.interior;
    seq.push_back(seg.end);
    link_bones(seq, out);
  }
  for (BodyPart foot : {BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const int f = reference_map.joint(foot);
    const int toe = toe_of(reference, ref_children, f);
    if (toe >= 0 && out.source[toe] >= 0) out.bone_end[f] = toe;
  }
  return out;
}

}  // namespace kosei
