// The Gaussian mixture's starting values: centres from the curve's peaks, widths from their
// half heights, warm starts near a previous fit, and the sigma bounds.
#include <algorithm>
#include <cmath>

#include "core/analysis/gaussian_mixture_em.h"
#include "core/base/quantile.h"

namespace kosei::mixture_detail {
namespace {

// Half width at half height of the bump at `c`, searched no further than [left, right].
double half_width(const std::vector<double>& xs, int c, double left, double right) {
  const double half = 0.5 * xs[c];
  int r = c;
  while (r + 1 <= right && xs[r + 1] >= half) ++r;
  int l = c;
  while (l - 1 >= left && xs[l - 1] >= half) --l;
  return std::max(0.5, static_cast<double>(std::min(r - c, c - l)) + 0.5);
}

}  // namespace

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

// The sigma bounds of a curve of `length` samples (sigma_max 0: at most the curve's length).
Bounds bounds_for(const MixtureOptions& o, int length) {
  return {o.sigma_min, o.sigma_max > 0.0 ? o.sigma_max : std::max(o.sigma_min, 1.0 * length)};
}

// The starting centres of automatic K: every clear peak of xs (MixtureOptions), in order; the
// highest peak when none is clear.
std::vector<double> clear_peak_centres(const std::vector<double>& xs,
                                       const std::vector<CurvePeak>& peaks,
                                       const MixtureOptions& o) {
  const double level = lower_quantile(xs, 0.95);
  std::vector<double> centres;
  for (const CurvePeak& p : peaks)
    if (p.persistence >= o.clear_relative * p.height && p.persistence >= o.clear_absolute * level)
      centres.push_back(p.index);
  if (centres.empty()) centres.push_back(peaks.front().index);
  std::sort(centres.begin(), centres.end());
  return centres;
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

}  // namespace kosei::mixture_detail
