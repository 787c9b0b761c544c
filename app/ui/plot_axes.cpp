#include "app/ui/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/ui/palette.h"

namespace kosei {

namespace {

constexpr float kLeftRoom = 44.0f;    // y tick labels
constexpr float kBottomRoom = 18.0f;  // x tick labels
constexpr float kTopRoom = 20.0f;     // title line

ImU32 text_colour(float alpha = 1.0f) {
  return ImGui::GetColorU32(ImGuiCol_Text, alpha);
}

void format_tick(char* out, size_t size, double value, double step) {
  if (step >= 1.0 || value == 0.0)
    std::snprintf(out, size, "%.0f", value);
  else if (step >= 0.1)
    std::snprintf(out, size, "%.1f", value);
  else
    std::snprintf(out, size, "%.2f", value);
}

}  // namespace

float PlotArea::px(double x) const {
  const double u = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
  return lo.x + static_cast<float>(u) * (hi.x - lo.x);
}

float PlotArea::py(double y) const {
  const double u = y1 > y0 ? (y - y0) / (y1 - y0) : 0.0;
  return hi.y - static_cast<float>(u) * (hi.y - lo.y);
}

double PlotArea::data_x(float screen_x) const {
  const double width = std::max(1.0f, hi.x - lo.x);
  return x0 + (x1 - x0) * static_cast<double>(screen_x - lo.x) / width;
}

PlotArea inset_plot(ImVec2 outer_lo, ImVec2 outer_hi, double x0, double x1, double y0, double y1,
                    bool x_labels) {
  PlotArea area;
  area.lo = ImVec2(outer_lo.x + kLeftRoom, outer_lo.y + kTopRoom);
  area.hi = ImVec2(std::max(area.lo.x + 10.0f, outer_hi.x - 6.0f),
                   std::max(area.lo.y + 10.0f, outer_hi.y - (x_labels ? kBottomRoom : 4.0f)));
  area.x0 = x0;
  area.x1 = x1 > x0 ? x1 : x0 + 1.0;
  area.y0 = y0;
  area.y1 = y1 > y0 ? y1 : y0 + 1.0;
  return area;
}

void draw_axes(ImDrawList* draw, const PlotArea& area, const char* title, const char* x_title,
               bool x_labels, ImU32 title_colour) {
  draw->AddRectFilled(area.lo, area.hi, palette::kPlotBackground);
  const int x_target = std::max(2, static_cast<int>((area.hi.x - area.lo.x) / 90.0f));
  const int y_target = std::max(2, static_cast<int>((area.hi.y - area.lo.y) / 28.0f));
  const std::vector<double> xs = nice_ticks(area.x0, area.x1, x_target);
  const std::vector<double> ys = nice_ticks(area.y0, area.y1, y_target);
  const double x_step = xs.size() > 1 ? xs[1] - xs[0] : 1.0;
  const double y_step = ys.size() > 1 ? ys[1] - ys[0] : 1.0;
  char label[32];
  for (double x : xs) {
    const float sx = std::round(area.px(x));
    draw->AddLine(ImVec2(sx, area.lo.y), ImVec2(sx, area.hi.y), palette::kPlotGrid);
    if (!x_labels) continue;
    format_tick(label, sizeof label, x, x_step);
    const float w = ImGui::CalcTextSize(label).x;
    if (sx + 0.5f * w > area.hi.x + 10.0f) continue;  // would stick out into the next plot
    draw->AddText(ImVec2(sx - 0.5f * w, area.hi.y + 2.0f), text_colour(0.6f), label);
  }
  const float line = ImGui::GetTextLineHeight();
  for (double y : ys) {
    const float sy = std::round(area.py(y));
    draw->AddLine(ImVec2(area.lo.x, sy), ImVec2(area.hi.x, sy), palette::kPlotGrid);
    format_tick(label, sizeof label, y, y_step);
    const float w = ImGui::CalcTextSize(label).x;
    const float ty = std::clamp(sy - 0.5f * line, area.lo.y - 0.5f * line, area.hi.y - 0.5f * line);
    draw->AddText(ImVec2(area.lo.x - w - 6.0f, ty), text_colour(0.6f), label);
  }
  draw->AddRect(area.lo, area.hi, palette::kPlotFrame);
  draw->AddText(ImVec2(area.lo.x, area.lo.y - line - 3.0f),
                title_colour != 0 ? title_colour : text_colour(0.95f), title);
  if (x_title != nullptr && x_title[0] != '\0') {
    const float w = ImGui::CalcTextSize(x_title).x;
    const float title_end = area.lo.x + ImGui::CalcTextSize(title).x + 12.0f;
    if (area.hi.x - w >= title_end)  // left out when it would run into the title
      draw->AddText(ImVec2(area.hi.x - w, area.lo.y - line - 3.0f), text_colour(0.5f), x_title);
  }
}

void draw_samples(ImDrawList* draw, const PlotArea& area, std::span<const double> values,
                  double x_start, double x_step, ImU32 colour, float thickness) {
  if (values.empty() || x_step <= 0.0) return;
  std::vector<ImVec2> points;
  const int columns = std::max(1, static_cast<int>(area.hi.x - area.lo.x));
  const double samples_per_column = (area.x1 - area.x0) / x_step / columns;
  const auto n = static_cast<long>(values.size());
  if (samples_per_column <= 2.0) {
    points.reserve(values.size());
    for (long i = 0; i < n; ++i) {
      const double x = x_start + static_cast<double>(i) * x_step;
      points.emplace_back(area.px(x), area.py(values[static_cast<size_t>(i)]));
    }
  } else {
    points.reserve(static_cast<size_t>(columns) + 1);
    for (int c = 0; c <= columns; ++c) {
      const double a = (area.data_x(area.lo.x + static_cast<float>(c)) - x_start) / x_step;
      const double b = (area.data_x(area.lo.x + static_cast<float>(c + 1)) - x_start) / x_step;
      const long i0 = std::clamp(static_cast<long>(std::floor(a)), 0L, n - 1);
      const long i1 = std::clamp(static_cast<long>(std::ceil(b)), i0 + 1, n);
      const double peak = *std::max_element(values.begin() + i0, values.begin() + i1);
      points.emplace_back(area.lo.x + static_cast<float>(c), area.py(peak));
    }
  }
  draw->PushClipRect(area.lo, area.hi, true);
  draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None,
                    thickness);
  draw->PopClipRect();
}

void draw_function(ImDrawList* draw, const PlotArea& area, const std::function<double(double)>& f,
                   ImU32 colour, float thickness) {
  draw_function(draw, area, f, colour, thickness, area.x0, area.x1);
}

void draw_function(ImDrawList* draw, const PlotArea& area, const std::function<double(double)>& f,
                   ImU32 colour, float thickness, double from, double to) {
  const float left = std::clamp(std::floor(area.px(std::min(from, to))), area.lo.x, area.hi.x);
  const float right = std::clamp(std::ceil(area.px(std::max(from, to))), area.lo.x, area.hi.x);
  const int columns = static_cast<int>(right - left);
  if (columns < 1) return;
  std::vector<ImVec2> points;
  points.reserve(static_cast<size_t>(columns) + 1);
  for (int c = 0; c <= columns; ++c) {
    const float sx = left + static_cast<float>(c);
    points.emplace_back(sx, area.py(f(area.data_x(sx))));
  }
  draw->PushClipRect(area.lo, area.hi, true);
  draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None,
                    thickness);
  draw->PopClipRect();
}

void draw_vline(ImDrawList* draw, const PlotArea& area, double x, ImU32 colour, float thickness,
                float fraction) {
  if (x < area.x0 || x > area.x1) return;
  const float sx = std::round(area.px(x)) + 0.5f;
  const float top = area.hi.y - fraction * (area.hi.y - area.lo.y);
  draw->AddLine(ImVec2(sx, top), ImVec2(sx, area.hi.y), colour, thickness);
}

void draw_band(ImDrawList* draw, const PlotArea& area, double a, double b, ImU32 colour) {
  const float l = std::clamp(area.px(std::min(a, b)), area.lo.x, area.hi.x);
  const float r = std::clamp(area.px(std::max(a, b)), area.lo.x, area.hi.x);
  draw->AddRectFilled(ImVec2(l, area.lo.y), ImVec2(r, area.hi.y), colour);
}

void draw_legend(ImDrawList* draw, const PlotArea& area, std::span<const LegendEntry> entries,
                 float min_x) {
  const float line = ImGui::GetTextLineHeight();
  const float swatch = 16.0f, inner = 5.0f, spacing = 14.0f;
  const auto width = [&](const LegendEntry& e) {
    return swatch + inner + ImGui::CalcTextSize(e.text).x + spacing;
  };
  float x = area.hi.x + spacing;
  for (const LegendEntry& e : entries) x -= width(e);
  while (!entries.empty() && x < min_x) {  // too narrow: leave out entries from the front
    x += width(entries.front());
    entries = entries.subspan(1);
  }
  const float y = area.lo.y - line - 3.0f;
  for (const LegendEntry& e : entries) {
    const float mid = std::round(y + 0.5f * line) + 0.5f;
    draw->AddLine(ImVec2(x, mid), ImVec2(x + swatch, mid), e.colour, e.thickness);
    draw->AddText(ImVec2(x + swatch + inner, y), text_colour(0.8f), e.text);
    x += width(e);
  }
}

}  // namespace kosei
