#include "app/editor/time_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kosei {

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, values.size() - 1);
  const double u = rank - static_cast<double>(below);
  return values[below] + u * (values[above] - values[below]);
}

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
