#include "core/demo/timeline.h"

#include <algorithm>

namespace kosei {

DemoPhase DemoTimeline::phase(double t) const {
  const int n = key_count();
  for (int k = 0; k + 1 < n; ++k) {
    if (t <= depart[k]) return {k, 0.0};
    if (t < arrive[k + 1]) return {k, (t - depart[k]) / (arrive[k + 1] - depart[k])};
  }
  return {std::max(0, n - 2), 1.0};
}

double DemoTimeline::stop_time(int k) const {
  if (k == 0) return 0.0;
  if (k == key_count() - 1) return depart.back();
  return 0.5 * (arrive[k] + depart[k]);
}

DemoTimeline make_demo_timeline(const std::vector<DemoKeyPose>& keys,
                                const std::vector<double>& offsets) {
  DemoTimeline tl;
  const size_t n = keys.size();
  const double end = keys.back().time;
  tl.arrive.resize(n);
  tl.depart.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const double centre = keys[k].time + offsets[k];
    tl.arrive[k] = centre - 0.5 * keys[k].hold;
    tl.depart[k] = centre + 0.5 * keys[k].hold;
  }
  tl.arrive[0] = 0.0;
  tl.depart[0] = std::max(0.0, keys[0].hold + offsets[0]);
  tl.arrive[n - 1] = std::min(end, end - keys[n - 1].hold + offsets[n - 1]);
  tl.depart[n - 1] = end;
  return tl;
}

}  // namespace kosei
