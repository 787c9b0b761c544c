// Summaries of measured durations (frame times, slider latencies) for the headless reports.
#pragma once

#include <vector>

namespace kosei {

// Mean, median, 99th percentile and maximum of a set of durations (any unit; all 0 when empty).
struct TimeSummary {
  int count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

// The p-quantile (0 <= p <= 1) of `values`, interpolating linearly between the two nearest
// ranks of the sorted values (the median of an even count is the mean of the middle two).
// 0 when `values` is empty.
double quantile(std::vector<double> values, double p);

// Summarises `values`.
TimeSummary summarise_times(const std::vector<double>& values);

}  // namespace kosei
