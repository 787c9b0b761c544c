#include "core/model/motion_height.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kosei {

namespace {

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double y) {
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
};

// Lowest point of the whole figure and highest point of the `top` joints (all joints if empty).
double figure_height(const Motion& motion, const std::vector<Transform>& xf,
                     const std::vector<bool>& is_top) {
  Extent all, top;
  for (size_t j = 0; j < xf.size(); ++j) {
    Extent point;
    point.add(xf[j].translation.y());
    if (const auto& site = motion.skeleton.end_sites[j])
      point.add((xf[j].translation + xf[j].rotation * *site).y());
    all.add(point.lo);
    all.add(point.hi);
    if (is_top[j]) top.add(point.hi);
  }
  if (xf.empty()) return 0.0;
  return (std::isfinite(top.hi) ? top.hi : all.hi) - all.lo;
}

// The head joint and its descendants, or every joint when the map has no head.
std::vector<bool> top_joints(const Skeleton& s, const BodyMap& map) {
  const int head = map.joint(BodyPart::Head);
  std::vector<bool> top(s.joint_count(), head < 0);
  if (head >= 0) {
    top[head] = true;
    for (int j = head + 1; j < s.joint_count(); ++j) top[j] = top[s.parents[j]];
  }
  return top;
}

}  // namespace

double motion_height(const Motion& motion, const BodyMap& map) {
  const std::vector<bool> top = top_joints(motion.skeleton, map);
  std::vector<Transform> xf;
  if (motion.frame_count == 0) {
    Motion rest = motion;
    rest.resize(1, false);
    world_transforms(rest, 0, xf);
    return std::max(0.0, figure_height(rest, xf, top));
  }
  const int samples = std::min(motion.frame_count, 2000);
  std::vector<double> heights;
  heights.reserve(samples);
  for (int s = 0; s < samples; ++s) {
    const int frame = samples == 1 ? 0
                                   : static_cast<int>(static_cast<long long>(s) *
                                                      (motion.frame_count - 1) / (samples - 1));
    world_transforms(motion, frame, xf);
    heights.push_back(figure_height(motion, xf, top));
  }
  const auto k = static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + k, heights.end());
  return std::max(0.0, heights[k]);
}

}  // namespace kosei
