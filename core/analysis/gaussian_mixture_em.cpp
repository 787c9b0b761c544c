// The Gaussian mixture's EM: the E and M steps over the weighted samples and their SQUAREM
// acceleration.
#include "core/analysis/gaussian_mixture_em.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace kosei::mixture_detail {
namespace {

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

}  // namespace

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

}  // namespace kosei::mixture_detail
