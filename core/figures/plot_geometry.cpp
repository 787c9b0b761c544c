#include "core/figures/plot_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kosei {

double PlotRect::px(double x) const {
  const double u = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
  return left + u * width;
}

double PlotRect::py(double y) const {
  const double u = y1 > y0 ? (y - y0) / (y1 - y0) : 0.0;
  return bottom() - u * height;
}

double PlotRect::data_x(double fig_x) const {
  return x0 + (x1 - x0) * (fig_x - left) / std::max(width, 1e-9);
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step);
  for (double n = first; n * step <= hi + 1e-9 * step; n += 1.0) {
    const double t = n * step;
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = value == 0.0 || step >= 1.0 ? 0 : step >= 0.1 ? 1 : 2;
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return std::string(buffer) == "-0" ? "0" : buffer;
}

std::vector<SvgPoint> decimated_samples(std::span<const double> values, double x_start,
                                        double x_step, const PlotRect& rect) {
  std::vector<SvgPoint> points;
  if (values.empty() || !(x_step > 0.0)) return points;
  const auto n = static_cast<long>(values.size());
  // Sample index of x, with a little slack so that x = x_start + i * x_step itself maps to i.
  const auto index_at = [&](double x) { return std::ceil((x - x_start) / x_step - 1e-9); };
  const long lo = static_cast<long>(std::clamp(index_at(rect.x0), 0.0, static_cast<double>(n)));
  const long hi =
      static_cast<long>(std::clamp(std::floor((rect.x1 - x_start) / x_step + 1e-9) + 1.0, 0.0,
                                   static_cast<double>(n)));  // exclusive
  const auto point = [&](long i) {
    return rect.at(x_start + static_cast<double>(i) * x_step, values[static_cast<size_t>(i)]);
  };
  const long columns = std::max(1L, static_cast<long>(std::ceil(rect.width)));
  if (hi - lo <= 2 * columns) {
    for (long i = lo; i < hi; ++i) points.push_back(point(i));
    return points;
  }
  points.reserve(2 * static_cast<size_t>(columns));
  const double dx = (rect.x1 - rect.x0) / static_cast<double>(columns);
  long begin = lo;
  for (long c = 0; c < columns; ++c) {
    const double edge = rect.x0 + static_cast<double>(c + 1) * dx;
    const long end =
        c + 1 == columns ? hi : std::clamp(static_cast<long>(index_at(edge)), begin, hi);
    if (end > begin) {
      const auto first = values.begin() + begin, last = values.begin() + end;
      const long i_min = std::min_element(first, last) - values.begin();
      const long i_max = std::max_element(first, last) - values.begin();
      points.push_back(point(std::min(i_min, i_max)));
      if (i_min != i_max) points.push_back(point(std::max(i_min, i_max)));
    }
    begin = end;
  }
  return points;
}

std::vector<SvgPoint> sampled_function(const PlotRect& rect, const std::function<double(double)>& f,
                                       double from, double to) {
  std::vector<SvgPoint> points;
  const double a = std::max(std::min(from, to), rect.x0);
  const double b = std::min(std::max(from, to), rect.x1);
  if (!(b >= a)) return points;
  const auto value = [&f](double x) {
    const double y = f(x);
    return std::isfinite(y) ? y : 0.0;
  };
  points.push_back(rect.at(a, value(a)));
  const double right = rect.px(b);
  for (double column = std::floor(rect.px(a)) + 1.0; column < right; column += 1.0) {
    const double x = rect.data_x(column);
    points.push_back({column, rect.py(value(x))});
  }
  points.push_back(rect.at(b, value(b)));
  return points;
}

std::vector<SvgPoint> thinned_polyline(std::span<const SvgPoint> points, double min_step) {
  std::vector<SvgPoint> kept;
  if (points.empty()) return kept;
  kept.push_back(points.front());
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    const SvgPoint& last = kept.back();
    if (std::max(std::abs(points[i].x - last.x), std::abs(points[i].y - last.y)) >= min_step)
      kept.push_back(points[i]);
  }
  if (points.size() > 1) kept.push_back(points.back());
  return kept;
}

}  // namespace kosei
