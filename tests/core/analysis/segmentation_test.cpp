#include "core/analysis/segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/formats/bvh.h"
#include "core/model/motion.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::Bump;
using testing::bump_curve;

GaussianComponent component(double centre, double sigma, double amplitude) {
  return {centre, sigma, 0.0, amplitude};
}

// log A - (t - c)^2 / (2 sigma^2): the log of a weighted Gaussian, finite where it underflows.
double log_value(const GaussianComponent& c, double t) {
  return std::log(c.amplitude) - 0.5 * std::pow((t - c.centre) / c.sigma, 2);
}

// The crossing of the two weighted Gaussians between their centres, by bisection on the
// difference of their logarithms.
double numeric_crossing(const GaussianComponent& a, const GaussianComponent& b) {
  auto diff = [&](double t) { return log_value(a, t) - log_value(b, t); };
  double lo = std::min(a.centre, b.centre);
  double hi = std::max(a.centre, b.centre);
  const bool rising = diff(lo) < 0.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((diff(mid) < 0.0) == rising ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void expect_well_formed(const SegmentBoundaries& s, int length) {
  ASSERT_EQ(s.position.size(), s.index.size());
  ASSERT_GE(s.index.size(), 2u);
  EXPECT_EQ(s.position.front(), 0.0);
  EXPECT_EQ(s.index.front(), 0);
  EXPECT_EQ(s.position.back(), length - 1.0);
  EXPECT_EQ(s.index.back(), length - 1);
  for (std::size_t b = 0; b < s.index.size(); ++b) {
    EXPECT_EQ(s.index[b], static_cast<int>(std::lround(s.position[b])));
    if (b == 0) continue;
    EXPECT_LT(s.position[b - 1], s.position[b]);
    EXPECT_LT(s.index[b - 1], s.index[b]);
  }
}

GaussianMixture fit(const std::vector<double>& x) {
  Result<GaussianMixture> r = fit_gaussian_mixture(x);
  EXPECT_TRUE(r.ok());
  return r.ok() ? r.value() : GaussianMixture{};
}

TEST(Segmentation, IntersectionMatchesNumericalCrossing) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> centre(0.0, 500.0), sigma(2.0, 40.0), amp(0.2, 3.0);
  int found = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const GaussianComponent a = component(centre(rng), sigma(rng), amp(rng));
    GaussianComponent b = component(centre(rng), sigma(rng), amp(rng));
    if (trial % 5 == 0) b.sigma = a.sigma;  // the linear case
    const std::optional<double> cut = gaussian_intersection(a, b);
    const double lo = std::min(a.centre, b.centre), hi = std::max(a.centre, b.centre);
    const GaussianComponent& left = a.centre < b.centre ? a : b;
    const GaussianComponent& right = a.centre < b.centre ? b : a;
    const double at_lo = log_value(left, lo) - log_value(right, lo);
    const double at_hi = log_value(left, hi) - log_value(right, hi);
    if (at_lo > 0.0 && at_hi < 0.0) {  // each dominates at its own centre: a crossing exists
      ASSERT_TRUE(cut.has_value()) << "trial " << trial;
      EXPECT_NEAR(*cut, numeric_crossing(a, b), 1e-7 * (1.0 + hi - lo)) << "trial " << trial;
      EXPECT_EQ(*cut, *gaussian_intersection(b, a));  // symmetric in its arguments
      if (component_value(a, *cut) > 1e-100) {        // the curves themselves meet there
        EXPECT_NEAR(component_value(a, *cut) / component_value(b, *cut), 1.0, 1e-8);
      }
      ++found;
    } else if (at_lo * at_hi > 0.0) {
      EXPECT_FALSE(cut.has_value()) << "trial " << trial;
    }
  }
  EXPECT_GT(found, 300);
}

TEST(Segmentation, EqualGaussiansCutAtTheMidpoint) {
  const std::optional<double> cut =
      gaussian_intersection(component(100.0, 12.0, 1.5), component(180.0, 12.0, 1.5));
  ASSERT_TRUE(cut.has_value());
  EXPECT_NEAR(*cut, 140.0, 1e-12);
}

TEST(Segmentation, NoIntersectionWhenOneDominates) {
  // A small narrow bump entirely under a wide one.
  EXPECT_FALSE(gaussian_intersection(component(100.0, 40.0, 2.0), component(120.0, 5.0, 0.5)));
  EXPECT_FALSE(gaussian_intersection(component(100.0, 10.0, 1.0), component(100.0, 20.0, 1.0)));
  EXPECT_FALSE(gaussian_intersection(component(50.0, 10.0, 0.0), component(100.0, 10.0, 1.0)));
}

TEST(Segmentation, MixtureBoundariesAreWellFormed) {
  GaussianMixture m;
  m.length = 400;
  m.components = {component(60, 15, 1.0), component(150, 20, 0.8), component(200, 10, 1.2),
                  component(330, 25, 0.6)};
  const SegmentBoundaries s = segment_by_mixture(m);
  expect_well_formed(s, 400);
  ASSERT_EQ(s.segment_count(), 4);
  for (int b = 1; b <= 3; ++b) {
    EXPECT_GT(s.position[b], m.components[b - 1].centre);
    EXPECT_LT(s.position[b], m.components[b].centre);
    EXPECT_NEAR(s.position[b], *gaussian_intersection(m.components[b - 1], m.components[b]), 1e-12);
  }
}

TEST(Segmentation, WithoutIntersectionTheMixtureMinimumIsUsed) {
  // The middle bump is hidden under the left one at its own centre: no crossing between them.
  GaussianMixture m;
  m.length = 300;
  m.components = {component(100, 30, 2.0), component(140, 4, 0.3), component(220, 15, 1.0)};
  ASSERT_FALSE(gaussian_intersection(m.components[0], m.components[1]));
  const SegmentBoundaries s = segment_by_mixture(m);
  expect_well_formed(s, 300);
  ASSERT_EQ(s.segment_count(), 3);
  const double t = s.position[1];
  EXPECT_GE(t, 100.0);
  EXPECT_LE(t, 140.0);
  auto mixture = [&](double x) {
    double v = 0.0;
    for (const auto& c : m.components) v += component_value(c, x);
    return v;
  };
  for (double x = 100.0; x <= 140.0; x += 0.25) EXPECT_LE(mixture(t), mixture(x) + 1e-9);
}

TEST(Segmentation, NegligibleComponentsAreIgnored) {
  GaussianMixture m;
  m.length = 300;
  m.components = {component(80, 15, 1.0), component(150, 10, 0.005), component(220, 15, 1.0)};
  const SegmentBoundaries s = segment_by_mixture(m);
  expect_well_formed(s, 300);
  ASSERT_EQ(s.segment_count(), 2);
  EXPECT_NEAR(s.position[1], 150.0, 1e-9);
}

TEST(Segmentation, DegenerateMixtures) {
  GaussianMixture empty;
  EXPECT_TRUE(segment_by_mixture(empty).index.empty());
  GaussianMixture no_length;  // components but no samples
  no_length.components = {component(0, 2, 1.0), component(5, 2, 1.0)};
  EXPECT_TRUE(segment_by_mixture(no_length).index.empty());
  empty.length = 1;
  EXPECT_EQ(segment_by_mixture(empty).index, std::vector<int>{0});
  empty.length = 50;
  const SegmentBoundaries whole = segment_by_mixture(empty);
  expect_well_formed(whole, 50);
  EXPECT_EQ(whole.segment_count(), 1);
}

TEST(Segmentation, SpeedMinimaAreZeroAccelerationPoints) {
  SpeedMinimaOptions raw;
  raw.smoothing_sigma = 0.0;
  const std::vector<double> v = {3, 2, 1, 2, 3, 2, 1, 2, 3};
  EXPECT_EQ(segment_by_speed_minima(v, raw).index, (std::vector<int>{0, 2, 6, 8}));
  // A flat minimum cuts once, at its first sample.
  EXPECT_EQ(segment_by_speed_minima(std::vector<double>{3, 1, 1, 3}, raw).index,
            (std::vector<int>{0, 1, 3}));
  raw.min_separation = 3;
  EXPECT_EQ(segment_by_speed_minima(std::vector<double>{3, 1, 3, 1, 3, 1, 3}, raw).index,
            (std::vector<int>{0, 3, 6}));
  EXPECT_TRUE(segment_by_speed_minima(std::vector<double>{}, raw).index.empty());
}

TEST(Segmentation, EmIsRobustToJitterWhileSpeedMinimaOverSegment) {
  const std::vector<Bump> bumps = {{90, 15, 1.0},  {200, 20, 0.7}, {255, 14, 0.9},
                                   {420, 25, 0.5}, {560, 12, 1.2}, {605, 10, 0.6}};
  const int length = 700;
  const std::vector<double> clean = bump_curve(bumps, length);
  const SegmentBoundaries reference = segment_by_mixture(fit(clean));
  expect_well_formed(reference, length);
  ASSERT_EQ(reference.segment_count(), 6);
  // Speed minima of the clean curve are the same movements.
  EXPECT_EQ(segment_by_speed_minima(clean).segment_count(), 6);

  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> jitter(0.0, 0.04);
    std::vector<double> noisy = clean;
    for (double& v : noisy) v = std::max(0.0, v + jitter(rng));
    const SegmentBoundaries em = segment_by_mixture(fit(noisy));
    expect_well_formed(em, length);
    ASSERT_EQ(em.segment_count(), reference.segment_count()) << "seed " << seed;
    for (std::size_t b = 0; b < em.position.size(); ++b)
      EXPECT_NEAR(em.position[b], reference.position[b], 2.0) << "seed " << seed << " cut " << b;
    const SegmentBoundaries minima = segment_by_speed_minima(noisy);
    expect_well_formed(minima, length);
    EXPECT_GT(minima.segment_count(), 5 * em.segment_count()) << "seed " << seed;
  }
}

// Speed of `joint` relative to the root, in world axes, lightly smoothed and divided by its
// 95th percentile (so that start-up jumps do not set the scale).
std::vector<double> relative_speed(const Motion& m, const std::string& joint, double smoothing) {
  const auto it = std::find(m.skeleton.names.begin(), m.skeleton.names.end(), joint);
  EXPECT_NE(it, m.skeleton.names.end());
  const auto j = static_cast<std::size_t>(it - m.skeleton.names.begin());
  std::vector<double> speed(m.frame_count, 0.0);
  Vec3 before = Vec3::Zero();
  for (int f = 0; f < m.frame_count; ++f) {
    const std::vector<Vec3> p = world_positions(m, f);
    const Vec3 now = p[j] - p[0];
    if (f > 0) speed[f] = (now - before).norm() / m.frame_time;
    before = now;
  }
  speed[0] = speed.size() > 1 ? speed[1] : 0.0;
  speed = smooth_gaussian(speed, smoothing);
  std::vector<double> sorted = speed;
  std::sort(sorted.begin(), sorted.end());
  const double scale = sorted[sorted.size() * 95 / 100];
  for (double& v : speed) v = std::min(v / scale, 1.5);
  return speed;
}

TEST(Segmentation, RealSalsaGivesAStableDozenWhereSpeedMinimaGiveDozens) {
  const std::string lead = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string follow = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(lead);
  KOSEI_REQUIRE_FILE(follow);
  const Result<Motion> a = load_bvh(lead);
  const Result<Motion> b = load_bvh(follow);
  ASSERT_TRUE(a.ok() && b.ok());
  std::vector<int> counts;
  for (double smoothing : {0.0, 1.0, 2.0, 4.0}) {
    const std::vector<double> sa = relative_speed(*a, "lHand", smoothing);
    const std::vector<double> sb = relative_speed(*b, "lHand", smoothing);
    const Result<DtwResult> path = dtw_align(feature_view(sa, 1), feature_view(sb, 1));
    ASSERT_TRUE(path.ok());
    std::vector<double> summed;  // the paper's summed speed along the path
    for (const DtwStep& s : path->path) summed.push_back(sa[s.i] + sb[s.j]);
    const Result<GaussianMixture> m = fit_gaussian_mixture(summed);
    ASSERT_TRUE(m.ok());
    EXPECT_TRUE(m->converged);
    const SegmentBoundaries em = segment_by_mixture(*m);
    expect_well_formed(em, static_cast<int>(summed.size()));
    counts.push_back(em.segment_count());
    // The baseline cuts at every wiggle: several times as many segments.
    EXPECT_GT(segment_by_speed_minima(summed).segment_count(), 4 * em.segment_count())
        << "smoothing " << smoothing;
  }
  // 14 to 25 movements in 10 s for pre-smoothings of 0 to 33 ms (25, 22, 17, 14 measured;
  // counting every peak gives 4 to 49): clear peaks count little of the jitter.
  for (int c : counts) {
    EXPECT_GE(c, 10);
    EXPECT_LE(c, 28);
  }
  EXPECT_LE(*std::max_element(counts.begin(), counts.end()) -
                *std::min_element(counts.begin(), counts.end()),
            12);
}

TEST(Segmentation, PathFramesInterpolate) {
  const std::vector<DtwStep> path = {{0, 0}, {1, 0}, {2, 1}, {2, 2}, {3, 3}};
  const PathFrame exact = path_frame(path, 2.0);
  EXPECT_EQ(exact.i, 2.0);
  EXPECT_EQ(exact.j, 1.0);
  const PathFrame half = path_frame(path, 2.5);
  EXPECT_DOUBLE_EQ(half.i, 2.0);
  EXPECT_DOUBLE_EQ(half.j, 1.5);
  const PathFrame clamped = path_frame(path, 9.0);
  EXPECT_EQ(clamped.i, 3.0);
  EXPECT_EQ(clamped.j, 3.0);
  EXPECT_EQ(path_frame(path, -1.0).i, 0.0);

  SegmentBoundaries s;
  s.position = {0.0, 1.5, 4.0};
  s.index = {0, 2, 4};
  const std::vector<PathFrame> frames = path_frames(path, s);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_DOUBLE_EQ(frames[1].i, 1.5);
  EXPECT_DOUBLE_EQ(frames[1].j, 0.5);
  EXPECT_EQ(frames[2].i, 3.0);
}

// A long curve (~200 bumps on 20,050 samples, so 13 windows of 2048 samples) is cut where
// the true curve is lowest between neighbouring bumps, once per gap, seams included.
TEST(SegmentByMixture, WindowedFitCutsAtTheMinimaBetweenBumps) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-15.0, 15.0), sigma(6.0, 14.0), height(0.5, 1.5);
  constexpr int kLength = 20050;
  std::vector<GaussianComponent> bumps;
  for (int k = 0; k < 200; ++k) {
    const double c = 50.0 + 100.0 * k + jitter(rng);
    const double s = sigma(rng);
    bumps.push_back(component(c, s, height(rng)));
  }
  std::vector<double> x(kLength, 0.0);
  for (const GaussianComponent& b : bumps)
    for (int t = 0; t < kLength; ++t) x[t] += component_value(b, t);
  MixtureOptions o;
  o.window_length = 2048;
  Result<GaussianMixture> m = fit_gaussian_mixture(x, o);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().windows, 13);  // the windowed path ran
  const SegmentBoundaries s = segment_by_mixture(m.value());
  ASSERT_EQ(s.segment_count(), 200);
  EXPECT_EQ(s.index.front(), 0);
  EXPECT_EQ(s.index.back(), kLength - 1);
  for (std::size_t k = 0; k + 1 < bumps.size(); ++k) {
    const auto first = x.begin() + static_cast<long>(std::ceil(bumps[k].centre));
    const auto last = x.begin() + static_cast<long>(std::floor(bumps[k + 1].centre));
    const double minimum = static_cast<double>(std::min_element(first, last) - x.begin());
    EXPECT_NEAR(s.position[k + 1], minimum, 3.0) << "gap " << k;
  }
}

}  // namespace
}  // namespace kosei
