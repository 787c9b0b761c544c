// Summaries of measured durations (frame times, slider latencies) for the headless reports.
#pragma once

#include <vector>

#include "core/base/quantile.h"  // quantile(), used with the summaries

namespace kosei {

// Mean, median, 99th percentile and maximum of a set of durations (any unit; all 0 when empty).
struct TimeSummary {
  int count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

// Summarises `values`.
TimeSummary summarise_times(const std::vector<double>& values);

}  // namespace kosei
