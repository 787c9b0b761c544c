// Scaling a series to unit RMS, for the noise of the demo generator and the boundary confidence.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace kosei {

// Divides every value of `x` by the RMS of `x` (over max(1, size) values); leaves `x` unchanged
// when the RMS is 0.
inline void scale_to_unit_rms(std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v * v;
  const double rms = std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, x.size())));
  if (rms > 0.0)
    for (double& v : x) v /= rms;
}

}  // namespace kosei
