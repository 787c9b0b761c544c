// The analysis figure as SVG: a well-formed document whose elements match the analysis (one path
// per fitted Gaussian, one line per segment boundary in every panel, one tick per baseline
// boundary), names escaped, and a size bounded for long analyses.
#include "core/figures/figure_svg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/figures/plot_geometry.h"
#include "tests/support/test_data.h"
#include "tests/support/xml_check.h"

namespace kosei {
namespace {

using testing::XmlElement;

const Analysis& demo_analysis() {
  static const Analysis analysis = [] {
    const auto& pair = testing::cached_demo_pair();
    auto a = analyse({{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}});
    EXPECT_TRUE(a.ok()) << a.error().what();
    return a.ok() ? std::move(a.value()) : Analysis{};
  }();
  return analysis;
}

XmlElement parse_or_fail(const std::string& svg) {
  testing::XmlParser parser(svg);
  auto root = parser.parse();
  EXPECT_TRUE(root.has_value()) << parser.error();
  return root.value_or(XmlElement{});
}

double number(const XmlElement& e, const std::string& key) {
  return std::stod(e.attribute(key));
}

// The points of a path written as "Mx,yLx,y...".
std::vector<SvgPoint> path_points(const std::string& d) {
  std::vector<SvgPoint> points;
  size_t i = 0;
  while (i < d.size()) {
    if (d[i] != 'M' && d[i] != 'L') {
      ADD_FAILURE() << "unexpected path command in " << d.substr(i, 20);
      break;
    }
    size_t used = 0;
    SvgPoint p;
    p.x = std::stod(d.substr(i + 1), &used);
    i += 1 + used;
    EXPECT_EQ(d[i], ',');
    p.y = std::stod(d.substr(i + 1), &used);
    i += 1 + used;
    points.push_back(p);
  }
  return points;
}

// The plot area of a panel: its first <rect> (the background).
PlotRect panel_rect(const XmlElement& panel, double x1, double y1) {
  auto rects = panel.find_all([](const XmlElement& e) { return e.name == "rect"; });
  PlotRect r;
  if (rects.empty()) {
    ADD_FAILURE() << "panel without a rect";
    return r;
  }
  r.left = number(*rects[0], "x");
  r.top = number(*rects[0], "y");
  r.width = number(*rects[0], "width");
  r.height = number(*rects[0], "height");
  r.x1 = x1;
  r.y1 = y1;
  return r;
}

// x1 of every line with class `cls` in `panel`, in document order.
std::vector<double> line_xs(const XmlElement& panel, const std::string& cls) {
  std::vector<double> xs;
  for (const XmlElement* e : panel.with_class(cls)) xs.push_back(number(*e, "x1"));
  return xs;
}

TEST(FigureSvg, DemoFigureIsWellFormedStandaloneSvg) {
  const Analysis& a = demo_analysis();
  ASSERT_EQ(a.performers.size(), 2u);
  const std::string svg = analysis_figure_svg(a);
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  const XmlElement root = parse_or_fail(svg);
  EXPECT_EQ(root.name, "svg");
  EXPECT_EQ(root.attribute("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root.attribute("viewBox"), "0 0 960 720");
  EXPECT_EQ(root.attribute("font-family"), "sans-serif");
  for (const char* id : {"speed-0", "speed-1", "mixture", "dtw", "legend"})
    EXPECT_NE(root.with_id(id), nullptr) << id;
  // Every clip-path reference names a clipPath of the document.
  for (const XmlElement* e :
       root.find_all([](const XmlElement& x) { return !x.attribute("clip-path").empty(); })) {
    const std::string ref = e->attribute("clip-path");
    ASSERT_EQ(ref.rfind("url(#", 0), 0u);
    const XmlElement* target = root.with_id(ref.substr(5, ref.size() - 6));
    ASSERT_NE(target, nullptr) << ref;
    EXPECT_EQ(target->name, "clipPath");
  }
  EXPECT_LT(svg.size(), 200u * 1024u);
}

TEST(FigureSvg, MixturePanelHasOnePathPerGaussianAtItsCentre) {
  const Analysis& a = demo_analysis();
  const GaussianMixture& m = a.body.mixture;
  ASSERT_GE(m.components.size(), 5u);
  const XmlElement root = parse_or_fail(analysis_figure_svg(a));
  const XmlElement* panel = root.with_id("mixture");
  ASSERT_NE(panel, nullptr);
  const auto gaussians = panel->with_class("gaussian");
  ASSERT_EQ(gaussians.size(), m.components.size());
  EXPECT_EQ(panel->with_class("mixture-sum").size(), 1u);
  EXPECT_EQ(root.with_class("gaussian").size(), m.components.size());  // nowhere else
  const PlotRect r = panel_rect(*panel, a.timeline.length() - 1, 1.0);
  for (size_t g = 0; g < gaussians.size(); ++g) {
    const std::vector<SvgPoint> points = path_points(gaussians[g]->attribute("d"));
    ASSERT_GE(points.size(), 2u);
    const auto peak = std::min_element(points.begin(), points.end(),
                                       [](SvgPoint p, SvgPoint q) { return p.y < q.y; });
    EXPECT_NEAR(peak->x, r.px(m.components[g].centre), 1.0) << "Gaussian " << g;
  }
}

TEST(FigureSvg, EveryPanelHasOneLinePerSegmentBoundary) {
  const Analysis& a = demo_analysis();
  const XmlElement root = parse_or_fail(analysis_figure_svg(a));
  for (size_t k = 0; k < a.performers.size(); ++k) {
    const XmlElement* panel = root.with_id("speed-" + std::to_string(k));
    ASSERT_NE(panel, nullptr);
    const std::vector<int>& frames = a.performers[k].segment_frames;
    const std::vector<double> xs = line_xs(*panel, "segment");
    ASSERT_EQ(xs.size(), frames.size()) << "performer " << k;
    const PlotRect r = panel_rect(*panel, (a.performers[k].motion.frame_count - 1) / a.fps, 1.0);
    for (size_t b = 0; b < xs.size(); ++b) EXPECT_NEAR(xs[b], r.px(frames[b] / a.fps), 0.01);
    EXPECT_NEAR(xs.front(), r.left, 0.01);
    EXPECT_NEAR(xs.back(), r.right(), 0.01);
  }
  const XmlElement* mixture = root.with_id("mixture");
  ASSERT_NE(mixture, nullptr);
  const std::vector<double> xs = line_xs(*mixture, "segment");
  ASSERT_EQ(xs.size(), a.body.boundaries.position.size());
  const PlotRect r = panel_rect(*mixture, a.timeline.length() - 1, 1.0);
  for (size_t b = 0; b < xs.size(); ++b)
    EXPECT_NEAR(xs[b], r.px(a.body.boundaries.position[b]), 0.01);
  // The baseline (speed minima, far more boundaries than the mixture's) as ticks in panel (b).
  EXPECT_EQ(mixture->with_class("baseline").size(), a.baseline.boundaries.index.size());
  EXPECT_GT(a.baseline.boundaries.index.size(), a.body.boundaries.index.size());
  EXPECT_EQ(root.with_class("segment").size(), a.performers[0].segment_frames.size() +
                                                   a.performers[1].segment_frames.size() +
                                                   a.body.boundaries.position.size());
}

TEST(FigureSvg, DtwPanelIsSquareWithThePathFromCornerToCorner) {
  const Analysis& a = demo_analysis();
  const XmlElement root = parse_or_fail(analysis_figure_svg(a));
  const XmlElement* panel = root.with_id("dtw");
  ASSERT_NE(panel, nullptr);
  const int n = a.performers[0].motion.frame_count, m = a.performers[1].motion.frame_count;
  const PlotRect r = panel_rect(*panel, (n - 1) / a.fps, (std::max(n, m) - 1) / a.fps);
  EXPECT_DOUBLE_EQ(r.width, r.height);
  const auto paths = panel->with_class("dtw-path");
  ASSERT_EQ(paths.size(), 1u);
  const std::vector<SvgPoint> points = path_points(paths[0]->attribute("d"));
  ASSERT_GE(points.size(), 2u);
  EXPECT_NEAR(points.front().x, r.left, 0.01);
  EXPECT_NEAR(points.front().y, r.bottom(), 0.01);
  EXPECT_NEAR(points.back().x, r.right(), 0.01);
  EXPECT_NEAR(points.back().y, r.py((m - 1) / a.fps), 0.01);
  EXPECT_LE(points.size(), static_cast<size_t>(4.0 * (r.width + r.height)));
  EXPECT_EQ(paths[0]->attribute("stroke"), "#4dc2e0");  // the second default colour
}

std::string all_text(const XmlElement& e) {
  std::string out = e.text + "\n";
  for (const XmlElement& c : e.children) out += all_text(c);
  return out;
}

TEST(FigureSvg, EscapesNamesTitleAndColours) {
  Analysis a = demo_analysis();
  a.performers[0].name = "/data/Ann <&> \"Bo\".bvh";
  a.performers[1].name = "Zo\xC3\xAB's take \xFF.bvh";  // an invalid UTF-8 byte
  FigureOptions o;
  o.title = "Salsa & <friends>";
  o.performer_colours = {"#112233", "red\"/><script>"};
  const std::string svg = analysis_figure_svg(a, o);
  EXPECT_EQ(svg.find("<&>"), std::string::npos);
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_EQ(svg.find('\xFF'), std::string::npos);
  const XmlElement root = parse_or_fail(svg);
  const std::string text = all_text(root);
  EXPECT_NE(text.find("Ann <&> \"Bo\".bvh (reference)"), std::string::npos) << text;
  EXPECT_EQ(text.find("/data/"), std::string::npos);  // labelled by the file name only
  EXPECT_NE(text.find("Zo\xC3\xAB's take \xEF\xBF\xBD.bvh"), std::string::npos);
  EXPECT_NE(text.find("Salsa & <friends>"), std::string::npos);
  const auto paths = root.with_id("dtw")->with_class("dtw-path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0]->attribute("stroke"), "red\"/><script>");
}

TEST(FigureSvg, LongNamesAreShortenedKeepingBothEnds) {
  Analysis a = demo_analysis();
  a.performers[1].name = "take-" + std::string(300, 'x') + "-final.bvh";
  const XmlElement root = parse_or_fail(analysis_figure_svg(a));
  const XmlElement* legend = root.with_id("legend");
  ASSERT_NE(legend, nullptr);
  const std::string text = all_text(*legend);
  EXPECT_EQ(text.find(std::string(300, 'x')), std::string::npos);
  const size_t head = text.find("take-x"), cut = text.find("\xE2\x80\xA6"),
               tail = text.find("x-final.bvh");
  ASSERT_NE(head, std::string::npos) << text;
  ASSERT_NE(cut, std::string::npos) << text;
  ASSERT_NE(tail, std::string::npos) << text;
  EXPECT_LT(head, cut);
  EXPECT_LT(cut, tail);
  // Every title is cut to its panel: none is longer than the figure is wide.
  for (const XmlElement* t : root.with_class("panel-title"))
    EXPECT_LT(t->text.size(), 960u / 5u) << t->text;
}

TEST(FigureSvg, SpeedAxesInFramesOnRequest) {
  const Analysis& a = demo_analysis();
  FigureOptions o;
  o.seconds = false;
  const XmlElement root = parse_or_fail(analysis_figure_svg(a, o));
  const XmlElement* panel = root.with_id("speed-1");
  ASSERT_NE(panel, nullptr);
  const PlotRect r = panel_rect(*panel, a.performers[1].motion.frame_count - 1, 1.0);
  const std::vector<double> xs = line_xs(*panel, "segment");
  const std::vector<int>& frames = a.performers[1].segment_frames;
  ASSERT_EQ(xs.size(), frames.size());
  for (size_t b = 0; b < xs.size(); ++b) EXPECT_NEAR(xs[b], r.px(frames[b]), 0.01);
  EXPECT_NE(all_text(*panel).find("frame"), std::string::npos);
}

// A 72k-frame analysis of two performers built directly (no motion needed by the figure).
Analysis long_analysis(int frames) {
  Analysis a;
  a.fps = 120.0;
  a.performers.resize(2);
  a.body.performer_speed.resize(2);
  for (int k = 0; k < 2; ++k) {
    PerformerAnalysis& p = a.performers[static_cast<size_t>(k)];
    p.name = k == 0 ? "long-a.bvh" : "long-b.bvh";
    p.motion.frame_count = frames;
    for (int f = 0; f < frames; ++f)
      a.body.performer_speed[static_cast<size_t>(k)].push_back(1.0 + std::sin(f * 0.05) +
                                                               0.3 * std::sin(f * 1.7 + k));
    for (int f = 0; f < frames - 1; f += 600) p.segment_frames.push_back(f);
    p.segment_frames.push_back(frames - 1);
  }
  a.alignments.resize(2);
  a.timeline.performers = 2;
  for (int t = 0; t < frames; ++t) {
    a.timeline.frames.push_back(t);
    a.timeline.frames.push_back(t);
    a.alignments[1].path.push_back({t, t});
    a.body.speed_curve.push_back(2.0 + std::sin(t * 0.01) + 0.2 * std::sin(t * 2.3));
  }
  a.body.effectors = {BodyPart::LeftHand};
  for (int c = 300; c < frames; c += 600) {
    a.body.mixture.components.push_back({static_cast<double>(c), 100.0, 0.001, 2.0});
    a.body.boundaries.position.push_back(c - 300.0);
    a.body.boundaries.index.push_back(c - 300);
  }
  a.body.boundaries.position.push_back(frames - 1.0);
  a.body.boundaries.index.push_back(frames - 1);
  a.body.mixture.length = frames;
  for (int f = 0; f < frames; f += 40) {
    a.baseline.boundaries.position.push_back(f);
    a.baseline.boundaries.index.push_back(f);
  }
  return a;
}

TEST(FigureSvg, LongAnalysisStaysSmall) {
  const Analysis a = long_analysis(72000);
  const std::string svg = analysis_figure_svg(a);
  EXPECT_LT(svg.size(), 2u << 20) << svg.size() << " bytes";
  const XmlElement root = parse_or_fail(svg);
  const XmlElement* mixture = root.with_id("mixture");
  ASSERT_NE(mixture, nullptr);
  EXPECT_EQ(mixture->with_class("gaussian").size(), a.body.mixture.components.size());
  EXPECT_EQ(mixture->with_class("segment").size(), a.body.boundaries.position.size());
  EXPECT_EQ(mixture->with_class("baseline").size(), a.baseline.boundaries.index.size());
  for (const char* id : {"speed-0", "speed-1", "mixture"}) {
    const XmlElement* panel = root.with_id(id);
    ASSERT_NE(panel, nullptr);
    const PlotRect r = panel_rect(*panel, 1.0, 1.0);
    const auto curves = panel->with_class("speed");
    ASSERT_EQ(curves.size(), 1u);
    const size_t points = path_points(curves[0]->attribute("d")).size();
    EXPECT_GT(points, static_cast<size_t>(r.width));  // peaks and dips of every column
    EXPECT_LE(points, 2 * static_cast<size_t>(std::ceil(r.width))) << id;
  }
  const auto path = root.with_id("dtw")->with_class("dtw-path");
  ASSERT_EQ(path.size(), 1u);
  EXPECT_LT(path_points(path[0]->attribute("d")).size(), 2000u);
}

TEST(FigureSvg, EmptyAnalysisGivesAValidDocument) {
  const XmlElement root = parse_or_fail(analysis_figure_svg(Analysis{}));
  EXPECT_EQ(root.name, "svg");
  EXPECT_NE(all_text(root).find("no analysis"), std::string::npos);
}

TEST(FigureSvg, PerformerLabelIsTheLastPathComponent) {
  EXPECT_EQ(figure_performer_label("/a/b/c.bvh"), "c.bvh");
  EXPECT_EQ(figure_performer_label("C:\\takes\\d.bvh"), "d.bvh");
  EXPECT_EQ(figure_performer_label("performer-a"), "performer-a");
  EXPECT_EQ(figure_performer_label("dir/"), "dir/");
}

}  // namespace
}  // namespace kosei
