// Order statistics of samples: the one quantile every layer uses (speed levels, glitch steps,
// floor heights, frame-time summaries).
#pragma once

#include <span>
#include <vector>

namespace kosei {

// The `q` quantile (0 <= q <= 1, clamped) of `values` by linear interpolation between the two
// nearest ranks: rank q (n - 1) of the sorted values, so the median of an even count is the mean
// of the middle two. 0 for no values. O(n): two order statistics, not a full sort, giving the
// same values (and bits) as sorting.
double quantile(std::span<const double> values, double q);

// The order statistic at rank floor(q (n - 1)) of `values` (0 <= q <= 1), no interpolation: the
// Gaussian mixture's levels, which were tuned with it. Precondition: `values` not empty.
double lower_quantile(std::vector<double> values, double q);

}  // namespace kosei
