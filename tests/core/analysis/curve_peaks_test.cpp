// Persistence of peaks (core/analysis/curve_peaks.h), checked against a brute-force definition.
#include "core/analysis/curve_peaks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/base/demo_random.h"

namespace kosei {
namespace {

// The definition, by brute force: a peak i (a first sample of a local maximum plateau) rises
// above the higher of the lowest points on its way to a higher sample on either side.
double brute_persistence(const std::vector<double>& x, int i) {
  const int n = static_cast<int>(x.size());
  auto higher = [&](int j) { return x[j] > x[i] || (x[j] == x[i] && j < i); };
  double saddle = -std::numeric_limits<double>::infinity();
  bool any = false;
  double low = x[i];
  for (int j = i - 1; j >= 0; --j) {
    if (higher(j)) {
      saddle = std::max(saddle, low);
      any = true;
      break;
    }
    low = std::min(low, x[j]);
  }
  low = x[i];
  for (int j = i + 1; j < n; ++j) {
    if (higher(j)) {
      saddle = std::max(saddle, low);
      any = true;
      break;
    }
    low = std::min(low, x[j]);
  }
  if (!any) return x[i] - *std::min_element(x.begin(), x.end());
  return x[i] - saddle;
}

TEST(CurvePeaks, MatchesTheDefinitionOnRandomCurvesWithTies) {
  DemoRandom rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x(1 + trial % 40);
    for (double& v : x) v = static_cast<double>(static_cast<int>(rng.uniform(0.0, 6.0)));
    const std::vector<CurvePeak> peaks = persistent_peaks(x);
    int expected = 0;
    for (int i = 0; i < static_cast<int>(x.size()); ++i) {
      const double p = brute_persistence(x, i);
      const bool top = i == static_cast<int>(std::max_element(x.begin(), x.end()) - x.begin());
      if (!(p > 0.0) && !top) continue;
      ++expected;
      const auto it = std::find_if(peaks.begin(), peaks.end(),
                                   [&](const CurvePeak& c) { return c.index == i; });
      ASSERT_NE(it, peaks.end()) << "trial " << trial << " sample " << i;
      EXPECT_DOUBLE_EQ(it->persistence, p);
      EXPECT_DOUBLE_EQ(it->height, x[i]);
    }
    EXPECT_EQ(static_cast<int>(peaks.size()), expected) << "trial " << trial;
  }
}

TEST(CurvePeaks, RankedByPersistenceWithSaddlesBetweenPeaks) {
  // Peaks at 1 (height 5), 4 (height 3) and 7 (height 4); valleys at 2 (1) and 6 (2).
  const std::vector<double> x = {0, 5, 1, 2, 3, 2.5, 2, 4, 0};
  const std::vector<CurvePeak> peaks = persistent_peaks(x);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_EQ(peaks[0].index, 1);
  EXPECT_DOUBLE_EQ(peaks[0].persistence, 5.0);
  EXPECT_EQ(peaks[1].index, 7);  // 4 above its saddle at 2 (sample 2, value 1)
  EXPECT_DOUBLE_EQ(peaks[1].persistence, 3.0);
  EXPECT_EQ(peaks[1].left_saddle, 2);
  EXPECT_EQ(peaks[2].index, 4);  // 3 above the higher of its saddles (sample 6, value 2)
  EXPECT_DOUBLE_EQ(peaks[2].persistence, 1.0);
  EXPECT_EQ(peaks[2].left_saddle, 2);
  EXPECT_EQ(peaks[2].right_saddle, 6);
}

TEST(CurvePeaks, PlateausAndConstantsGiveOnePeak) {
  const std::vector<double> flat(10, 2.0);
  const std::vector<CurvePeak> one = persistent_peaks(flat);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].index, 0);
  EXPECT_DOUBLE_EQ(one[0].persistence, 0.0);
  const std::vector<double> plateau = {0, 3, 3, 3, 0};
  const std::vector<CurvePeak> p = persistent_peaks(plateau);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].index, 1);
  EXPECT_TRUE(persistent_peaks(std::vector<double>{}).empty());
}

}  // namespace
}  // namespace kosei
