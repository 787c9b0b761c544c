// A 2D plot drawn with an ImGui draw list (Debian ships no ImPlot): the mapping from data to
// screen, "nice" ticks, a framed area with grid, tick labels and axis titles, and curves. Used by
// graph_panel.cpp only.
#pragma once

#include <imgui.h>

#include <functional>
#include <span>
#include <vector>

#include "core/figures/plot_geometry.h"

namespace kosei {

// A rectangle of the screen showing data x in [x0, x1] left to right, y in [y0, y1] bottom to top.
struct PlotArea {
  ImVec2 lo, hi;  // screen pixels, lo = top-left
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  float px(double x) const;  // screen x of data x
  float py(double y) const;  // screen y of data y
  double data_x(float screen_x) const;
  bool contains(ImVec2 p) const { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; }
};

// Ticks come from core/figures/plot_geometry.h nice_ticks() (the figures' SVG uses the same).

// Shrinks `outer` by room for tick labels (left, bottom) and a title line (top), and returns the
// plot area for the data ranges given.
PlotArea inset_plot(ImVec2 outer_lo, ImVec2 outer_hi, double x0, double x1, double y0, double y1,
                    bool x_labels = true);

// Background, grid at the ticks, frame, tick labels (x below when `x_labels`, y on the left),
// `title` above the area's top-left corner (in `title_colour`, 0 = the text colour) and `x_title`
// above its top-right corner.
void draw_axes(ImDrawList* draw, const PlotArea& area, const char* title, const char* x_title,
               bool x_labels = true, ImU32 title_colour = 0);

// The curve y = values[i] at x = x_start + i * x_step, clipped to the area. Long curves are
// reduced to the largest value per pixel column (peaks stay visible).
void draw_samples(ImDrawList* draw, const PlotArea& area, std::span<const double> values,
                  double x_start, double x_step, ImU32 colour, float thickness);

// The curve y = f(x) sampled once per pixel column across the area, or only where x lies in
// [from, to] (clamped to the area).
void draw_function(ImDrawList* draw, const PlotArea& area, const std::function<double(double)>& f,
                   ImU32 colour, float thickness);
void draw_function(ImDrawList* draw, const PlotArea& area, const std::function<double(double)>& f,
                   ImU32 colour, float thickness, double from, double to);

// A vertical line at data x over the whole height (or only its bottom `fraction` of it).
void draw_vline(ImDrawList* draw, const PlotArea& area, double x, ImU32 colour, float thickness,
                float fraction = 1.0f);

// A shaded band between data x = a and x = b over the whole height.
void draw_band(ImDrawList* draw, const PlotArea& area, double a, double b, ImU32 colour);

// Legend entries (a short line in the colour, then the text) in one row on the title line of the
// area, ending at its right edge; leading entries are left out while the row would start left of
// `min_x` (e.g. the end of the title).
struct LegendEntry {
  const char* text;
  ImU32 colour;
  float thickness;
};
void draw_legend(ImDrawList* draw, const PlotArea& area, std::span<const LegendEntry> entries,
                 float min_x);

}  // namespace kosei
