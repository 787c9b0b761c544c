#include "core/analysis/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <thread>

#include "core/analysis/curve_peaks.h"
#include "core/analysis/gaussian_mixture_em.h"
#include "core/base/parallel.h"
#include "core/base/quantile.h"

namespace kosei {
namespace {

using mixture_detail::bic;
using mixture_detail::Bounds;
using mixture_detail::bounds_for;
using mixture_detail::clear_peak_centres;
using mixture_detail::Fit;
using mixture_detail::initial_centres;
using mixture_detail::initial_params;
using mixture_detail::kInvSqrt2Pi;
using mixture_detail::Params;
using mixture_detail::run_em;
using mixture_detail::Samples;
using mixture_detail::warm_params;

Fit fit_k(const Samples& d, const std::vector<double>& xs, const std::vector<CurvePeak>& peaks,
          int k, double floor_level, const MixtureOptions& o) {
  const Bounds bounds = bounds_for(o, d.length);
  return run_em(d, initial_params(xs, initial_centres(peaks, k, d.length), d, bounds, floor_level),
                bounds, o);
}

GaussianMixture to_mixture(const Fit& fit, const Samples& d) {
  GaussianMixture m;
  m.length = d.length;
  m.mass = d.mass;
  m.log_likelihood = fit.log_likelihood;
  m.bic = bic(fit, d);
  m.iterations = fit.iterations;
  m.converged = fit.converged;
  const Params& p = fit.params;
  for (int k = 0; k < p.size(); ++k) {
    const double amplitude = d.mass * p.weight[k] * kInvSqrt2Pi / p.sigma[k];
    m.components.push_back({p.centre[k], p.sigma[k], p.weight[k], amplitude});
  }
  std::stable_sort(
      m.components.begin(), m.components.end(),
      [](const GaussianComponent& a, const GaussianComponent& b) { return a.centre < b.centre; });
  m.background_weight = p.background;
  m.background_level = d.mass * p.background / d.length;
  return m;
}

std::string validate(std::span<const double> curve, const MixtureOptions& o) {
  if (curve.empty()) return "Gaussian mixture: the curve is empty";
  for (std::size_t t = 0; t < curve.size(); ++t)
    if (!std::isfinite(curve[t]))
      return "Gaussian mixture: non-finite value at sample " + std::to_string(t);
  if (o.components < 0) return "Gaussian mixture: the number of components must be >= 0";
  if (o.components > static_cast<int>(curve.size()))
    return "Gaussian mixture: more components (" + std::to_string(o.components) + ") than samples";
  if (!(o.init_smoothing >= 0.0) || !std::isfinite(o.init_smoothing))
    return "Gaussian mixture: init_smoothing must be finite and >= 0";
  if (!(o.sigma_min > 0.0) || !std::isfinite(o.sigma_min))
    return "Gaussian mixture: sigma_min must be > 0";
  if (!(o.sigma_max == 0.0 || o.sigma_max >= o.sigma_min) || !std::isfinite(o.sigma_max))
    return "Gaussian mixture: sigma_max must be 0 (no bound) or finite and >= sigma_min";
  if (!(o.clear_relative >= 0.0 && o.clear_relative <= 1.0) || !(o.clear_absolute >= 0.0) ||
      !std::isfinite(o.clear_absolute))
    return "Gaussian mixture: clear_relative must lie in [0, 1] and clear_absolute be >= 0";
  if (!(o.tolerance >= 0.0) || o.max_iterations < 1)
    return "Gaussian mixture: tolerances must be >= 0 and max_iterations >= 1";
  if (!(o.floor_percentile >= 0.0 && o.floor_percentile <= 1.0))
    return "Gaussian mixture: floor_percentile must lie in [0, 1]";
  if (!(o.sample_size >= 0.0)) return "Gaussian mixture: sample_size must be >= 0";
  if (o.window_length != 0 && o.window_length < 64)
    return "Gaussian mixture: window_length must be 0 or >= 64";
  return {};
}

Samples weighted_samples(std::span<const double> curve, const MixtureOptions& o) {
  Samples d;
  d.length = static_cast<int>(curve.size());
  d.sample_size = o.sample_size > 0.0 ? o.sample_size : d.length;
  for (double v : curve) d.mass += std::max(v, 0.0);
  d.w.resize(curve.size());
  for (int t = 0; t < d.length; ++t) d.w[t] = d.mass > 0.0 ? std::max(curve[t], 0.0) / d.mass : 0.0;
  return d;
}

// fit_gaussian_mixture() of the whole curve, after validation; automatic K starts near `start`
// when one is given (refit_gaussian_mixture()).
GaussianMixture fit_whole(std::span<const double> curve, const MixtureOptions& options,
                          const GaussianMixture* start = nullptr) {
  const Samples data = weighted_samples(curve, options);
  if (!(data.mass > 0.0)) {
    GaussianMixture empty;
    empty.length = data.length;
    return empty;
  }
  std::vector<double> clamped(curve.begin(), curve.end());
  for (double& v : clamped) v = std::max(v, 0.0);
  const std::vector<double> xs = smooth_gaussian(clamped, options.init_smoothing);
  const std::vector<CurvePeak> peaks = persistent_peaks(xs);
  const double floor_level =
      options.floor_percentile > 0.0 ? lower_quantile(xs, options.floor_percentile) : 0.0;
  if (options.components > 0)
    return to_mixture(fit_k(data, xs, peaks, options.components, floor_level, options), data);
  const Bounds bounds = bounds_for(options, data.length);
  const std::vector<double> centres = clear_peak_centres(xs, peaks, options);
  Params p = initial_params(xs, centres, data, bounds, floor_level);
  if (start != nullptr) p = warm_params(p, *start, bounds);
  return to_mixture(run_em(data, std::move(p), bounds, options), data);
}

// The windows of a windowed fit: start[i] of each window of `length` samples, and cut[i], the
// first sample owned by window i (cut[0] = 0, cut[n] = L).
struct WindowPlan {
  int length = 0;
  std::vector<int> start;
  std::vector<int> cut;
};

WindowPlan plan_windows(std::span<const double> curve, const MixtureOptions& o) {
  const int total = static_cast<int>(curve.size());
  WindowPlan plan;
  plan.length = o.window_length;
  const int overlap = o.window_length / 4;
  const int n = (total - overlap + (o.window_length - overlap) - 1) / (o.window_length - overlap);
  const double step = static_cast<double>(total - o.window_length) / (n - 1);
  for (int i = 0; i < n; ++i) plan.start.push_back(static_cast<int>(std::lround(i * step)));
  plan.start.back() = total - o.window_length;
  std::vector<double> clamped(curve.begin(), curve.end());
  for (double& v : clamped) v = std::max(v, 0.0);
  const std::vector<double> xs = smooth_gaussian(clamped, std::max(o.init_smoothing, o.sigma_min));
  plan.cut.push_back(0);
  for (int i = 0; i + 1 < n; ++i) {
    const int first = plan.start[i + 1];
    const int last = plan.start[i] + o.window_length;  // overlap is [first, last)
    const int quarter = (last - first) / 4;
    const int lo = first + quarter;
    const int hi = last - quarter;  // exclusive
    plan.cut.push_back(
        static_cast<int>(std::min_element(xs.begin() + lo, xs.begin() + hi) - xs.begin()));
  }
  plan.cut.push_back(total);
  return plan;
}

// The windowed fit described at fit_gaussian_mixture().
GaussianMixture fit_windowed(std::span<const double> curve, const MixtureOptions& options,
                             int threads) {
  const WindowPlan plan = plan_windows(curve, options);
  const int n = static_cast<int>(plan.start.size());
  std::vector<GaussianMixture> fits(static_cast<std::size_t>(n));
  run_indexed(n, threads, [&](int i) {
    fits[i] = fit_whole(curve.subspan(static_cast<std::size_t>(plan.start[i]),
                                      static_cast<std::size_t>(plan.length)),
                        options);
  });
  GaussianMixture m;
  m.length = static_cast<int>(curve.size());
  m.windows = n;
  for (double v : curve) m.mass += std::max(v, 0.0);
  double floor_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const GaussianMixture& f = fits[i];
    for (GaussianComponent c : f.components) {
      c.centre += plan.start[i];
      if (!(c.centre >= plan.cut[i] && c.centre < plan.cut[i + 1])) continue;
      c.weight = m.mass > 0.0 ? c.amplitude * c.sigma / (kInvSqrt2Pi * m.mass) : 0.0;
      m.components.push_back(c);
    }
    floor_sum += f.background_level * (plan.cut[i + 1] - plan.cut[i]);
    m.log_likelihood += f.log_likelihood;
    m.bic += f.bic;
    m.iterations += f.iterations;
    m.converged = m.converged && f.converged;
  }
  std::stable_sort(
      m.components.begin(), m.components.end(),
      [](const GaussianComponent& a, const GaussianComponent& b) { return a.centre < b.centre; });
  m.background_level = floor_sum / m.length;
  m.background_weight = m.mass > 0.0 ? floor_sum / m.mass : 0.0;
  return m;
}

}  // namespace

Result<GaussianMixture> fit_gaussian_mixture(std::span<const double> curve,
                                             const MixtureOptions& options, int threads) {
  if (auto e = validate(curve, options); !e.empty()) return Error{{}, 0, e};
  const bool windowed = options.components == 0 && options.window_length > 0 &&
                        static_cast<int>(curve.size()) > options.window_length;
  if (!windowed) return fit_whole(curve, options);
  if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return fit_windowed(curve, options, threads);
}

Result<GaussianMixture> refit_gaussian_mixture(std::span<const double> curve,
                                               const GaussianMixture& start,
                                               const MixtureOptions& options) {
  if (auto e = validate(curve, options); !e.empty()) return Error{{}, 0, e};
  MixtureOptions automatic = options;
  automatic.components = 0;
  return fit_whole(curve, automatic, &start);
}

double component_value(const GaussianComponent& c, double t) {
  const double z = (t - c.centre) / c.sigma;
  return c.amplitude * std::exp(-0.5 * z * z);
}

double mixture_value(const GaussianMixture& mixture, double t) {
  double sum = mixture.background_level;
  for (const GaussianComponent& g : mixture.components) sum += component_value(g, t);
  return sum;
}

std::vector<double> evaluate_component(const GaussianComponent& component, int length) {
  std::vector<double> out(static_cast<std::size_t>(std::max(length, 0)));
  for (int t = 0; t < length; ++t) out[t] = component_value(component, t);
  return out;
}

std::vector<double> evaluate_mixture(const GaussianMixture& mixture) {
  std::vector<double> out(static_cast<std::size_t>(mixture.length), mixture.background_level);
  for (const GaussianComponent& c : mixture.components)
    for (int t = 0; t < mixture.length; ++t) out[t] += component_value(c, t);
  return out;
}

std::vector<double> smooth_gaussian(std::span<const double> x, double sigma) {
  std::vector<double> out(x.begin(), x.end());
  if (!(sigma > 0.0) || x.empty()) return out;
  const int n = static_cast<int>(x.size());
  // Beyond 4 L every further tap reads an end sample again; cap the radius there.
  const int radius = static_cast<int>(std::min(std::ceil(4.0 * sigma), 4.0 * n + 4.0));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double total = 0.0;
  for (int k = -radius; k <= radius; ++k)
    total += kernel[k + radius] = std::exp(-0.5 * (k / sigma) * (k / sigma));
  for (double& w : kernel) w /= total;
  // Every output sums its taps in the same order (k ascending, from 0.0), so the result does not
  // depend on how the loops are arranged. The samples whose taps all fall inside the curve run
  // tap-major: the inner loop over t has no dependency and vectorises, which makes the long
  // kernels of the boundary confidence's timing noise (radius 240 at 120 Hz) about 4x faster
  // than one dependent chain per output. The others clamp their indices.
  const int first_inner = std::min(radius, n), last_inner = n - 1 - radius;
  auto clamped_sum = [&](int t) {
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k)
      sum += kernel[k + radius] * x[std::clamp(t + k, 0, n - 1)];
    return sum;
  };
  for (int t = 0; t < first_inner; ++t) out[t] = clamped_sum(t);
  if (last_inner >= first_inner) {
    double* o = out.data();
    std::fill(o + first_inner, o + last_inner + 1, 0.0);
    for (int k = -radius; k <= radius; ++k) {
      const double w = kernel[k + radius];
      const double* in = x.data() + k;
      for (int t = first_inner; t <= last_inner; ++t) o[t] += w * in[t];
    }
  }
  for (int t = std::max(first_inner, last_inner + 1); t < n; ++t) out[t] = clamped_sum(t);
  return out;
}

}  // namespace kosei
