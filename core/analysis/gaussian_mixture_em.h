// Internal to the Gaussian mixture fit (gaussian_mixture*.cpp): the curve as weighted samples, the
// working parameters, their starting values and the EM run.
#pragma once

#include <vector>

#include "core/analysis/curve_peaks.h"
#include "core/analysis/gaussian_mixture.h"

namespace kosei::mixture_detail {

constexpr double kInvSqrt2Pi = 0.39894228040143267794;
constexpr double kTiny = 1e-300;

// The curve as weighted samples at t = 0 .. L-1 (weights of negative values are 0).
struct Samples {
  std::vector<double> w;  // normalised weights, sum to 1
  int length = 0;
  double mass = 0.0;         // W
  double sample_size = 0.0;  // n of the BIC
};

// Working parameters of one EM run.
struct Params {
  std::vector<double> centre;
  std::vector<double> sigma;
  std::vector<double> weight;
  double background = 0.0;
  bool has_background = false;
  int size() const { return static_cast<int>(centre.size()); }
};

struct Bounds {
  double sigma_min = 1.0;
  double sigma_max = 1.0;
};

struct Fit {
  Params params;
  double log_likelihood = 0.0;  // n * sum w log p of `params`
  int iterations = 0;
  bool converged = false;
};

// EM accelerated by SQUAREM from `p` (gaussian_mixture_em.cpp).
Fit run_em(const Samples& d, Params p, const Bounds& bounds, const MixtureOptions& options);

// The BIC of `fit` (gaussian_mixture_em.cpp).
double bic(const Fit& fit, const Samples& d);

// Starting values (gaussian_mixture_init.cpp).
std::vector<double> initial_centres(const std::vector<CurvePeak>& peaks, int k, int length);
Params initial_params(const std::vector<double>& xs, std::vector<double> centres,
                      const Samples& data, const Bounds& bounds, double floor_level);
Bounds bounds_for(const MixtureOptions& o, int length);
std::vector<double> clear_peak_centres(const std::vector<double>& xs,
                                       const std::vector<CurvePeak>& peaks,
                                       const MixtureOptions& o);
Params warm_params(const Params& fresh, const GaussianMixture& start, const Bounds& bounds);

}  // namespace kosei::mixture_detail
