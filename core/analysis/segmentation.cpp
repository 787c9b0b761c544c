#include "core/analysis/segmentation.h"

#include <algorithm>
#include <cmath>

namespace kosei {
namespace {

double mixture_value(std::span<const GaussianComponent> components, double t) {
  double sum = 0.0;
  for (const GaussianComponent& c : components) sum += component_value(c, t);
  return sum;
}

// The minimum of the mixture on [lo, hi]: a scan at quarter-sample steps, then golden-section
// refinement around the best sample.
double mixture_minimum(std::span<const GaussianComponent> components, double lo, double hi) {
  const int steps = std::max(1, static_cast<int>(std::ceil((hi - lo) * 4.0)));
  const double h = (hi - lo) / steps;
  int best = 0;
  double best_value = mixture_value(components, lo);
  for (int s = 1; s <= steps; ++s) {
    const double v = mixture_value(components, lo + s * h);
    if (v < best_value) {
      best_value = v;
      best = s;
    }
  }
  double a = std::max(lo, lo + (best - 1) * h);
  double b = std::min(hi, lo + (best + 1) * h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60 && b - a > 1e-10; ++it) {
    const double x1 = b - g * (b - a);
    const double x2 = a + g * (b - a);
    if (mixture_value(components, x1) <= mixture_value(components, x2))
      b = x2;
    else
      a = x1;
  }
  return 0.5 * (a + b);
}

// Appends t if it lies strictly between the last boundary and `end` both as a position and
// after rounding.
void append_boundary(SegmentBoundaries& out, double t, double end) {
  const int rounded = static_cast<int>(std::lround(t));
  if (!(t > out.position.back() && t < end)) return;
  if (rounded <= out.index.back() || rounded >= static_cast<int>(std::lround(end))) return;
  out.position.push_back(t);
  out.index.push_back(rounded);
}

SegmentBoundaries start_boundaries(int length) {
  SegmentBoundaries out;
  if (length >= 1) {
    out.position.push_back(0.0);
    out.index.push_back(0);
  }
  return out;
}

void finish_boundaries(SegmentBoundaries& out, int length) {
  if (length < 2) return;
  out.position.push_back(length - 1.0);
  out.index.push_back(length - 1);
}

}  // namespace

std::optional<double> gaussian_intersection(const GaussianComponent& a,
                                            const GaussianComponent& b) {
  if (!(a.amplitude > 0.0 && b.amplitude > 0.0) || a.centre == b.centre) return std::nullopt;
  const GaussianComponent& p = a.centre < b.centre ? a : b;  // left
  const GaussianComponent& q = a.centre < b.centre ? b : a;  // right
  // f(t) = log(A_p / A_q) - (t - c_p)^2 / 2 s_p^2 + (t - c_q)^2 / 2 s_q^2, in tau = t - mid.
  const double mid = 0.5 * (p.centre + q.centre);
  const double dp = p.centre - mid;
  const double dq = q.centre - mid;
  const double ip = 0.5 / (p.sigma * p.sigma);
  const double iq = 0.5 / (q.sigma * q.sigma);
  const double log_ratio = std::log(p.amplitude) - std::log(q.amplitude);
  auto f = [&](double tau) {
    return log_ratio - (tau - dp) * (tau - dp) * ip + (tau - dq) * (tau - dq) * iq;
  };
  // f(dp) > f(dq) always, so a root lies between the centres iff f(dp) >= 0 >= f(dq).
  if (!(f(dp) >= 0.0 && f(dq) <= 0.0)) return std::nullopt;
  const double qa = iq - ip;
  const double qb = 2.0 * (dp * ip - dq * iq);
  const double qc = log_ratio - dp * dp * ip + dq * dq * iq;
  // Stable roots of qa tau^2 + qb tau + qc (qb != 0 because the centres differ).
  const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
  const double r = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
  const double roots[2] = {qa != 0.0 ? r / qa : qc / r, qc / r};
  // The root inside [dp, dq]; rounding can put it a hair outside, so take the nearer one.
  auto outside = [&](double tau) { return std::max({0.0, dp - tau, tau - dq}); };
  const double tau = outside(roots[0]) <= outside(roots[1]) ? roots[0] : roots[1];
  return mid + std::clamp(tau, dp, dq);
}

SegmentBoundaries segment_by_mixture(const GaussianMixture& mixture,
                                     const MixtureSegmentOptions& options) {
  SegmentBoundaries out = start_boundaries(mixture.length);
  if (mixture.length < 1) return out;
  double top = 0.0;
  for (const GaussianComponent& c : mixture.components) top = std::max(top, c.amplitude);
  std::vector<GaussianComponent> kept;
  for (const GaussianComponent& c : mixture.components)
    if (c.amplitude > 0.0 && c.amplitude >= options.min_relative_amplitude * top) kept.push_back(c);
  std::stable_sort(kept.begin(), kept.end(),
                   [](const auto& x, const auto& y) { return x.centre < y.centre; });
  const double end = mixture.length - 1.0;
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    if (!(kept[k + 1].centre > kept[k].centre)) continue;
    const std::optional<double> cut = gaussian_intersection(kept[k], kept[k + 1]);
    append_boundary(out, cut ? *cut : mixture_minimum(kept, kept[k].centre, kept[k + 1].centre),
                    end);
  }
  finish_boundaries(out, mixture.length);
  return out;
}

SegmentBoundaries segment_by_speed_minima(std::span<const double> speed,
                                          const SpeedMinimaOptions& options) {
  const int length = static_cast<int>(speed.size());
  SegmentBoundaries out = start_boundaries(length);
  const std::vector<double> s = smooth_gaussian(speed, options.smoothing_sigma);
  for (int t = 1; t + 1 < length; ++t) {
    const bool minimum = s[t] - s[t - 1] < 0.0 && s[t + 1] - s[t] >= 0.0;
    if (minimum && t - out.index.back() >= options.min_separation)
      append_boundary(out, t, length - 1.0);
  }
  finish_boundaries(out, length);
  return out;
}

PathFrame path_frame(std::span<const DtwStep> path, double p) {
  const double last = static_cast<double>(path.size() - 1);
  const double q = std::clamp(p, 0.0, last);
  const auto k = static_cast<std::size_t>(std::floor(q));
  const double f = q - static_cast<double>(k);
  const DtwStep& a = path[k];
  const DtwStep& b = path[std::min(k + 1, path.size() - 1)];
  return {a.i + f * (b.i - a.i), a.j + f * (b.j - a.j)};
}

std::vector<PathFrame> path_frames(std::span<const DtwStep> path,
                                   const SegmentBoundaries& boundaries) {
  std::vector<PathFrame> out;
  out.reserve(boundaries.position.size());
  for (double p : boundaries.position) out.push_back(path_frame(path, p));
  return out;
}

}  // namespace kosei
