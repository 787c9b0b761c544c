#include "core/analysis/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <thread>

#include "core/analysis/curve_peaks.h"
#include "core/base/parallel.h"

namespace kosei {
namespace {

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

// A sample whose densities all underflow, given entirely to the component nearest in the log
// domain (the limit of its responsibilities).
struct Orphan {
  int t = 0;
  int component = 0;
  double weight = 0.0;  // w_t times the responsibility
};

// Scratch arrays reused by every EM iteration.
struct Workspace {
  std::vector<double> density;  // K x L: pi_k N(t; c_k, sigma_k), valid inside ranges[k] only
  std::vector<std::pair<int, int>> ranges;  // [first, last) where component k's density is > 0
  std::vector<double> sum;                  // L: p(t)
  std::vector<double> scale;                // L: w_t / p(t)
  std::vector<Orphan> orphans;
  double background = 0.0;  // sum_t w_t times the background responsibility
};

// K starting centres: the K most persistent peaks, then midpoints of the widest gaps.
std::vector<double> initial_centres(const std::vector<CurvePeak>& peaks, int k, int length) {
  std::vector<double> centres;
  for (int p = 0; p < std::min<int>(k, static_cast<int>(peaks.size())); ++p)
    centres.push_back(peaks[p].index);
  std::sort(centres.begin(), centres.end());
  while (static_cast<int>(centres.size()) < k) {
    std::vector<double> points;
    points.push_back(0.0);
    points.insert(points.end(), centres.begin(), centres.end());
    points.push_back(length - 1.0);
    int widest = 0;
    for (int g = 1; g + 1 < static_cast<int>(points.size()); ++g)
      if (points[g + 1] - points[g] > points[widest + 1] - points[widest]) widest = g;
    centres.push_back(std::floor(0.5 * (points[widest] + points[widest + 1])));
    std::sort(centres.begin(), centres.end());
  }
  return centres;
}

// Half width at half height of the bump at `c`, searched no further than [left, right].
double half_width(const std::vector<double>& xs, int c, double left, double right) {
  const double half = 0.5 * xs[c];
  int r = c;
  while (r + 1 <= right && xs[r + 1] >= half) ++r;
  int l = c;
  while (l - 1 >= left && xs[l - 1] >= half) --l;
  return std::max(0.5, static_cast<double>(std::min(r - c, c - l)) + 0.5);
}

double percentile(std::vector<double> x, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

Params initial_params(const std::vector<double>& xs, std::vector<double> centres,
                      const Samples& data, const Bounds& bounds, double floor_level) {
  Params p;
  p.centre = std::move(centres);
  const int k = p.size();
  const double top = *std::max_element(xs.begin(), xs.end());
  double total = 0.0;
  for (int i = 0; i < k; ++i) {
    const double left = i > 0 ? 0.5 * (p.centre[i - 1] + p.centre[i]) : 0.0;
    const double right = i + 1 < k ? 0.5 * (p.centre[i] + p.centre[i + 1]) : data.length - 1.0;
    const int c = static_cast<int>(p.centre[i]);
    const double s = half_width(xs, c, left, right) / std::sqrt(2.0 * std::log(2.0));
    p.sigma.push_back(std::clamp(s, bounds.sigma_min, bounds.sigma_max));
    p.weight.push_back((xs[c] + 0.01 * top) * p.sigma.back());
    total += p.weight.back();
  }
  p.background = std::clamp(floor_level * data.length / data.mass, 0.0, 0.5);
  p.has_background = p.background > 0.0;
  for (double& w : p.weight) w *= (1.0 - p.background) / total;
  return p;
}

// Components are evaluated within 9 sigma of their centre; beyond, exp(-40.5) < 3e-18 of the
// peak contributes nothing a double sum would keep.
constexpr double kReach = 9.0;

// out[t] = scale * exp(-(t - c)^2 / (2 sigma^2)) for t in the returned range [first, last), the
// samples of [0, length) within kReach sigma of c; out is not written elsewhere. No exp per
// sample: outwards from the centre, g(t + d) = g(t) r(t) and r(t + d) = r(t) q (d = +-1) with
// q = exp(-1/sigma^2), re-anchored with a direct exp every 64 samples (relative error < 1e-12).
// Both directions run in one loop, so that their multiplications overlap.
std::pair<int, int> gaussian_samples(double c, double sigma, double scale, int length,
                                     double* out) {
  const double a = 0.5 / (sigma * sigma);
  const double q = std::exp(-2.0 * a);
  const int mid = std::clamp(static_cast<int>(std::lround(c)), 0, length - 1);
  const double reach = kReach * sigma;
  const std::pair<int, int> range{
      std::clamp(static_cast<int>(std::floor(c - reach)), 0, mid),
      std::clamp(static_cast<int>(std::ceil(c + reach)) + 1, mid + 1, length)};
  auto anchor = [&](int t, double dir, double& g, double& r) {
    const double z = t - c;
    g = scale * std::exp(-a * z * z);
    r = std::exp(-a * (2.0 * z * dir + 1.0));
  };
  int right = mid;     // next sample to the right (increasing t)
  int left = mid - 1;  // next sample to the left (decreasing t)
  while (right < range.second || left >= range.first) {
    const int nr = std::min(64, range.second - right);
    const int nl = std::min(64, left - range.first + 1);
    double gr = 0.0, rr = 0.0, gl = 0.0, rl = 0.0;
    if (nr > 0) anchor(right, 1.0, gr, rr);
    if (nl > 0) anchor(left, -1.0, gl, rl);
    const int both = std::min(nr, nl);
    int s = 0;
    for (; s < both; ++s) {
      out[right + s] = gr;
      out[left - s] = gl;
      gr *= rr;
      rr *= q;
      gl *= rl;
      rl *= q;
    }
    for (int k = s; k < nr; ++k, gr *= rr, rr *= q) out[right + k] = gr;
    for (int k = s; k < nl; ++k, gl *= rl, rl *= q) out[left - k] = gl;
    right += std::max(nr, 0);
    left -= std::max(nl, 0);
  }
  return range;
}

// log(pi_k N(t; c_k, sigma_k)) and log(background), for samples where every density underflows.
double log_density(const Params& p, int k, double t) {
  const double z = (t - p.centre[k]) / p.sigma[k];
  return std::log(std::max(p.weight[k], kTiny) * kInvSqrt2Pi / p.sigma[k]) - 0.5 * z * z;
}

// log p(t) in the log domain; gives the sample to the most likely component (or the background).
double orphan_sample(const Samples& d, const Params& p, int t, Workspace& ws) {
  double top = p.has_background ? std::log(std::max(p.background, kTiny) / d.length)
                                : -std::numeric_limits<double>::infinity();
  int best = -1;
  for (int k = 0; k < p.size(); ++k) {
    const double l = log_density(p, k, t);
    if (l > top) top = l, best = k;
  }
  double sum =
      p.has_background ? std::exp(std::log(std::max(p.background, kTiny) / d.length) - top) : 0.0;
  for (int k = 0; k < p.size(); ++k) sum += std::exp(log_density(p, k, t) - top);
  if (best < 0)
    ws.background += d.w[t];
  else
    ws.orphans.push_back({t, best, d.w[t]});
  ws.scale[t] = 0.0;
  return top + std::log(sum);
}

// E step for `p`: fills the workspace and returns sum_t w_t log p(t).
double expectation(const Samples& d, const Params& p, Workspace& ws) {
  const int k_count = p.size();
  const int n = d.length;
  ws.density.resize(static_cast<std::size_t>(k_count) * n);
  ws.ranges.resize(k_count);
  ws.orphans.clear();
  ws.background = 0.0;
  const double bg = p.has_background ? p.background / n : 0.0;
  ws.sum.assign(n, bg);
  ws.scale.resize(n);
  for (int k = 0; k < k_count; ++k) {
    double* dens = ws.density.data() + static_cast<std::size_t>(k) * n;
    ws.ranges[k] =
        gaussian_samples(p.centre[k], p.sigma[k], p.weight[k] * kInvSqrt2Pi / p.sigma[k], n, dens);
    for (int t = ws.ranges[k].first; t < ws.ranges[k].second; ++t) ws.sum[t] += dens[t];
  }
  double ll = 0.0;
  double background = 0.0;
  for (int t = 0; t < n; ++t) {
    if (d.w[t] == 0.0) {
      ws.scale[t] = 0.0;
    } else if (ws.sum[t] > kTiny) {
      ws.scale[t] = d.w[t] / ws.sum[t];
      background += ws.scale[t];
      ll += d.w[t] * std::log(ws.sum[t]);
    } else {
      ll += d.w[t] * orphan_sample(d, p, t, ws);
    }
  }
  ws.background += bg * background;
  return ll;
}

// M step from the workspace of expectation(p): the next parameters.
void maximisation(const Samples& d, const Params& p, const Workspace& ws, const Bounds& bounds,
                  Params& next) {
  const int k_count = p.size();
  const int n = d.length;
  next = p;
  // The floor's weight is fixed; the Gaussians share the rest in proportion to their
  // responsibilities (the maximiser under that constraint).
  const double responsible = 1.0 - ws.background;
  const double gaussian_share = responsible > kTiny ? (1.0 - p.background) / responsible : 1.0;
  for (int k = 0; k < k_count; ++k) {
    const double* dens = ws.density.data() + static_cast<std::size_t>(k) * n;
    const double c = p.centre[k];
    // Two interleaved sums per moment, to overlap the additions' latency.
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, u0 = 0.0, u1 = 0.0, u2 = 0.0;
    int t = ws.ranges[k].first;
    for (; t + 1 < ws.ranges[k].second; t += 2) {
      const double r = dens[t] * ws.scale[t];
      const double dt = t - c;
      s0 += r;
      s1 += r * dt;
      s2 += r * dt * dt;
      const double r2 = dens[t + 1] * ws.scale[t + 1];
      const double dt2 = dt + 1.0;
      u0 += r2;
      u1 += r2 * dt2;
      u2 += r2 * dt2 * dt2;
    }
    if (t < ws.ranges[k].second) {
      const double r = dens[t] * ws.scale[t];
      const double dt = t - c;
      s0 += r;
      s1 += r * dt;
      s2 += r * dt * dt;
    }
    s0 += u0;
    s1 += u1;
    s2 += u2;
    for (const Orphan& o : ws.orphans) {
      if (o.component != k) continue;
      const double dt = o.t - c;
      s0 += o.weight;
      s1 += o.weight * dt;
      s2 += o.weight * dt * dt;
    }
    next.weight[k] = s0 * gaussian_share;
    if (s0 <= kTiny) continue;  // a dead component keeps its place and width
    const double shift = s1 / s0;
    next.centre[k] = c + shift;
    const double var = std::max(0.0, s2 / s0 - shift * shift);
    next.sigma[k] = std::clamp(std::sqrt(var), bounds.sigma_min, bounds.sigma_max);
  }
}

bool parameters_settled(const Params& a, const Params& b) {
  for (int k = 0; k < a.size(); ++k) {
    if (std::abs(a.centre[k] - b.centre[k]) > 1e-9) return false;
    if (std::abs(a.sigma[k] - b.sigma[k]) > 1e-9) return false;
    if (std::abs(a.weight[k] - b.weight[k]) > 1e-12) return false;
  }
  return true;
}

struct Fit {
  Params params;
  double log_likelihood = 0.0;  // n * sum w log p of `params`
  int iterations = 0;
  bool converged = false;
};

// The EM map F: next = M step after the E step of p. Returns sum_t w_t log p(t) of p.
struct EmMap {
  const Samples& data;
  const Bounds& bounds;
  Workspace ws;
  int applications = 0;
  double operator()(const Params& p, Params& next) {
    const double ll = expectation(data, p, ws);
    maximisation(data, p, ws, bounds, next);
    ++applications;
    return ll;
  }
};

// SQUAREM (Varadhan and Roland 2008, scheme S3) extrapolation from p, F(p), F(F(p)), projected
// back onto valid parameters. Returns false when the step would be plain EM (alpha >= -1).
bool extrapolate(const Params& p, const Params& p1, const Params& p2, const Samples& d,
                 const Bounds& bounds, double max_step, Params& out) {
  double rr = 0.0, vv = 0.0;
  auto add = [&](const std::vector<double>& a, const std::vector<double>& b,
                 const std::vector<double>& c) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double r = b[k] - a[k];
      const double v = c[k] - 2.0 * b[k] + a[k];
      rr += r * r;
      vv += v * v;
    }
  };
  add(p.centre, p1.centre, p2.centre);
  add(p.sigma, p1.sigma, p2.sigma);
  add(p.weight, p1.weight, p2.weight);
  if (!(vv > 0.0)) return false;
  const double alpha = std::max(-max_step, -std::sqrt(rr / vv));
  if (!(alpha < -1.0)) return false;
  out = p;
  auto step = [&](double a, double b, double c) {
    return a - 2.0 * alpha * (b - a) + alpha * alpha * (c - 2.0 * b + a);
  };
  double total = 0.0;
  for (int k = 0; k < p.size(); ++k) {
    out.centre[k] = std::clamp(step(p.centre[k], p1.centre[k], p2.centre[k]), 0.0, d.length - 1.0);
    out.sigma[k] =
        std::clamp(step(p.sigma[k], p1.sigma[k], p2.sigma[k]), bounds.sigma_min, bounds.sigma_max);
    out.weight[k] = std::max(step(p.weight[k], p1.weight[k], p2.weight[k]), 1e-3 * p2.weight[k]);
    total += out.weight[k];
  }
  if (!(total > 0.0)) return false;
  for (double& w : out.weight) w *= (1.0 - p.background) / total;
  return true;
}

bool small_change(double before, double after, const MixtureOptions& o) {
  return std::abs(after - before) <= o.tolerance * std::max(1.0, std::abs(after));
}

// EM accelerated by SQUAREM: each cycle takes two EM steps, extrapolates along them (step length
// bounded, the bound growing after successful steps and shrinking after failed ones) and takes one
// more EM step from there, keeping the extrapolation only if the log-likelihood did not drop (so
// the sequence of cycle starts never loses likelihood). Convergence is tested between two
// consecutive plain EM iterates. `iterations` counts EM steps.
Fit run_em(const Samples& d, Params p, const Bounds& bounds, const MixtureOptions& options) {
  EmMap em{d, bounds, {}, 0};
  Params p1, p2, q, q1;
  Fit fit;
  double max_step = 4.0;   // bound on |alpha|, adapted as steps succeed or fail
  double ll0 = em(p, p1);  // log-likelihood of p; p1 = F(p)
  double ll1 = ll0;
  for (;;) {
    if (em.applications >= options.max_iterations) break;
    ll1 = em(p1, p2);  // of p1; p2 = F(p1)
    if (small_change(ll0, ll1, options) || parameters_settled(p, p1)) {
      fit.converged = true;
      break;
    }
    if (em.applications >= options.max_iterations) break;
    double llq = -std::numeric_limits<double>::infinity();
    if (extrapolate(p, p1, p2, d, bounds, max_step, q)) llq = em(q, q1);
    if (llq >= ll1) {
      max_step *= 4.0;  // the step worked: allow longer ones
    } else {            // no extrapolation, or it lost likelihood: continue from p2
      max_step = std::max(2.0, max_step / 4.0);
      q = p2;
      llq = em(q, q1);
    }
    std::swap(p, q);
    std::swap(p1, q1);
    ll0 = llq;
  }
  fit.iterations = em.applications;
  fit.log_likelihood = d.sample_size * (fit.converged ? ll1 : ll0);
  fit.params = fit.converged ? std::move(p1) : std::move(p);
  return fit;
}

double bic(const Fit& fit, const Samples& d) {
  const int k = fit.params.size();
  const int free = 3 * k - 1;  // the floor is not fitted
  return -2.0 * fit.log_likelihood + free * std::log(d.sample_size);
}

// The sigma bounds of a curve of `length` samples (sigma_max 0: at most the curve's length).
Bounds bounds_for(const MixtureOptions& o, int length) {
  return {o.sigma_min, o.sigma_max > 0.0 ? o.sigma_max : std::max(o.sigma_min, 1.0 * length)};
}

// The starting centres of automatic K: every clear peak of xs (MixtureOptions), in order; the
// highest peak when none is clear.
std::vector<double> clear_peak_centres(const std::vector<double>& xs,
                                       const std::vector<CurvePeak>& peaks,
                                       const MixtureOptions& o) {
  const double level = percentile(xs, 0.95);
  std::vector<double> centres;
  for (const CurvePeak& p : peaks)
    if (p.persistence >= o.clear_relative * p.height && p.persistence >= o.clear_absolute * level)
      centres.push_back(p.index);
  if (centres.empty()) centres.push_back(peaks.front().index);
  std::sort(centres.begin(), centres.end());
  return centres;
}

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

// The starting parameters of automatic K near a previous fit: every centre (a clear peak, in
// order) takes the centre, sigma and mixing weight of the nearest component of `start` within 3 of
// its sigmas that no nearer centre took (greedy by distance), or keeps its fresh start from
// `fresh`; the weights are then scaled to sum to 1 - background again.
Params warm_params(const Params& fresh, const GaussianMixture& start, const Bounds& bounds) {
  Params p = fresh;
  struct Pair {
    double distance;
    int centre, component;
  };
  std::vector<Pair> pairs;
  for (int i = 0; i < p.size(); ++i)
    for (int c = 0; c < static_cast<int>(start.components.size()); ++c) {
      const GaussianComponent& g = start.components[c];
      const double d = std::abs(g.centre - p.centre[i]);
      if (d <= 3.0 * g.sigma) pairs.push_back({d, i, c});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.centre < b.centre);
  });
  std::vector<bool> taken_centre(p.size(), false), taken(start.components.size(), false);
  for (const Pair& q : pairs) {
    if (taken_centre[q.centre] || taken[q.component]) continue;
    taken_centre[q.centre] = taken[q.component] = true;
    const GaussianComponent& g = start.components[q.component];
    p.centre[q.centre] = g.centre;
    p.sigma[q.centre] = std::clamp(g.sigma, bounds.sigma_min, bounds.sigma_max);
    p.weight[q.centre] = g.weight;
  }
  double total = 0.0;
  for (double w : p.weight) total += w;
  if (total > 0.0)
    for (double& w : p.weight) w *= (1.0 - p.background) / total;
  return p;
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
      options.floor_percentile > 0.0 ? percentile(xs, options.floor_percentile) : 0.0;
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
