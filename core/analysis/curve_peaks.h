// Peaks of a sampled curve ranked by persistence (topological prominence): how far a peak rises
// above the saddle where it merges with a higher peak. Used to initialise the Gaussian mixture, to
// choose its number of components, and to tell clear movements from jitter in measurements.
#pragma once

#include <span>
#include <vector>

namespace kosei {

struct CurvePeak {
  int index = 0;             // sample of the local maximum
  double height = 0.0;       // curve value there
  double persistence = 0.0;  // height above its saddle (the global maximum: above the minimum)
  // The lowest sample between this peak and the nearest higher sample on each side (when there
  // is none on a side: the lowest sample between the peak and that end of the curve).
  int left_saddle = 0;
  int right_saddle = 0;
};

// Local maxima of `x` (plateaus count once, at their first sample) ranked by persistence, then
// height, then position, found by a union-find sweep from the highest sample down: where two
// rising regions meet, the lower peak dies. Every peak has persistence > 0 except a curve
// that is constant (one peak, persistence 0). Empty input gives no peaks.
std::vector<CurvePeak> persistent_peaks(std::span<const double> x);

}  // namespace kosei
