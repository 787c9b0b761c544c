// The body map's search for its parts: the hierarchy's shape, the parts by joint names, then the
// missing ones by topology (waist, legs and feet, arms and hands, head), then the chest.
#include <algorithm>
#include <map>
#include <optional>
#include <utility>

#include "core/model/body_map_search.h"

namespace kosei::body_map_detail {
namespace {

constexpr BodyPart kHands[2] = {BodyPart::LeftHand, BodyPart::RightHand};
constexpr Side kSides[2] = {Side::Left, Side::Right};

}  // namespace

Topology analyse(const Skeleton& s) {
  const int n = s.joint_count();
  Topology t;
  t.children = s.children();
  t.depth.assign(n, 0);
  t.rest.assign(n, Vec3::Zero());
  for (int j = 0; j < n; ++j) {
    const int p = s.parents[j];
    t.rest[j] = p < 0 ? s.offsets[j] : Vec3(t.rest[p] + s.offsets[j]);
    if (p >= 0) t.depth[j] = t.depth[p] + 1;
  }
  t.size.assign(n, 1);
  std::vector<Vec3> sum = t.rest;
  t.shape.assign(n, 0);
  std::map<std::vector<int>, int> shape_ids;
  for (int j = n - 1; j >= 0; --j) {
    std::vector<int> key;
    for (int c : t.children[j]) key.push_back(t.shape[c]);
    std::sort(key.begin(), key.end());
    t.shape[j] =
        shape_ids.emplace(std::move(key), static_cast<int>(shape_ids.size())).first->second;
    if (j > 0) {
      t.size[s.parents[j]] += t.size[j];
      sum[s.parents[j]] += sum[j];
    }
  }
  t.centroid.resize(n);
  for (int j = 0; j < n; ++j) t.centroid[j] = sum[j] / t.size[j];
  if (n > 0) {
    Vec3 lo = t.rest[0], hi = t.rest[0];
    for (int j = 0; j < n; ++j) {
      const Vec3 site = t.rest[j] + s.end_sites[j].value_or(Vec3::Zero());
      lo = lo.cwiseMin(t.rest[j]).cwiseMin(site);
      hi = hi.cwiseMax(t.rest[j]).cwiseMax(site);
    }
    t.extent = (hi - lo).maxCoeff();
  }
  return t;
}

// True when `j` is `ancestor` or lies below it.
bool is_below(const Skeleton& s, int ancestor, int j) {
  for (int k = j; k >= 0; k = s.parents[k])
    if (k == ancestor) return true;
  return false;
}

namespace {

int common_ancestor(const Skeleton& s, int a, int b) {
  for (int k = a; k >= 0; k = s.parents[k])
    if (is_below(s, k, b)) return k;
  return -1;
}

}  // namespace

// The joints below `from` (exclusive) down to `to` (inclusive), root first; from the root
// (inclusive) when `from` is -1; empty when `to` is not below `from`.
std::vector<int> chain_between(const Skeleton& s, int from, int to) {
  std::vector<int> out;
  int k = to;
  for (; k >= 0 && k != from; k = s.parents[k]) out.push_back(k);
  if (k != from) return {};
  std::reverse(out.begin(), out.end());
  return out;
}

namespace {

// The child of `ancestor` on the way down to `j` (j strictly below ancestor), or -1.
int child_toward(const Skeleton& s, int ancestor, int j) {
  const std::vector<int> chain = chain_between(s, ancestor, j);
  return chain.empty() || ancestor < 0 ? -1 : chain.front();
}

// The shallowest joint of the given kind and side below `below` (anywhere when -1), or -1.
int shallowest(const Finder& f, JointKind kind, Side side, int below) {
  int best = -1;
  for (int j = 0; j < f.s.joint_count(); ++j) {
    if (f.names[j].kind != kind || f.names[j].side != side) continue;
    if (below >= 0 && (j == below || !is_below(f.s, below, j))) continue;
    if (best < 0 || f.t.depth[j] < f.t.depth[best]) best = j;
  }
  return best;
}

}  // namespace

void find_by_names(Finder& f) {
  const int waist = shallowest(f, JointKind::Waist, Side::None, -1);
  f.set(BodyPart::Waist, waist, kByNames);
  for (int i = 0; i < 2; ++i) {
    int hand = shallowest(f, JointKind::Hand, kSides[i], waist);
    if (hand < 0) hand = shallowest(f, JointKind::Wrist, kSides[i], waist);
    f.set(kHands[i], hand, kByNames);
    f.set(kFeet[i], shallowest(f, JointKind::Foot, kSides[i], waist), kByNames);
  }
  f.set(BodyPart::Head, shallowest(f, JointKind::Head, Side::None, waist), kByNames);
}

namespace {

// Two children of `j` with identical subtree shapes and at least `min_size` joints each: the
// largest such pair, the one furthest apart when sizes tie. Used for legs and arms.
std::optional<std::pair<int, int>> mirrored_children(const Topology& t, int j, int min_size) {
  std::optional<std::pair<int, int>> best;
  double best_gap = -1.0;
  const std::vector<int>& c = t.children[j];
  for (size_t a = 0; a < c.size(); ++a)
    for (size_t b = a + 1; b < c.size(); ++b) {
      if (t.shape[c[a]] != t.shape[c[b]] || t.size[c[a]] < min_size) continue;
      const double gap = (t.centroid[c[a]] - t.centroid[c[b]]).norm();
      if (!best || t.size[c[a]] > t.size[best->first] ||
          (t.size[c[a]] == t.size[best->first] && gap > best_gap)) {
        best = std::make_pair(c[a], c[b]);
        best_gap = gap;
      }
    }
  return best;
}

// Waist by topology: the shallowest joint with a pair of leg-like mirrored children and a third
// child (the spine).
int structural_waist(const Topology& t) {
  int best = -1;
  for (int j = 0; j < static_cast<int>(t.children.size()); ++j)
    if (t.children[j].size() >= 3 && mirrored_children(t, j, 2) &&
        (best < 0 || t.depth[j] < t.depth[best]))
      best = j;
  return best;
}

// The joints from `first` down the largest subtree at every branch, to a leaf.
std::vector<int> main_chain(const Topology& t, int first) {
  std::vector<int> chain{first};
  for (int c = first; !t.children[c].empty();) {
    int next = t.children[c].front();
    for (int k : t.children[c])
      if (t.size[k] > t.size[next]) next = k;
    chain.push_back(c = next);
  }
  return chain;
}

// The ankle of a leg that starts at `first`: the joint ending the later of the two longest bones
// (thigh and shin) along the main chain, so toes are never taken for the foot.
int ankle_of(const Skeleton& s, const Topology& t, int first) {
  const std::vector<int> chain = main_chain(t, first);
  std::vector<size_t> order(chain.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return s.offsets[chain[a]].norm() > s.offsets[chain[b]].norm();
  });
  return chain.size() < 2 ? first : chain[std::max(order[0], order[1])];
}

// The end of an unbranched chain starting at `first`: the first joint with no child or several.
int chain_end(const Topology& t, int first) {
  int j = first;
  while (t.children[j].size() == 1) j = t.children[j].front();
  return j;
}

// The side the names give to a limb: the first named side from its end up to `first`.
Side named_side(const Finder& f, int first, int end) {
  for (int k = end; k >= 0; k = f.s.parents[k]) {
    if (f.names[k].side != Side::None) return f.names[k].side;
    if (k == first) break;
  }
  return Side::None;
}

// The body's left direction in the rest pose: up (+Y) x facing, where the facing is where the toes
// point (the feet's main chains), +Z when they say nothing.
Vec3 rest_left(const Finder& f, const std::array<int, 2>& feet) {
  Vec3 facing = Vec3::Zero();
  for (int foot : feet) {
    if (foot < 0) continue;
    const int tip = main_chain(f.t, foot).back();
    const Vec3 end = f.t.rest[tip] + f.s.end_sites[tip].value_or(Vec3::Zero());
    facing += end - f.t.rest[foot];
  }
  facing.y() = 0.0;
  if (facing.norm() <= 1e-6 * f.t.extent) facing = Vec3::UnitZ();
  return Vec3::UnitY().cross(facing.normalized());
}

// Orders a pair of limb ends (with their first joints) as {left, right}: by names, else by the
// rest-pose position along `left`. Returns {-1, -1} when neither decides.
std::array<int, 2> order_sides(const Finder& f, std::array<int, 2> first, std::array<int, 2> end,
                               const Vec3& left) {
  const Side a = named_side(f, first[0], end[0]);
  const Side b = named_side(f, first[1], end[1]);
  if (a == Side::Left || b == Side::Right) return {end[0], end[1]};
  if (a == Side::Right || b == Side::Left) return {end[1], end[0]};
  const double d = (f.t.rest[end[0]] - f.t.rest[end[1]]).dot(left);
  if (std::abs(d) <= 1e-9 * (1.0 + f.t.extent)) return {-1, -1};
  return d > 0 ? std::array<int, 2>{end[0], end[1]} : std::array<int, 2>{end[1], end[0]};
}

// Fills the missing parts of a left/right pair from topology, keeping the ones already found.
void fill_pair(Finder& f, const BodyPart (&parts)[2], std::array<int, 2> sided) {
  const int known_l = f.get(parts[0]), known_r = f.get(parts[1]);
  if (known_l >= 0 && known_r >= 0) return;
  const int known = known_l >= 0 ? known_l : known_r;
  if (known >= 0 && (known == sided[0] || known == sided[1])) {
    // One side was named: the other is the remaining end, whatever the geometry says.
    const int other = known == sided[0] ? sided[1] : sided[0];
    if (!f.used(other)) f.set(parts[known_l >= 0 ? 1 : 0], other, kByTopology);
    return;
  }
  for (int i = 0; i < 2; ++i)
    if (f.get(parts[i]) < 0 && sided[i] >= 0 && !f.used(sided[i]))
      f.set(parts[i], sided[i], kByTopology);
}

void find_feet_by_topology(Finder& f, int waist) {
  const auto legs = mirrored_children(f.t, waist, 2);
  if (!legs) return;
  const std::array<int, 2> first{legs->first, legs->second};
  const std::array<int, 2> ankles{ankle_of(f.s, f.t, first[0]), ankle_of(f.s, f.t, first[1])};
  fill_pair(f, kFeet, order_sides(f, first, ankles, rest_left(f, ankles)));
}

// The joint the arms branch from: where the named hands meet, else the shallowest joint below the
// waist (on the way to the head when it is known) with a mirrored pair of arm-like children.
int arm_branch(const Finder& f, int waist) {
  const int lh = f.get(BodyPart::LeftHand), rh = f.get(BodyPart::RightHand);
  if (lh >= 0 && rh >= 0) return common_ancestor(f.s, lh, rh);
  const int head = f.get(BodyPart::Head);
  int best = -1;
  for (int j = 0; j < f.s.joint_count(); ++j) {
    if (j == waist || !is_below(f.s, waist, j) || (head >= 0 && !is_below(f.s, j, head))) continue;
    if (mirrored_children(f.t, j, 3) && (best < 0 || f.t.depth[j] < f.t.depth[best])) best = j;
  }
  return best;
}

void find_upper_body_by_topology(Finder& f, int waist) {
  const int branch = arm_branch(f, waist);
  if (branch < 0 || branch == waist) return;
  std::array<int, 2> first{-1, -1};
  const int lh = f.get(BodyPart::LeftHand), rh = f.get(BodyPart::RightHand);
  if (lh >= 0 && rh >= 0) {
    first = {child_toward(f.s, branch, lh), child_toward(f.s, branch, rh)};
  } else if (const auto arms = mirrored_children(f.t, branch, 3)) {
    first = {arms->first, arms->second};
    const std::array<int, 2> hands{chain_end(f.t, first[0]), chain_end(f.t, first[1])};
    const std::array<int, 2> feet{f.get(BodyPart::LeftFoot), f.get(BodyPart::RightFoot)};
    fill_pair(f, kHands, order_sides(f, first, hands, rest_left(f, feet)));
  }
  if (f.get(BodyPart::Head) >= 0) return;
  int neck = -1;
  for (int c : f.t.children[branch])
    if (c != first[0] && c != first[1] && (neck < 0 || f.t.size[c] > f.t.size[neck])) neck = c;
  if (neck >= 0 && !f.used(chain_end(f.t, neck)))
    f.set(BodyPart::Head, chain_end(f.t, neck), kByTopology);
}

}  // namespace

void find_by_topology(Finder& f) {
  if (f.s.joint_count() == 0) return;
  if (f.get(BodyPart::Waist) < 0) {
    const int lf = f.get(BodyPart::LeftFoot), rf = f.get(BodyPart::RightFoot);
    int waist = lf >= 0 && rf >= 0 ? common_ancestor(f.s, lf, rf) : structural_waist(f.t);
    if (waist == lf || waist == rf) waist = -1;
    f.set(BodyPart::Waist, waist, kByTopology);
  }
  const int waist = f.get(BodyPart::Waist);
  if (waist < 0) return;
  find_feet_by_topology(f, waist);
  find_upper_body_by_topology(f, waist);
}

// Chest: the joint just below the first neck joint on the way to the head, else where the arms
// branch off the spine.
void find_chest(Finder& f) {
  const int waist = f.get(BodyPart::Waist), head = f.get(BodyPart::Head);
  if (waist < 0) return;
  const std::vector<int> path = head >= 0 ? chain_between(f.s, waist, head) : std::vector<int>{};
  for (size_t k = 1; k < path.size(); ++k)
    if (f.names[path[k]].kind == JointKind::Neck) {
      const bool named = f.names[path[k - 1]].kind == JointKind::Spine;
      f.set(BodyPart::Chest, path[k - 1], named ? kByNames : kByTopology);
      return;
    }
  const int branch = arm_branch(f, waist);
  if (branch >= 0 && branch != waist && is_below(f.s, waist, branch) &&
      (head < 0 || (branch != head && is_below(f.s, branch, head))))
    f.set(BodyPart::Chest, branch, kByTopology);
}

}  // namespace kosei::body_map_detail
