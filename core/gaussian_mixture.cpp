#include "core/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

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

struct Peak {
  int index = 0;
  double height = 0.0;
  double persistence = 0.0;
};

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Local maxima of `x` ranked by persistence (then height, then position), by a union-find sweep
// from the highest sample down: where two rising regions meet, the lower peak dies.
std::vector<Peak> persistent_peaks(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return x[a] > x[b] || (x[a] == x[b] && a < b); });
  std::vector<int> rank(n);
  for (int r = 0; r < n; ++r) rank[order[r]] = r;
  std::vector<int> parent(n, -1);
  std::vector<int> peak_of(n, -1);  // for roots: the sample index of the component's peak
  std::vector<Peak> peaks;
  std::vector<int> peak_slot(n, -1);
  for (int idx : order) {
    parent[idx] = idx;
    peak_of[idx] = idx;
    peak_slot[idx] = static_cast<int>(peaks.size());
    peaks.push_back({idx, x[idx], 0.0});
    for (int nb : {idx - 1, idx + 1}) {
      if (nb < 0 || nb >= n || parent[nb] < 0) continue;
      const int ra = find_root(parent, idx);
      const int rb = find_root(parent, nb);
      if (ra == rb) continue;
      // The component whose peak comes later in the order (lower, or equal and later) dies here.
      const bool a_dies = rank[peak_of[ra]] > rank[peak_of[rb]];
      const int dying = a_dies ? ra : rb;
      const int surviving = a_dies ? rb : ra;
      peaks[peak_slot[peak_of[dying]]].persistence = x[peak_of[dying]] - x[idx];
      parent[dying] = surviving;
    }
  }
  const double lowest = x[order.back()];
  std::vector<Peak> out;
  for (const Peak& p : peaks)
    if (p.persistence > 0.0 || p.index == order.front()) out.push_back(p);
  for (Peak& p : out)  // the global maximum never dies
    if (p.index == order.front()) p.persistence = p.height - lowest;
  std::sort(out.begin(), out.end(), [](const Peak& a, const Peak& b) {
    if (a.persistence != b.persistence) return a.persistence > b.persistence;
    if (a.height != b.height) return a.height > b.height;
    return a.index < b.index;
  });
  return out;
}

// K starting centres: the K most persistent peaks, then midpoints of the widest gaps.
std::vector<double> initial_centres(const std::vector<Peak>& peaks, int k, int length) {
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

Params initial_params(const std::vector<double>& xs, const std::vector<Peak>& peaks, int k,
                      const Samples& data, const Bounds& bounds, double floor_level) {
  Params p;
  p.centre = initial_centres(peaks, k, data.length);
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

// out[t] = scale * exp(-(t - c)^2 / (2 sigma^2)) for t in [0, length), without an exp per sample:
// outwards from the centre, g(t + 1) = g(t) r(t) and r(t + 1) = r(t) q with q = exp(-1/sigma^2),
// re-anchored with a direct exp every 64 samples (relative error below 1e-12). Returns the range
// [first, last) outside which the values underflow to 0 (out is not written there).
std::pair<int, int> gaussian_samples(double c, double sigma, double scale, int length,
                                     double* out) {
  const double a = 0.5 / (sigma * sigma);
  const double q = std::exp(-2.0 * a);
  const int mid = std::clamp(static_cast<int>(std::lround(c)), 0, length - 1);
  std::pair<int, int> range{mid, mid};
  for (const int dir : {1, -1}) {
    int t = dir > 0 ? mid : mid - 1;
    while (t >= 0 && t < length) {
      const double z = t - c;
      double g = scale * std::exp(-a * z * z);
      double r = std::exp(-a * (2.0 * z * dir + 1.0));
      for (int step = 0; step < 64 && t >= 0 && t < length; ++step, t += dir) {
        out[t] = g;
        g *= r;
        r *= q;
      }
      if (g == 0.0) break;  // further out everything underflows
    }
    (dir > 0 ? range.second : range.first) = dir > 0 ? std::min(t, length) : std::max(t + 1, 0);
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
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (int t = ws.ranges[k].first; t < ws.ranges[k].second; ++t) {
      const double r = dens[t] * ws.scale[t];
      const double dt = t - c;
      s0 += r;
      s1 += r * dt;
      s2 += r * dt * dt;
    }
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

Fit run_em(const Samples& d, Params p, const Bounds& bounds, const MixtureOptions& options) {
  Workspace ws;
  Params next;
  Fit fit;
  double previous = -std::numeric_limits<double>::infinity();
  for (int it = 1; it <= options.max_iterations; ++it) {
    const double ll = expectation(d, p, ws);
    maximisation(d, p, ws, bounds, next);
    fit.iterations = it;
    const bool small_change =
        std::abs(ll - previous) <= options.tolerance * std::max(1.0, std::abs(ll));
    const bool settled = parameters_settled(p, next);
    std::swap(p, next);
    previous = ll;
    if (small_change || settled) {
      fit.converged = true;
      break;
    }
  }
  fit.log_likelihood = d.sample_size * expectation(d, p, ws);
  fit.params = std::move(p);
  return fit;
}

double bic(const Fit& fit, const Samples& d) {
  const int k = fit.params.size();
  const int free = 3 * k - 1;  // the floor is not fitted
  return -2.0 * fit.log_likelihood + free * std::log(d.sample_size);
}

Bounds bounds_for(const MixtureOptions& o, int k, int length) {
  Bounds b;
  b.sigma_min = o.sigma_min;
  b.sigma_max = o.sigma_max > 0.0 ? o.sigma_max : std::max(o.sigma_min, length / (2.0 * k));
  return b;
}

Fit fit_k(const Samples& d, const std::vector<double>& xs, const std::vector<Peak>& peaks, int k,
          double floor_level, const MixtureOptions& o) {
  const Bounds bounds = bounds_for(o, k, d.length);
  return run_em(d, initial_params(xs, peaks, k, d, bounds, floor_level), bounds, o);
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
  if (o.components < 0 || o.max_components < 0)
    return "Gaussian mixture: the number of components must be >= 0";
  if (!(o.sigma_min > 0.0) || !std::isfinite(o.sigma_min))
    return "Gaussian mixture: sigma_min must be > 0";
  if (!(o.sigma_max >= 0.0) || (o.sigma_max > 0.0 && o.sigma_max < o.sigma_min))
    return "Gaussian mixture: sigma_max must be 0 (automatic) or >= sigma_min";
  if (!(o.tolerance >= 0.0) || o.max_iterations < 1)
    return "Gaussian mixture: tolerance must be >= 0 and max_iterations >= 1";
  if (!(o.sample_size >= 0.0) || o.patience < 1)
    return "Gaussian mixture: sample_size must be >= 0 and patience >= 1";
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

int automatic_max_components(const MixtureOptions& o, int peak_count, int length) {
  if (o.max_components > 0) return o.max_components;
  const int by_width = static_cast<int>(length / (4.0 * o.sigma_min));
  return std::max(1, std::min({peak_count + 3, by_width, 100}));
}

}  // namespace

Result<GaussianMixture> fit_gaussian_mixture(std::span<const double> curve,
                                             const MixtureOptions& options) {
  if (auto e = validate(curve, options); !e.empty()) return Error{{}, 0, e};
  const Samples data = weighted_samples(curve, options);
  if (!(data.mass > 0.0)) {
    GaussianMixture empty;
    empty.length = data.length;
    return empty;
  }
  std::vector<double> clamped(curve.begin(), curve.end());
  for (double& v : clamped) v = std::max(v, 0.0);
  const std::vector<double> xs = smooth_gaussian(clamped, options.init_smoothing);
  const std::vector<Peak> peaks = persistent_peaks(xs);
  if (options.components > 0)
    return to_mixture(fit_k(data, xs, peaks, options.components, options), data);

  const int k_max = automatic_max_components(options, static_cast<int>(peaks.size()), data.length);
  std::vector<MixtureCandidate> candidates;
  Fit best;
  double best_bic = std::numeric_limits<double>::infinity();
  int best_k = 0;
  for (int k = 1; k <= k_max && k - best_k <= options.patience; ++k) {
    Fit fit = fit_k(data, xs, peaks, k, options);
    const double score = bic(fit, data);
    candidates.push_back({k, fit.log_likelihood, score, fit.iterations, fit.converged});
    if (score < best_bic) {
      best_bic = score;
      best_k = k;
      best = std::move(fit);
    }
  }
  GaussianMixture m = to_mixture(best, data);
  m.candidates = std::move(candidates);
  return m;
}

double component_value(const GaussianComponent& c, double t) {
  const double z = (t - c.centre) / c.sigma;
  return c.amplitude * std::exp(-0.5 * z * z);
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
  const int radius = static_cast<int>(std::ceil(4.0 * sigma));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double total = 0.0;
  for (int k = -radius; k <= radius; ++k)
    total += kernel[k + radius] = std::exp(-0.5 * (k / sigma) * (k / sigma));
  for (double& w : kernel) w /= total;
  const int n = static_cast<int>(x.size());
  for (int t = 0; t < n; ++t) {
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k)
      sum += kernel[k + radius] * x[std::clamp(t + k, 0, n - 1)];
    out[t] = sum;
  }
  return out;
}

}  // namespace kosei
