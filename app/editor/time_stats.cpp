#include "app/editor/time_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kosei {

TimeSummary summarise_times(const std::vector<double>& values) {
  TimeSummary s;
  if (values.empty()) return s;
  s.count = static_cast<int>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(s.count);
  s.median = quantile(values, 0.5);
  s.p99 = quantile(values, 0.99);
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

}  // namespace kosei
