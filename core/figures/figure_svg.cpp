#include "core/figures/figure_svg.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/figures/plot_geometry.h"
#include "core/figures/svg_document.h"

namespace kosei {

namespace {

// Figure layout, pixels.
constexpr double kMargin = 16.0;
constexpr double kGap = 20.0;
constexpr double kTitleRoom = 30.0;  // figure title line
constexpr double kLeftRoom = 46.0;   // y tick labels
constexpr double kRightRoom = 8.0;
constexpr double kTopRoom = 22.0;     // panel title line
constexpr double kBottomRoom = 18.0;  // x tick labels
constexpr double kAxisTitleRoom = 16.0;
constexpr double kLegendRow = 18.0;
constexpr double kLegendWidth = 180.0;  // room for the legend's longest fixed entry
constexpr double kSpeedShare = 0.56;    // of the height, for the per-performer speed panels

// Font sizes and the estimated advance of one character, as a fraction of the size.
constexpr double kTickFont = 10.0;
constexpr double kPanelFont = 12.0;
constexpr double kLegendFont = 11.0;
constexpr double kCharWidth = 0.56;

// Colours for print on white.
constexpr const char* kDefaultPerformerColours[] = {"#f59e47", "#4dc2e0", "#ad8af5", "#85d16b"};
constexpr const char* kTextColour = "#1d1f24";
constexpr const char* kMutedColour = "#5f6670";
constexpr const char* kGridColour = "#e6e8ec";
constexpr const char* kFrameColour = "#9aa0aa";
constexpr const char* kCurveColour = "#2b2f36";
constexpr const char* kGaussianColour = "#d0457a";
constexpr const char* kSumColour = "#a9b3c4";
constexpr const char* kSegmentColour = "#6b7280";
constexpr const char* kBaselineColour = "#23a05a";
constexpr const char* kSegmentDash = "3 2";

// An outer rectangle of the figure given to one panel or the legend.
struct Box {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
};

struct Layout {
  std::vector<Box> speed;  // one per performer
  Box mixture, dtw, legend;
};

// What every panel needs besides the analysis.
struct Style {
  std::vector<std::string> colours;  // per performer
  bool seconds = false;              // performer frames shown as seconds
  double frame_scale = 1.0;          // x units per performer frame
};

size_t code_points(std::string_view s) {
  return static_cast<size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

double text_width(std::string_view s, double font_size) {
  return static_cast<double>(code_points(s)) * kCharWidth * font_size;
}

// Byte offsets of the code points of `s`, then s.size().
std::vector<size_t> code_point_starts(std::string_view s) {
  std::vector<size_t> starts;
  for (size_t i = 0; i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) starts.push_back(i);
  starts.push_back(s.size());
  return starts;
}

constexpr const char* kEllipsis = "\xE2\x80\xA6";  // U+2026

// `s` when it has at most max_chars code points (at least 4 are kept), else its beginning and
// its end around an ellipsis (a name: both ends tell takes apart), max_chars in all.
std::string fit_name(const std::string& s, double max_chars) {
  const std::vector<size_t> at = code_point_starts(s);
  const size_t n = at.size() - 1, limit = static_cast<size_t>(std::max(4.0, max_chars));
  if (n <= limit) return s;
  const size_t head = (limit - 1) / 2, tail = limit - 1 - head;
  return s.substr(0, at[head]) + kEllipsis + s.substr(at[n - tail]);
}

// `s` cut at the end with an ellipsis to at most max_chars code points (at least 4).
std::string fit_end(const std::string& s, double max_chars) {
  const std::vector<size_t> at = code_point_starts(s);
  const size_t n = at.size() - 1, limit = static_cast<size_t>(std::max(4.0, max_chars));
  if (n <= limit) return s;
  return s.substr(0, at[limit - 1]) + kEllipsis;
}

std::string stroke(std::string_view colour, double width) {
  return svg_attr("fill", "none") + svg_attr("stroke", colour) + svg_attr("stroke-width", width);
}

std::string text_style(double size, std::string_view colour) {
  return svg_attr("font-size", size) + svg_attr("fill", colour);
}

Layout figure_layout(double width, double height, bool has_title, int performers, int legend_rows) {
  const double x = kMargin, y = kMargin + (has_title ? kTitleRoom : 0.0);
  const double cw = width - 2.0 * kMargin, ch = height - y - kMargin;
  const double legend_h = legend_rows * kLegendRow + 10.0;
  const double side = std::clamp(std::min(0.36 * cw, ch - legend_h - kGap), 120.0, ch);
  const double column = std::max(side, kLegendWidth);  // the DTW square right-aligned in it
  const double left_w = cw - column - kGap;
  Layout l;
  l.dtw = {x + cw - column, y, column, side};
  l.legend = {l.dtw.x, y + side + kGap, column, std::max(0.0, ch - side - kGap)};
  const double speed_h = kSpeedShare * ch;
  const double row = speed_h / std::max(1, performers);
  for (int k = 0; k < performers; ++k) l.speed.push_back({x, y + row * k, left_w, row});
  l.mixture = {x, y + speed_h + 6.0, left_w, ch - speed_h - 6.0};
  return l;
}

// The plot area inside `box` (room for tick labels and a title line) for the data ranges given.
PlotRect inset(const Box& box, double x1, double y1, double extra_left = 0.0,
               double extra_bottom = 0.0) {
  PlotRect r;
  r.left = box.x + kLeftRoom + extra_left;
  r.top = box.y + kTopRoom;
  r.width = std::max(10.0, box.w - kLeftRoom - extra_left - kRightRoom);
  r.height = std::max(10.0, box.h - kTopRoom - kBottomRoom - extra_bottom);
  r.x1 = x1 > 0.0 ? x1 : 1.0;
  r.y1 = y1 > 0.0 ? y1 : 1.0;
  return r;
}

// Grid lines and labels at round-numbered ticks of both axes.
void draw_ticks(SvgDocument& doc, const PlotRect& r) {
  const std::vector<double> xs =
      nice_ticks(r.x0, r.x1, std::max(2, static_cast<int>(r.width / 90.0)));
  const std::vector<double> ys =
      nice_ticks(r.y0, r.y1, std::max(2, static_cast<int>(r.height / 28.0)));
  doc.open_group(svg_attr("class", "grid") + stroke(kGridColour, 1.0));
  for (double x : xs) doc.line({r.px(x), r.top}, {r.px(x), r.bottom()}, "");
  for (double y : ys) doc.line({r.left, r.py(y)}, {r.right(), r.py(y)}, "");
  doc.close_group();
  doc.open_group(svg_attr("class", "tick-labels") + text_style(kTickFont, kMutedColour));
  const double x_step = xs.size() > 1 ? xs[1] - xs[0] : 1.0;
  for (double x : xs) {
    const std::string label = tick_label(x, x_step);
    if (r.px(x) + 0.5 * text_width(label, kTickFont) > r.right() + 10.0) continue;
    doc.text({r.px(x), r.bottom() + 13.0}, label, svg_attr("text-anchor", "middle"));
  }
  const double y_step = ys.size() > 1 ? ys[1] - ys[0] : 1.0;
  for (double y : ys)
    doc.text({r.left - 5.0, r.py(y) + 3.5}, tick_label(y, y_step), svg_attr("text-anchor", "end"));
  doc.close_group();
}

// Background, grid, tick labels and frame of a plot; the title above its top-left corner (after
// `indent` pixels, cut to the width) and `x_title` above its top-right corner when they do not
// collide.
void draw_axes(SvgDocument& doc, const PlotRect& r, const std::string& full_title,
               const std::string& x_title, double indent = 0.0) {
  const std::string title = fit_end(full_title, (r.width - indent) / (kCharWidth * kPanelFont));
  doc.rect(r.left, r.top, r.width, r.height, svg_attr("fill", "#fbfbfc"));
  draw_ticks(doc, r);
  doc.rect(r.left, r.top, r.width, r.height, stroke(kFrameColour, 1.0));
  const double baseline = r.top - 7.0;
  doc.text({r.left + indent, baseline}, title,
           svg_attr("class", "panel-title") + text_style(kPanelFont, kTextColour));
  const double title_end = r.left + indent + text_width(title, kPanelFont) + 12.0;
  if (!x_title.empty() && r.right() - text_width(x_title, kLegendFont) >= title_end)
    doc.text({r.right(), baseline}, x_title,
             svg_attr("text-anchor", "end") + text_style(kLegendFont, kMutedColour));
}

// Starts a group clipped to the plot area (ids must be unique in the document).
void open_clipped(SvgDocument& doc, const PlotRect& r, const std::string& id) {
  doc.clip_rect(id, r.left, r.top, r.width, r.height);
  doc.open_group(svg_attr("clip-path", "url(#" + id + ")"));
}

// A segment boundary; its confidence (boundary_confidence.h) as the line's opacity and in a
// data-confidence attribute.
void segment_line(SvgDocument& doc, const PlotRect& r, double x, double confidence = 1.0) {
  const double c = std::clamp(confidence, 0.0, 1.0);
  char opacity[32], value[32];
  std::snprintf(opacity, sizeof opacity, "%.2f", 0.08 + 0.92 * c * c);
  std::snprintf(value, sizeof value, "%.3f", c);
  doc.line({r.px(x), r.top}, {r.px(x), r.bottom()},
           svg_attr("class", "segment") +
               (c < 1.0 ? svg_attr("stroke-opacity", opacity) + svg_attr("data-confidence", value)
                        : std::string()));
}

void open_segment_group(SvgDocument& doc) {
  doc.open_group(stroke(kSegmentColour, 0.8) + svg_attr("stroke-dasharray", kSegmentDash));
}

// "left hand speed", or "speed of 4 end effectors" for several summed.
std::string speed_label(const std::vector<BodyPart>& effectors) {
  if (effectors.size() != 1)
    return "speed of " + std::to_string(effectors.size()) + " end effectors";
  std::string name = body_part_name(effectors[0]);
  std::replace(name.begin(), name.end(), '_', ' ');
  return name + " speed";
}

// What follows a performer's label: whether it is the reference, whether it was mirrored.
std::string performer_notes(const Analysis& a, int k) {
  std::string notes;
  if (k == a.reference) notes += " (reference)";
  if (a.performers[static_cast<size_t>(k)].mirrored) notes += " (mirrored)";
  return notes;
}

int segments_of(const std::vector<int>& frames) {
  return std::max(0, static_cast<int>(frames.size()) - 1);
}

// (a) Performer k's effector speed over its own frames, with its stop frames.
void speed_panel(SvgDocument& doc, const Analysis& a, int k, const Box& box, const Style& s) {
  const PerformerAnalysis& p = a.performers[static_cast<size_t>(k)];
  const std::span<const double> speed = a.body.speed_of(k);
  const double top =
      std::max(1.0, speed.empty() ? 1.0 : 1.05 * *std::max_element(speed.begin(), speed.end()));
  const PlotRect r = inset(box, std::max(1, p.motion.frame_count - 1) * s.frame_scale, top);
  const std::string rest = performer_notes(a, k) + ": " + speed_label(a.body.effectors) + ", " +
                           std::to_string(segments_of(p.segment_frames)) + " segments";
  const std::string x_title = s.seconds ? "time (s)" : "frame";
  // The name is cut only when the title alone would not fit (the x title gives way first).
  const double room = r.width - 14.0 - text_width(rest, kPanelFont) - 4.0;
  const std::string title =
      fit_name(figure_performer_label(p.name), std::max(12.0, room / (kCharWidth * kPanelFont))) +
      rest;
  const std::string id = "speed-" + std::to_string(k);
  doc.open_group(svg_attr("class", "panel") + svg_attr("id", id));
  draw_axes(doc, r, title, x_title, 14.0);
  doc.rect(r.left, r.top - 16.0, 9.0, 9.0, svg_attr("fill", s.colours[static_cast<size_t>(k)]));
  open_clipped(doc, r, "clip-" + id);
  open_segment_group(doc);
  const std::vector<double> sure = a.body.stop_confidences(k);
  for (size_t b = 0; b < p.segment_frames.size(); ++b) {
    const bool interior = b > 0 && b + 1 < p.segment_frames.size();
    segment_line(doc, r, p.segment_frames[b] * s.frame_scale,
                 interior && b - 1 < sure.size() ? sure[b - 1] : 1.0);
  }
  doc.close_group();
  doc.path(decimated_samples(speed, 0.0, s.frame_scale, r),
           svg_attr("class", "speed") + stroke(s.colours[static_cast<size_t>(k)], 1.4) +
               svg_attr("stroke-linejoin", "round"));
  doc.close_group();
  doc.close_group();
}

// Every fitted Gaussian over centre +- 5 sigma (beyond it is negligible), thin; a component
// entirely outside the plot is drawn as a point at the nearest edge so that each has its path.
void draw_gaussians(SvgDocument& doc, const PlotRect& r, const GaussianMixture& m) {
  doc.open_group(svg_attr("class", "gaussians") + stroke(kGaussianColour, 1.0));
  for (const GaussianComponent& g : m.components) {
    double from = g.centre - 5.0 * g.sigma, to = g.centre + 5.0 * g.sigma;
    if (to < r.x0) from = to = r.x0;
    if (from > r.x1) from = to = r.x1;
    doc.path(sampled_function(
                 r, [&g](double t) { return component_value(g, t); }, from, to),
             svg_attr("class", "gaussian"));
  }
  doc.close_group();
}

// The speed-minima baseline of the same curve, as ticks rising from the bottom of the plot.
void draw_baseline(SvgDocument& doc, const PlotRect& r, const Analysis& a) {
  doc.open_group(svg_attr("class", "baselines") + stroke(kBaselineColour, 1.5));
  for (double x : a.baseline.boundaries.position) {
    doc.line({r.px(x), r.bottom()}, {r.px(x), r.bottom() - 0.1 * r.height},
             svg_attr("class", "baseline"));
  }
  doc.close_group();
}

// (b) The summed speed along the timeline with the fitted mixture and both segmentations.
void mixture_panel(SvgDocument& doc, const Analysis& a, const Box& box) {
  const TimelineSegmentation& body = a.body;
  double peak = 1.0;
  for (double v : body.speed_curve) peak = std::max(peak, v);
  for (const GaussianComponent& g : body.mixture.components)
    peak = std::max(peak, mixture_value(body.mixture, g.centre));
  const int length = std::max(a.timeline.length(), static_cast<int>(body.speed_curve.size()));
  const PlotRect r = inset(box, std::max(1, length - 1), 1.08 * peak);
  const std::string title =
      "summed speed along the timeline: " + std::to_string(body.mixture.components.size()) +
      " Gaussians, " + std::to_string(body.boundaries.segment_count()) + " segments";
  doc.open_group(svg_attr("class", "panel") + svg_attr("id", "mixture"));
  draw_axes(doc, r, title, "timeline step");
  open_clipped(doc, r, "clip-mixture");
  open_segment_group(doc);
  for (size_t b = 0; b < body.boundaries.position.size(); ++b)
    segment_line(doc, r, body.boundaries.position[b],
                 b < body.confidence.size() ? body.confidence[b] : 1.0);
  doc.close_group();
  draw_baseline(doc, r, a);
  // The sum thick and light underneath, the measured curve and each Gaussian thin on top of it:
  // all three stay visible where they agree.
  if (!body.mixture.components.empty())
    doc.path(sampled_function(
                 r, [&body](double t) { return mixture_value(body.mixture, t); }, r.x0, r.x1),
             svg_attr("class", "mixture-sum") + stroke(kSumColour, 3.5) +
                 svg_attr("stroke-linejoin", "round"));
  doc.path(decimated_samples(body.speed_curve, 0.0, 1.0, r),
           svg_attr("class", "speed") + stroke(kCurveColour, 0.9));
  draw_gaussians(doc, r, body.mixture);
  doc.close_group();
  doc.close_group();
}

// The square plot area of the DTW panel, right-aligned in `box`.
PlotRect dtw_rect(const Box& box, double x1, double y1) {
  PlotRect r = inset(box, x1, y1, kAxisTitleRoom, kAxisTitleRoom);
  const double side = std::min(r.width, r.height);
  r.left = r.right() - side;
  r.width = r.height = side;
  return r;
}

// Segment frames of performer k as short ticks inward from the bottom (the reference) or the
// left edge (every other performer).
void draw_segment_ticks(SvgDocument& doc, const PlotRect& r, const Analysis& a, int k,
                        const Style& s) {
  const PerformerAnalysis& p = a.performers[static_cast<size_t>(k)];
  doc.open_group(svg_attr("class", "segment-ticks") +
                 stroke(s.colours[static_cast<size_t>(k)], 1.5));
  for (int f : p.segment_frames) {
    const double v = f * s.frame_scale;
    if (k == a.reference)
      doc.line({r.px(v), r.bottom()}, {r.px(v), r.bottom() - 6.0},
               svg_attr("class", "segment-tick"));
    else
      doc.line({r.left, r.py(v)}, {r.left + 6.0, r.py(v)}, svg_attr("class", "segment-tick"));
  }
  doc.close_group();
}

// Performer k's warping path and its normalised diagonal.
void draw_dtw_path(SvgDocument& doc, const PlotRect& r, const Analysis& a, int k, const Style& s) {
  const std::vector<DtwStep>& path = a.alignments[static_cast<size_t>(k)].path;
  const std::string& colour = s.colours[static_cast<size_t>(k)];
  const int n = a.performers[static_cast<size_t>(a.reference)].motion.frame_count;
  const int m = a.performers[static_cast<size_t>(k)].motion.frame_count;
  doc.line(r.at(0.0, 0.0), r.at((n - 1) * s.frame_scale, (m - 1) * s.frame_scale),
           svg_attr("class", "diagonal") + stroke(colour, 1.0) +
               svg_attr("stroke-dasharray", "5 4") + svg_attr("stroke-opacity", "0.7"));
  std::vector<SvgPoint> points;
  points.reserve(path.size());
  for (const DtwStep& step : path)
    points.push_back(r.at(step.i * s.frame_scale, step.j * s.frame_scale));
  doc.path(thinned_polyline(points, 0.5), svg_attr("class", "dtw-path") + stroke(colour, 1.8) +
                                              svg_attr("stroke-linejoin", "round"));
}

// (c) The warping paths of every performer against the reference, in a square.
void dtw_panel(SvgDocument& doc, const Analysis& a, const Box& box, const Style& s) {
  const int count = static_cast<int>(a.performers.size());
  int y_frames = 1;
  for (const PerformerAnalysis& p : a.performers)
    y_frames = std::max(y_frames, p.motion.frame_count - 1);
  const int x_frames =
      std::max(1, a.performers[static_cast<size_t>(a.reference)].motion.frame_count - 1);
  const PlotRect r = dtw_rect(box, x_frames * s.frame_scale, y_frames * s.frame_scale);
  doc.open_group(svg_attr("class", "panel") + svg_attr("id", "dtw"));
  draw_axes(doc, r, count > 2 ? "DTW paths against the reference" : "DTW path", "");
  const std::string unit = s.seconds ? " time (s)" : " frame";
  doc.text({r.left + 0.5 * r.width, r.bottom() + kBottomRoom + 12.0}, "reference" + unit,
           svg_attr("text-anchor", "middle") + text_style(kLegendFont, kMutedColour));
  const SvgPoint y_title{r.left - kLeftRoom + 8.0, r.top + 0.5 * r.height};
  doc.text(y_title, "performer" + unit,
           svg_attr("text-anchor", "middle") + text_style(kLegendFont, kMutedColour) +
               svg_attr("transform",
                        "rotate(-90 " + svg_number(y_title.x) + " " + svg_number(y_title.y) + ")"));
  open_clipped(doc, r, "clip-dtw");
  for (int k = 0; k < count && k < static_cast<int>(a.alignments.size()); ++k)
    if (k != a.reference && !a.alignments[static_cast<size_t>(k)].path.empty())
      draw_dtw_path(doc, r, a, k, s);
  doc.close_group();
  for (int k = 0; k < count; ++k) draw_segment_ticks(doc, r, a, k, s);
  doc.close_group();
}

// One legend row: a sample of the line (or a tick) and its text.
void legend_row(SvgDocument& doc, double x, double y, const std::string& text,
                const std::string& line_style, bool tick = false) {
  if (tick)
    doc.line({x + 8.0, y + 1.0}, {x + 8.0, y - 9.0}, line_style);
  else
    doc.line({x, y - 4.0}, {x + 18.0, y - 4.0}, line_style);
  doc.text({x + 24.0, y}, text, text_style(kLegendFont, kTextColour));
}

constexpr int kLegendTimelineRows = 5;

void legend(SvgDocument& doc, const Analysis& a, const Box& box, const Style& s) {
  doc.open_group(svg_attr("id", "legend"));
  double y = box.y + 12.0;
  doc.text({box.x, y}, "performers", text_style(kLegendFont, kMutedColour));
  const double max_chars = (box.w - 24.0) / (kCharWidth * kLegendFont);
  for (size_t k = 0; k < a.performers.size(); ++k) {
    y += kLegendRow;
    const std::string suffix = performer_notes(a, static_cast<int>(k));
    const std::string label =
        fit_name(figure_performer_label(a.performers[k].name),
                 std::max(12.0, max_chars - static_cast<double>(code_points(suffix)))) +
        suffix;
    legend_row(doc, box.x, y, label, stroke(s.colours[k], 3.0));
  }
  y += 1.5 * kLegendRow;
  doc.text({box.x, y}, "timeline", text_style(kLegendFont, kMutedColour));
  const std::string dashed =
      stroke(kSegmentColour, 1.0) + svg_attr("stroke-dasharray", kSegmentDash);
  legend_row(doc, box.x, y += kLegendRow, "summed speed", stroke(kCurveColour, 1.0));
  legend_row(doc, box.x, y += kLegendRow, "fitted Gaussians", stroke(kGaussianColour, 1.0));
  legend_row(doc, box.x, y += kLegendRow, "sum of the Gaussians", stroke(kSumColour, 3.5));
  legend_row(doc, box.x, y += kLegendRow, "segment boundaries", dashed);
  legend_row(doc, box.x, y += kLegendRow, "speed minima (baseline)", stroke(kBaselineColour, 1.5),
             true);
  doc.close_group();
}

Style figure_style(const Analysis& a, const FigureOptions& o) {
  Style s;
  for (size_t k = 0; k < a.performers.size(); ++k)
    s.colours.push_back(o.performer_colours.empty()
                            ? kDefaultPerformerColours[k % std::size(kDefaultPerformerColours)]
                            : o.performer_colours[k % o.performer_colours.size()]);
  s.seconds = o.seconds && a.fps > 0.0;
  s.frame_scale = s.seconds ? 1.0 / a.fps : 1.0;
  return s;
}

}  // namespace

std::string figure_performer_label(const std::string& name) {
  const size_t slash = name.find_last_of("/\\");
  if (slash == std::string::npos || slash + 1 == name.size()) return name;
  return name.substr(slash + 1);
}

std::string analysis_figure_svg(const Analysis& analysis, const FigureOptions& options) {
  const double width = std::max(480.0, options.width), height = std::max(360.0, options.height);
  SvgDocument doc(width, height, options.title.empty() ? "kosei analysis" : options.title);
  doc.rect(0.0, 0.0, width, height, svg_attr("fill", "#ffffff"));
  if (!options.title.empty())
    doc.text({kMargin, kMargin + 16.0}, options.title,
             svg_attr("class", "figure-title") + text_style(16.0, kTextColour) +
                 svg_attr("font-weight", "bold"));
  const int count = static_cast<int>(analysis.performers.size());
  if (count == 0 || analysis.reference < 0 || analysis.reference >= count) {
    doc.text({kMargin, kMargin + kTitleRoom + 16.0}, "no analysis to show",
             text_style(kPanelFont, kMutedColour));
    return doc.finish();
  }
  const Style style = figure_style(analysis, options);
  const Layout layout =
      figure_layout(width, height, !options.title.empty(), count, count + kLegendTimelineRows + 3);
  for (int k = 0; k < count; ++k)
    speed_panel(doc, analysis, k, layout.speed[static_cast<size_t>(k)], style);
  mixture_panel(doc, analysis, layout.mixture);
  dtw_panel(doc, analysis, layout.dtw, style);
  legend(doc, analysis, layout.legend, style);
  return doc.finish();
}

}  // namespace kosei
