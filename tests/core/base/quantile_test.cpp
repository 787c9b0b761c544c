#include "core/base/quantile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace kosei {
namespace {

TEST(Quantile, InterpolatesBetweenRanks) {
  const std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_EQ(quantile(v, 0.0), 1.0);
  EXPECT_EQ(quantile(v, 0.5), 3.0);
  EXPECT_EQ(quantile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(quantile(std::vector<double>{4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
  EXPECT_EQ(quantile(std::vector<double>{7.0}, 0.3), 7.0);
}

TEST(Quantile, EmptyAndOutOfRange) {
  EXPECT_EQ(quantile(std::vector<double>{}, 0.5), 0.0);
  const std::vector<double> v = {2, 9, 4};
  EXPECT_EQ(quantile(v, -1.0), 2.0);
  EXPECT_EQ(quantile(v, 7.0), 9.0);
}

TEST(Quantile, LowerQuantileTakesTheRankBelow) {
  const std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_EQ(lower_quantile(v, 0.0), 1.0);
  EXPECT_EQ(lower_quantile(v, 0.5), 3.0);
  EXPECT_EQ(lower_quantile(v, 0.95), 4.0);  // rank 3.8: the fourth smallest
  EXPECT_EQ(lower_quantile(v, 1.0), 5.0);
}

// The same bits as the definition on a fully sorted copy, ties and all.
TEST(Quantile, EqualsSortedDefinitionBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n : {2, 3, 10, 101, 1000}) {
    std::vector<double> v(static_cast<size_t>(n));
    for (double& x : v) x = std::round(u(rng) * 8.0) / 8.0;  // many ties
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (double q : {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99, 1.0}) {
      const double rank = q * static_cast<double>(n - 1);
      const auto i = static_cast<size_t>(std::floor(rank));
      const size_t j = std::min(i + 1, sorted.size() - 1);
      const double expected = sorted[i] + (rank - static_cast<double>(i)) * (sorted[j] - sorted[i]);
      EXPECT_EQ(quantile(v, q), expected) << "n " << n << " q " << q;
    }
  }
}

}  // namespace
}  // namespace kosei
