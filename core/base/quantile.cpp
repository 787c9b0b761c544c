#include "core/base/quantile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace kosei {

double quantile(std::span<const double> values, double q) {
  if (values.empty()) return 0.0;
  std::vector<double> v(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  // After nth_element the (lo + 1)-th smallest is the smallest of what follows position lo.
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
  const double at_lo = v[lo];
  const double at_hi =
      lo + 1 < v.size()
          ? *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end())
          : at_lo;
  return at_lo + (rank - static_cast<double>(lo)) * (at_hi - at_lo);
}

double lower_quantile(std::vector<double> values, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace kosei
