#include "core/analysis/curve_peaks.h"

#include <algorithm>
#include <limits>

namespace kosei {
namespace {

// For every sample i, the lowest sample between i and the nearest "higher" sample on one side
// (scanning in direction `step`), or -1 for the minimum's index when there is none. "Higher"
// follows the ranking of persistent_peaks(): greater, or equal and earlier in the curve. One pass
// with a stack of decreasing samples, each holding the lowest sample since the entry below it.
struct SideSaddles {
  std::vector<int> saddle;   // index of the lowest sample on the way; the end's when no higher
  std::vector<bool> higher;  // whether a higher sample exists on that side
};

SideSaddles side_saddles(std::span<const double> x, bool leftwards) {
  const int n = static_cast<int>(x.size());
  SideSaddles out{std::vector<int>(n), std::vector<bool>(n)};
  struct Entry {
    int index;
    int lowest;  // lowest sample after the entry below it, up to and including this one
  };
  std::vector<Entry> stack;
  for (int s = 0; s < n; ++s) {
    const int i = leftwards ? s : n - 1 - s;
    int lowest = i;
    // Scanning left to right, an equal sample already seen is earlier, hence higher: keep it.
    // Scanning right to left, an equal sample already seen is later, hence lower: pop it.
    while (!stack.empty() &&
           (leftwards ? x[stack.back().index] < x[i] : x[stack.back().index] <= x[i])) {
      if (x[stack.back().lowest] < x[lowest]) lowest = stack.back().lowest;
      stack.pop_back();
    }
    out.higher[i] = !stack.empty();
    out.saddle[i] = lowest;
    stack.push_back({i, lowest});
  }
  return out;
}

}  // namespace

std::vector<CurvePeak> persistent_peaks(std::span<const double> x) {
  const int n = static_cast<int>(x.size());
  if (n == 0) return {};
  const SideSaddles left = side_saddles(x, true);
  const SideSaddles right = side_saddles(x, false);
  const int lowest = static_cast<int>(std::min_element(x.begin(), x.end()) - x.begin());
  const int highest = static_cast<int>(std::max_element(x.begin(), x.end()) - x.begin());
  std::vector<CurvePeak> peaks;
  for (int i = 0; i < n; ++i) {
    CurvePeak p{i, x[i], 0.0, left.saddle[i], right.saddle[i]};
    if (i == highest) {
      p.persistence = x[i] - x[lowest];
    } else {
      // The best way to a higher peak passes the higher of the two saddles that lead to one.
      double saddle = -std::numeric_limits<double>::infinity();
      if (left.higher[i]) saddle = std::max(saddle, x[left.saddle[i]]);
      if (right.higher[i]) saddle = std::max(saddle, x[right.saddle[i]]);
      p.persistence = x[i] - saddle;
      if (!(p.persistence > 0.0)) continue;
    }
    peaks.push_back(p);
  }
  std::sort(peaks.begin(), peaks.end(), [](const CurvePeak& a, const CurvePeak& b) {
    if (a.persistence != b.persistence) return a.persistence > b.persistence;
    if (a.height != b.height) return a.height > b.height;
    return a.index < b.index;
  });
  return peaks;
}

}  // namespace kosei
