// Plot geometry for figures: the data-to-pixel mapping, round ticks, and the reduction of long
// curves to at most two points per pixel column without losing their extremes.
#include "core/figures/plot_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kosei {
namespace {

PlotRect rect(double width, double x1, double y1) {
  PlotRect r;
  r.left = 10.0;
  r.top = 20.0;
  r.width = width;
  r.height = 100.0;
  r.x1 = x1;
  r.y1 = y1;
  return r;
}

TEST(PlotGeometry, MapsDataToPixelsWithYUp) {
  const PlotRect r = rect(200.0, 4.0, 2.0);
  EXPECT_DOUBLE_EQ(r.px(0.0), 10.0);
  EXPECT_DOUBLE_EQ(r.px(4.0), 210.0);
  EXPECT_DOUBLE_EQ(r.py(0.0), 120.0);
  EXPECT_DOUBLE_EQ(r.py(2.0), 20.0);
  EXPECT_DOUBLE_EQ(r.data_x(110.0), 2.0);
}

TEST(PlotGeometry, NiceTicksAreRoundSteps) {
  EXPECT_EQ(nice_ticks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(0.0, 9.98, 4), (std::vector<double>{0, 5}));
  const std::vector<double> small = nice_ticks(0.0, 1.08, 4);
  ASSERT_EQ(small.size(), 3u);
  EXPECT_NEAR(small[1], 0.5, 1e-12);
  EXPECT_NEAR(small[2], 1.0, 1e-12);
  EXPECT_TRUE(nice_ticks(1.0, 1.0, 3).empty());
  EXPECT_TRUE(nice_ticks(0.0, std::nan(""), 3).empty());
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(0.5, 0.1), "0.5");
  EXPECT_EQ(tick_label(600.0, 200.0), "600");
  EXPECT_EQ(tick_label(0.0, 0.01), "0");
}

TEST(PlotGeometry, ShortCurvesKeepEverySample) {
  const std::vector<double> values = {0.0, 1.0, 0.5, 2.0};
  const PlotRect r = rect(300.0, 3.0, 2.0);
  const std::vector<SvgPoint> p = decimated_samples(values, 0.0, 1.0, r);
  ASSERT_EQ(p.size(), 4u);
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_DOUBLE_EQ(p[i].x, r.px(static_cast<double>(i)));
    EXPECT_DOUBLE_EQ(p[i].y, r.py(values[i]));
  }
  // Seconds: x_step = 1 / fps, the last sample exactly at x1.
  const PlotRect seconds = rect(300.0, 3.0 / 120.0, 2.0);
  EXPECT_EQ(decimated_samples(values, 0.0, 1.0 / 120.0, seconds).size(), 4u);
}

TEST(PlotGeometry, LongCurvesKeepTheExtremesOfEveryColumn) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(0.0, 1.0);
  std::vector<double> values(100000);
  for (double& v : values) v = noise(random);
  values[12345] = 5.0;   // one spike
  values[87654] = -3.0;  // one dip
  const PlotRect r = rect(300.0, static_cast<double>(values.size() - 1), 5.0);
  const std::vector<SvgPoint> p = decimated_samples(values, 0.0, 1.0, r);
  EXPECT_LE(p.size(), 600u);
  EXPECT_GE(p.size(), 590u);
  EXPECT_TRUE(std::is_sorted(p.begin(), p.end(), [](SvgPoint a, SvgPoint b) { return a.x < b.x; }));
  const auto [lo, hi] =
      std::minmax_element(p.begin(), p.end(), [](SvgPoint a, SvgPoint b) { return a.y < b.y; });
  EXPECT_DOUBLE_EQ(lo->y, r.py(5.0));  // figure y is down: the spike is the smallest y
  EXPECT_DOUBLE_EQ(lo->x, r.px(12345.0));
  EXPECT_DOUBLE_EQ(hi->y, r.py(-3.0));
  EXPECT_DOUBLE_EQ(hi->x, r.px(87654.0));
}

TEST(PlotGeometry, OnlySamplesInsideTheRangeAreUsed) {
  const std::vector<double> values(1000, 1.0);
  PlotRect r = rect(100.0, 600.0, 2.0);
  r.x0 = 400.0;
  const std::vector<SvgPoint> p = decimated_samples(values, 0.0, 1.0, r);
  ASSERT_FALSE(p.empty());
  for (const SvgPoint& q : p) {
    EXPECT_GE(q.x, r.left - 1e-9);
    EXPECT_LE(q.x, r.right() + 1e-9);
  }
  EXPECT_TRUE(decimated_samples(values, 0.0, 0.0, r).empty());
  EXPECT_TRUE(decimated_samples({}, 0.0, 1.0, r).empty());
}

TEST(PlotGeometry, SampledFunctionCoversItsIntervalOnce) {
  const PlotRect r = rect(200.0, 100.0, 1.0);
  const auto f = [](double x) { return x / 100.0; };
  const std::vector<SvgPoint> p = sampled_function(r, f, 25.0, 75.0);
  ASSERT_GE(p.size(), 100u);
  EXPECT_LE(p.size(), 102u);
  EXPECT_DOUBLE_EQ(p.front().x, r.px(25.0));
  EXPECT_DOUBLE_EQ(p.back().x, r.px(75.0));
  EXPECT_DOUBLE_EQ(p.back().y, r.py(0.75));
  EXPECT_EQ(sampled_function(r, f, -50.0, 500.0).front().x, r.left);  // clamped
  EXPECT_TRUE(sampled_function(r, f, 150.0, 200.0).empty());
  EXPECT_EQ(sampled_function(r, f, 100.0, 300.0).size(), 2u);  // a point at the edge
}

TEST(PlotGeometry, ThinnedPolylineIsBoundedForMonotonePaths) {
  std::vector<SvgPoint> staircase;
  for (int s = 0; s < 20000; ++s)  // a warping path: one step right or up at a time
    staircase.push_back({((s + 1) / 2) * 0.02, (s / 2) * 0.02});
  const std::vector<SvgPoint> kept = thinned_polyline(staircase, 0.5);
  EXPECT_LE(kept.size(), static_cast<size_t>((200.0 + 200.0) / 0.5) + 2);
  EXPECT_GE(kept.size(), 300u);
  EXPECT_DOUBLE_EQ(kept.front().x, staircase.front().x);
  EXPECT_DOUBLE_EQ(kept.back().x, staircase.back().x);
  EXPECT_DOUBLE_EQ(kept.back().y, staircase.back().y);
  EXPECT_EQ(thinned_polyline({}, 1.0).size(), 0u);
}

}  // namespace
}  // namespace kosei
