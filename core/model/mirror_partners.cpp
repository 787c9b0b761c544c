// The body map's mirror partners: left/right counterparts by joint names, then by subtree shape
// and mirrored rest geometry, walking down from the root pair by pair.
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/model/body_map_search.h"

namespace kosei::body_map_detail {
namespace {

// Children `a` (of pa) and `b` (of pb) as mirror images: the smallest distance between a's subtree
// centroid and b's reflected across a coordinate plane, both relative to their parents, and how
// far apart the two are along that axis. Returns {distance, separation} for the best axis.
std::pair<double, double> mirror_fit(const Topology& t, int pa, int a, int pb, int b) {
  const Vec3 ca = t.centroid[a] - t.rest[pa];
  const Vec3 cb = t.centroid[b] - t.rest[pb];
  std::pair<double, double> best{1e300, 0.0};
  for (int k = 0; k < 3; ++k) {
    Vec3 reflected = cb;
    reflected[k] = -reflected[k];
    const double d = (ca - reflected).norm();
    if (d < best.first) best = {d, std::abs(ca[k] - cb[k])};
  }
  return best;
}

// Pairs the unpaired children of the joints pa and pb (a midline joint when pa == pb) by shape and
// mirrored rest geometry. Midline children pair only when clearly mirror images of each other.
void pair_children(const Topology& t, int pa, int pb, std::vector<int>& partner) {
  struct Candidate {
    double cost;
    int a, b;
  };
  std::vector<Candidate> candidates;
  for (int a : t.children[pa])
    for (int b : t.children[pb]) {
      if (a == b || partner[a] != a || partner[b] != b || t.shape[a] != t.shape[b]) continue;
      if (pa == pb && a > b) continue;
      const auto [distance, separation] = mirror_fit(t, pa, a, pb, b);
      const double scale = std::max(
          {(t.centroid[a] - t.rest[pa]).norm(), (t.centroid[b] - t.rest[pb]).norm(), 1e-12});
      if (pa == pb && (distance > 0.1 * scale || separation < 0.1 * scale)) continue;
      candidates.push_back({distance / scale, a, b});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
  for (const Candidate& c : candidates)
    if (partner[c.a] == c.a && partner[c.b] == c.b) partner[c.a] = c.b, partner[c.b] = c.a;
}

}  // namespace

// Left/right counterparts: by names, then by topology and mirrored rest offsets for the rest,
// walking down from the root pair by pair.
std::vector<int> find_mirror_partners(const Skeleton& s, const Topology& t) {
  std::vector<int> partner = mirror_partners_by_name(s);
  if (s.joint_count() == 0) return partner;
  std::vector<bool> visited(partner.size(), false);
  std::vector<std::pair<int, int>> todo{{0, 0}};
  visited[0] = true;
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    pair_children(t, a, b, partner);
    for (int parent : {a, b})
      for (int c : t.children[parent])
        if (!visited[c]) {
          visited[c] = visited[partner[c]] = true;
          todo.emplace_back(c, partner[c]);
        }
  }
  make_partners_consistent(s, partner);
  return partner;
}

}  // namespace kosei::body_map_detail
