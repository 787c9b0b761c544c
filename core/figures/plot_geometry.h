// The geometry of a 2D plot in a figure: the mapping from data to figure pixels, "nice" axis
// ticks and their labels, and the reduction of long curves to what a pixel grid can show (so a
// 72k-frame analysis stays a small file). No drawing here; figure_svg.cpp draws with it.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/figures/svg_document.h"

namespace kosei {

// A rectangle of the figure (pixels, y down) showing data x in [x0, x1] left to right and data y
// in [y0, y1] bottom to top. Empty ranges (x1 <= x0) map everything to the left (bottom) edge.
struct PlotRect {
  double left = 0.0, top = 0.0, width = 1.0, height = 1.0;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
  double px(double x) const;          // figure x of data x
  double py(double y) const;          // figure y of data y
  double data_x(double fig_x) const;  // data x at figure x
  SvgPoint at(double x, double y) const { return {px(x), py(y)}; }
};

// About `target` (>= 1) round-numbered ticks (steps 1, 2 or 5 times a power of ten) inside
// [lo, hi], increasing; empty when hi <= lo or a bound is not finite.
std::vector<double> nice_ticks(double lo, double hi, int target);

// A tick value written with as many decimals as the tick step needs (0, 1 or 2), "0" for zero.
std::string tick_label(double value, double step);

// The curve y = values[i] at x = x_start + i * x_step (x_step > 0) as figure points in `rect`,
// from the samples with x in [x0, x1] only. When there are at most two of them per pixel column
// of the rect's width, every one; else, per column, the smallest and the largest sample whose x
// falls in it, in sample order, so that peaks and dips stay visible and the result has at most
// 2 * ceil(width) points. Empty for no values or x_step <= 0.
std::vector<SvgPoint> decimated_samples(std::span<const double> values, double x_start,
                                        double x_step, const PlotRect& rect);

// The curve y = f(x) sampled at every pixel column of `rect` whose data x lies in [from, to]
// (clamped to [x0, x1]), plus both ends; at least two points when the clamped interval is not
// empty (a function entirely outside [x0, x1] gives none). Non-finite values of f count as 0.
std::vector<SvgPoint> sampled_function(const PlotRect& rect, const std::function<double(double)>& f,
                                       double from, double to);

// `points` without those closer than `min_step` pixels (in x and in y) to the last kept point;
// the first and the last point are always kept. For a monotone path in a w x h pixel rectangle
// at most (w + h) / min_step + 2 points remain.
std::vector<SvgPoint> thinned_polyline(std::span<const SvgPoint> points, double min_step);

}  // namespace kosei
