#include "app/ui/graph_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/editor/actors.h"
#include "app/ui/analysis_options.h"
#include "app/ui/palette.h"
#include "app/ui/plot_axes.h"

namespace kosei {

namespace {

constexpr float kGap = 14.0f;

using palette::colour_u32;
using palette::kBaselineColour;
using palette::kCursorColour;
using palette::kCurveColour;
using palette::kGaussianColour;
using palette::kSegmentColour;
using palette::kSumColour;

// Where the playback time is in the analysis.
struct Cursor {
  int reference_frame = 0;
  int step = 0;             // timeline step
  std::vector<int> frames;  // every performer's aligned frame at `step`
};

// `reference_frame`: the reference's frame at the playback time (actors.h reference_frame_now).
Cursor playback_cursor(const Analysis& a, double reference_frame) {
  Cursor c;
  const int ref_frames = a.performers[static_cast<size_t>(a.reference)].motion.frame_count;
  c.reference_frame = std::clamp(static_cast<int>(std::lround(reference_frame)), 0, ref_frames - 1);
  c.step = timeline_step_at(a.timeline, a.reference, c.reference_frame);
  for (int k = 0; k < static_cast<int>(a.performers.size()); ++k)
    c.frames.push_back(a.timeline.length() > 0 ? a.timeline.frame(c.step, k) : 0);
  return c;
}

// "left_hand", or "hands and feet" for all four limbs together, or the names joined by "+".
std::string effectors_label(const std::vector<BodyPart>& effectors) {
  if (effectors.empty()) return body_part_name(BodyPart::LeftHand);
  if (effectors.size() == kLimbParts.size()) return "hands and feet";
  std::string label = body_part_name(effectors[0]);
  for (size_t i = 1; i < effectors.size(); ++i)
    label += std::string("+") + body_part_name(effectors[i]);
  return label;
}

// The performer colours of the 3D view, by analysis index (same order as state.performers).
glm::vec3 colour_of(const AppState& state, int k) {
  if (k >= 0 && k < static_cast<int>(state.performers.size()))
    return state.performers[static_cast<size_t>(k)].colour;
  return glm::vec3(0.8f);
}

// Shades segment `segment` between bounds[segment] and bounds[segment + 1].
template <typename T>
void shade_segment(ImDrawList* draw, const PlotArea& area, const std::vector<T>& bounds,
                   int segment) {
  if (segment < 0 || segment + 1 >= static_cast<int>(bounds.size())) return;
  draw_band(draw, area, static_cast<double>(bounds[static_cast<size_t>(segment)]),
            static_cast<double>(bounds[static_cast<size_t>(segment) + 1]), palette::kPlotHover);
}

// A segment under the mouse in `area`, given boundaries in its x units; -1 when none.
int hover_segment(const PlotArea& area, const std::vector<int>& bounds) {
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (!area.contains(mouse) || !ImGui::IsWindowHovered()) return -1;
  return segment_of(bounds, area.data_x(mouse.x));
}

void segment_tooltip(int segment, const std::vector<int>& bounds, double fps, const char* unit) {
  if (segment < 0 || segment + 1 >= static_cast<int>(bounds.size())) return;
  const int a = bounds[static_cast<size_t>(segment)], b = bounds[static_cast<size_t>(segment) + 1];
  if (fps > 0.0)
    ImGui::SetTooltip("segment %d: %s %d - %d (%.2f s)", segment + 1, unit, a, b, (b - a) / fps);
  else
    ImGui::SetTooltip("segment %d: %s %d - %d", segment + 1, unit, a, b);
}

// A boundary line's colour: `rgb` with an opacity that grows with the boundary's confidence
// (faint below 0.5, full at 1), so the sure boundaries stand out.
ImU32 confidence_colour(const glm::vec3& rgb, double confidence) {
  const double c = std::clamp(confidence, 0.0, 1.0);
  return colour_u32(rgb, static_cast<float>(0.08 + 0.92 * c * c));
}

// The boundary (index into `positions`, x units of `area`) within 4 pixels of the mouse, or -1.
int hover_boundary(const PlotArea& area, std::span<const double> positions) {
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (!area.contains(mouse) || !ImGui::IsWindowHovered()) return -1;
  int best = -1;
  float nearest = 4.0f;
  for (size_t b = 0; b < positions.size(); ++b) {
    const float d = std::abs(area.px(positions[b]) - mouse.x);
    if (d <= nearest) nearest = d, best = static_cast<int>(b);
  }
  return best;
}

// Draws interior boundaries at `positions` (x units of `area`) with their confidences (entries
// beyond `confidence` count as 1); shows the hovered one's confidence. True when one is hovered.
bool draw_boundaries(ImDrawList* draw, const PlotArea& area, std::span<const double> positions,
                     std::span<const double> confidence, const glm::vec3& rgb, const char* unit) {
  for (size_t b = 0; b < positions.size(); ++b) {
    const double c = b < confidence.size() ? confidence[b] : 1.0;
    draw_vline(draw, area, positions[b], confidence_colour(rgb, c), c >= 0.5 ? 1.5f : 1.0f);
  }
  const int h = hover_boundary(area, positions);
  if (h < 0) return false;
  const double c = static_cast<size_t>(h) < confidence.size() ? confidence[h] : 1.0;
  ImGui::SetTooltip("boundary at %s %.1f: confidence %.2f", unit, positions[h], c);
  return true;
}

// (a) One performer's effector speed over its own frames.
int speed_plot(ImDrawList* draw, const AppState& state, const Analysis& a, int k, ImVec2 lo,
               ImVec2 hi, const Cursor& cursor) {
  const PerformerAnalysis& p = a.performers[static_cast<size_t>(k)];
  const std::span<const double> speed = a.body.speed_of(k);
  const double top =
      speed.empty() ? 1.0 : std::max(1.0, *std::max_element(speed.begin(), speed.end()));
  const PlotArea area = inset_plot(lo, hi, 0.0, std::max(1, p.motion.frame_count - 1), 0.0, top);
  const glm::vec3 colour = colour_of(state, k);
  char title[160];
  std::snprintf(title, sizeof title, "%s%s: %s speed (normalised), %d segments", p.name.c_str(),
                k == a.reference ? " (reference)" : "", effectors_label(a.body.effectors).c_str(),
                std::max(0, static_cast<int>(p.segment_frames.size()) - 1));
  draw_axes(draw, area, title, "frame", true, colour_u32(colour));
  shade_segment(draw, area, p.segment_frames, state.analysis.hovered_segment);
  std::vector<double> interior;
  for (size_t b = 1; b + 1 < p.segment_frames.size(); ++b) interior.push_back(p.segment_frames[b]);
  draw_samples(draw, area, speed, 0.0, 1.0, colour_u32(colour), 2.0f);
  const bool on_line =
      draw_boundaries(draw, area, interior, a.body.stop_confidences(k), colour, "frame");
  draw_vline(draw, area, cursor.frames[static_cast<size_t>(k)], kCursorColour, 2.0f);
  const int hovered = hover_segment(area, p.segment_frames);
  if (hovered >= 0 && !on_line) segment_tooltip(hovered, p.segment_frames, a.fps, "frames");
  return hovered;
}

// (b) The summed speed along the timeline with the fitted mixture and the boundaries.
int mixture_plot(ImDrawList* draw, const AppState& state, const Analysis& a, ImVec2 lo, ImVec2 hi,
                 const Cursor& cursor) {
  const TimelineSegmentation& body = a.body;
  const std::vector<double>& curve = body.speed_curve;
  const GaussianMixture& m = body.mixture;
  const auto model = [&m](double t) { return mixture_value(m, t); };
  double peak = 1.0;
  for (double v : curve) peak = std::max(peak, v);
  for (const GaussianComponent& g : m.components) peak = std::max(peak, model(g.centre));
  const double top = 1.08 * peak;
  const PlotArea area =
      inset_plot(lo, hi, 0.0, std::max<double>(1, a.timeline.length() - 1), 0.0, top);
  char title[160];
  std::snprintf(title, sizeof title, "timeline: %d Gaussians",
                static_cast<int>(body.mixture.components.size()));
  draw_axes(draw, area, title, "", true);
  shade_segment(draw, area, body.boundaries.index, state.analysis.hovered_segment);
  for (double b : a.baseline.boundaries.position)
    draw_vline(draw, area, b, kBaselineColour, 1.5f, 0.08f);
  draw_samples(draw, area, curve, 0.0, 1.0, kCurveColour, 1.0f);
  // The sum first and thick, every Gaussian on top of it thin: both stay visible where they agree.
  draw_function(draw, area, model, kSumColour, 3.0f);
  for (const GaussianComponent& g : body.mixture.components)  // negligible beyond 5 sigma
    draw_function(
        draw, area, [&g](double t) { return component_value(g, t); }, kGaussianColour, 1.0f,
        g.centre - 5.0 * g.sigma, g.centre + 5.0 * g.sigma);
  const std::span<const double> interior =
      body.boundaries.position.size() > 2 ? std::span<const double>(body.boundaries.position)
                                                .subspan(1, body.boundaries.position.size() - 2)
                                          : std::span<const double>();
  const std::span<const double> confidence =
      body.confidence.size() > 2
          ? std::span<const double>(body.confidence).subspan(1, body.confidence.size() - 2)
          : std::span<const double>();
  const bool on_line = draw_boundaries(draw, area, interior, confidence, glm::vec3(1.0f), "step");
  draw_vline(draw, area, cursor.step, kCursorColour, 2.0f);
  const LegendEntry legend[] = {{"speed", kCurveColour, 1.5f},
                                {"Gaussians", kGaussianColour, 1.5f},
                                {"sum", kSumColour, 3.0f},
                                {"boundaries (opacity: confidence)", kSegmentColour, 1.5f},
                                {"speed minima", kBaselineColour, 2.0f}};
  draw_legend(draw, area, legend, area.lo.x + ImGui::CalcTextSize(title).x + 16.0f);
  const int hovered = hover_segment(area, body.boundaries.index);
  if (hovered >= 0 && !on_line) segment_tooltip(hovered, body.boundaries.index, 0.0, "steps");
  return hovered;
}

// (c) The warping paths against the reference.
int dtw_plot(ImDrawList* draw, const AppState& state, const Analysis& a, ImVec2 lo, ImVec2 hi,
             const Cursor& cursor) {
  const PerformerAnalysis& ref = a.performers[static_cast<size_t>(a.reference)];
  int y_max = 1;
  for (const PerformerAnalysis& p : a.performers) y_max = std::max(y_max, p.motion.frame_count - 1);
  const PlotArea area =
      inset_plot(lo, hi, 0.0, std::max(1, ref.motion.frame_count - 1), 0.0, y_max);
  char title[160];
  std::snprintf(title, sizeof title, "DTW: %s frame",
                a.performers.size() == 2
                    ? a.performers[static_cast<size_t>(1 - a.reference)].name.c_str()
                    : "performer");
  draw_axes(draw, area, title, "reference frame", true);
  shade_segment(draw, area, ref.segment_frames, state.analysis.hovered_segment);
  draw->PushClipRect(area.lo, area.hi, true);
  draw->AddLine(ImVec2(area.px(0), area.py(0)), ImVec2(area.px(area.x1), area.py(area.y1)),
                palette::kPlotFrame, 1.0f);
  for (int k = 0; k < static_cast<int>(a.alignments.size()); ++k) {
    const std::vector<DtwStep>& path = a.alignments[static_cast<size_t>(k)].path;
    if (k == a.reference || path.empty()) continue;
    const PerformerAnalysis& p = a.performers[static_cast<size_t>(k)];
    for (int f : p.segment_frames)
      draw->AddLine(ImVec2(area.lo.x, area.py(f)), ImVec2(area.lo.x + 6.0f, area.py(f)),
                    colour_u32(colour_of(state, k)), 1.5f);
    std::vector<ImVec2> points;
    const size_t stride = std::max<size_t>(1, path.size() / 2000);
    for (size_t s = 0; s < path.size(); s += stride)
      points.emplace_back(area.px(path[s].i), area.py(path[s].j));
    points.emplace_back(area.px(path.back().i), area.py(path.back().j));
    draw->AddPolyline(points.data(), static_cast<int>(points.size()),
                      colour_u32(colour_of(state, k)), ImDrawFlags_None, 2.0f);
    const ImVec2 at(area.px(cursor.reference_frame),
                    area.py(cursor.frames[static_cast<size_t>(k)]));
    draw->AddCircleFilled(at, 4.0f, kCursorColour);
  }
  draw->PopClipRect();
  for (int f : ref.segment_frames)
    draw->AddLine(ImVec2(area.px(f), area.hi.y - 6.0f), ImVec2(area.px(f), area.hi.y),
                  colour_u32(colour_of(state, a.reference)), 1.5f);
  draw_vline(draw, area, cursor.reference_frame, kCursorColour, 1.0f);
  const int hovered = hover_segment(area, ref.segment_frames);
  if (hovered >= 0) segment_tooltip(hovered, ref.segment_frames, a.fps, "reference frames");
  return hovered;
}

void draw_graphs(AppState& state, const Analysis& a) {
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (avail.x < 200.0f || avail.y < 120.0f) return;
  const ImVec2 hi(lo.x + avail.x, lo.y + avail.y);
  const float square = std::min(avail.y, 0.32f * avail.x);
  const float left_hi = hi.x - square - kGap;
  const Cursor cursor = playback_cursor(a, reference_frame_now(state));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const int count = static_cast<int>(a.performers.size());
  const float speed_height = 0.56f * avail.y;
  const float row = speed_height / static_cast<float>(count);
  int hovered = -1;
  for (int k = 0; k < count; ++k) {
    const float y = lo.y + row * static_cast<float>(k);
    hovered = std::max(
        hovered, speed_plot(draw, state, a, k, ImVec2(lo.x, y), ImVec2(left_hi, y + row), cursor));
  }
  hovered = std::max(hovered, mixture_plot(draw, state, a, ImVec2(lo.x, lo.y + speed_height + 4.0f),
                                           ImVec2(left_hi, hi.y), cursor));
  hovered = std::max(hovered, dtw_plot(draw, state, a, ImVec2(hi.x - square, lo.y), hi, cursor));
  state.analysis.hovered_segment = hovered;
  ImGui::Dummy(avail);
}

}  // namespace

float graph_panel_height(float display_height) {
  return std::clamp(0.44f * display_height, 240.0f, 520.0f);
}

int segment_of(const std::vector<int>& bounds, double x) {
  if (bounds.size() < 2 || x < bounds.front() || x > bounds.back()) return -1;
  const auto it = std::upper_bound(bounds.begin(), bounds.end(), x);
  const int i = static_cast<int>(it - bounds.begin()) - 1;
  return std::min(i, static_cast<int>(bounds.size()) - 2);
}

void draw_graph_panel(AppState& state, float x, float y, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  if (!ImGui::Begin(kGraphWindowTitle, nullptr, flags)) {
    ImGui::End();
    return;
  }
  ImGui::TextDisabled("ANALYSIS");
  ImGui::SameLine();
  draw_analysis_options(state);
  ImGui::Spacing();
  if (const std::shared_ptr<const Analysis> a = state.analysis.result; a)
    draw_graphs(state, *a);
  else if (!state.analysis.status.error.empty())
    ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.58f, 1.0f), "%s", state.analysis.status.error.c_str());
  ImGui::End();
}

}  // namespace kosei
