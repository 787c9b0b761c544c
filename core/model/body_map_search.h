// Internal to the body map (body_map*.cpp): the hierarchy's shape, the parts found so far, and
// the searches by names, by topology and for mirror partners.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "core/model/body_map.h"
#include "core/model/joint_names.h"
#include "core/model/skeleton.h"

namespace kosei::body_map_detail {

// How a part was found, from best to worst; BodyMap::method reports the worst one used.
enum Level : int { kNone = -1, kByNames = 0, kByTopology = 1, kByOverride = 2 };

constexpr int idx(BodyPart p) {
  return static_cast<int>(p);
}
constexpr BodyPart kFeet[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};

// The shape of the hierarchy, used when names say nothing.
struct Topology {
  std::vector<std::vector<int>> children;
  std::vector<int> depth;
  std::vector<int> size;       // joints in the subtree, the joint included
  std::vector<int> shape;      // equal ids <=> identical subtree shapes
  std::vector<Vec3> rest;      // rest-pose (identity rotations) world positions
  std::vector<Vec3> centroid;  // mean rest position of the subtree
  double extent = 0.0;         // largest side of the rest-pose bounding box (End Sites included)
};

// The body parts found so far, with how each was found.
struct Finder {
  const Skeleton& s;
  Topology t;
  std::vector<JointName> names;
  std::array<int, kBodyPartCount> joint{-1, -1, -1, -1, -1, -1, -1};
  std::array<Level, kBodyPartCount> level{kNone, kNone, kNone, kNone, kNone, kNone, kNone};

  int get(BodyPart p) const { return joint[idx(p)]; }
  void set(BodyPart p, int j, Level how) {
    joint[idx(p)] = j;
    level[idx(p)] = j < 0 ? kNone : how;
  }
  bool used(int j) const {
    return j >= 0 && std::find(joint.begin(), joint.end(), j) != joint.end();
  }
};

// The shape of the hierarchy of `s` (body_part_search.cpp).
Topology analyse(const Skeleton& s);

// True when `j` is `ancestor` or lies below it.
bool is_below(const Skeleton& s, int ancestor, int j);

// The joints below `from` (exclusive) down to `to` (inclusive), root first; from the root
// (inclusive) when `from` is -1; empty when `to` is not below `from`.
std::vector<int> chain_between(const Skeleton& s, int from, int to);

// The searches for the body parts, in this order (body_part_search.cpp).
void find_by_names(Finder& f);
void find_by_topology(Finder& f);
void find_chest(Finder& f);

// Left/right counterparts of every joint (mirror_partners.cpp).
std::vector<int> find_mirror_partners(const Skeleton& s, const Topology& t);

}  // namespace kosei::body_map_detail
