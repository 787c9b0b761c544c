#include "core/analysis/gaussian_mixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::Bump;
using testing::bump_curve;

// Six bumps on 700 samples; 200/255 and 560/605 overlap (a shallow dip between them).
const std::vector<Bump> kBumps = {{90, 15, 1.0},  {200, 20, 0.7}, {255, 14, 0.9},
                                  {420, 25, 0.5}, {560, 12, 1.2}, {605, 10, 0.6}};
constexpr int kLength = 700;

// White noise of standard deviation `sd`, clamped so that the curve stays >= 0 (as speeds do).
std::vector<double> with_noise(std::vector<double> x, double sd, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sd);
  for (double& v : x) v = std::max(0.0, v + noise(rng));
  return x;
}

// ~200 well separated bumps on 20,050 samples (13 windows of 2048 samples): centres 100
// apart give or take 15, sigma 6..14, amplitude 0.5..1.5.
std::vector<Bump> long_bumps(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-15.0, 15.0), sigma(6.0, 14.0), height(0.5, 1.5);
  std::vector<Bump> bumps;
  for (int k = 0; k < 200; ++k) {
    const double c = 50.0 + 100.0 * k + jitter(rng);
    const double s = sigma(rng);
    bumps.push_back({c, s, height(rng)});
  }
  return bumps;
}
constexpr int kLongLength = 20050;

void expect_same_mixture(const GaussianMixture& a, const GaussianMixture& b) {
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t k = 0; k < a.components.size(); ++k) {
    EXPECT_EQ(a.components[k].centre, b.components[k].centre) << "component " << k;
    EXPECT_EQ(a.components[k].sigma, b.components[k].sigma) << "component " << k;
    EXPECT_EQ(a.components[k].weight, b.components[k].weight) << "component " << k;
    EXPECT_EQ(a.components[k].amplitude, b.components[k].amplitude) << "component " << k;
  }
  EXPECT_EQ(a.background_weight, b.background_weight);
  EXPECT_EQ(a.background_level, b.background_level);
  EXPECT_EQ(a.log_likelihood, b.log_likelihood);
  EXPECT_EQ(a.bic, b.bic);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.windows, b.windows);
}

GaussianMixture fit(const std::vector<double>& x, const MixtureOptions& o = {}) {
  Result<GaussianMixture> r = fit_gaussian_mixture(x, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : GaussianMixture{};
}

void expect_recovered(const GaussianMixture& m, const std::vector<Bump>& bumps, double centre_tol,
                      double relative_tol) {
  ASSERT_EQ(m.components.size(), bumps.size());
  for (std::size_t k = 0; k < bumps.size(); ++k) {
    const GaussianComponent& c = m.components[k];
    EXPECT_NEAR(c.centre, bumps[k].centre, centre_tol) << "component " << k;
    EXPECT_NEAR(c.sigma / bumps[k].sigma, 1.0, relative_tol) << "component " << k;
    EXPECT_NEAR(c.amplitude / bumps[k].amplitude, 1.0, relative_tol) << "component " << k;
  }
}

bool all_finite(const GaussianMixture& m) {
  bool ok = std::isfinite(m.log_likelihood) && std::isfinite(m.bic) &&
            std::isfinite(m.background_level) && std::isfinite(m.mass);
  for (const GaussianComponent& c : m.components)
    ok = ok && std::isfinite(c.centre) && std::isfinite(c.sigma) && std::isfinite(c.weight) &&
         std::isfinite(c.amplitude);
  for (double v : evaluate_mixture(m)) ok = ok && std::isfinite(v);
  return ok;
}

TEST(GaussianMixture, RefusesInvalidInput) {
  EXPECT_FALSE(fit_gaussian_mixture(std::vector<double>{}).ok());
  EXPECT_FALSE(fit_gaussian_mixture(std::vector<double>{1.0, std::nan(""), 2.0}).ok());
  const std::vector<double> x = bump_curve(kBumps, kLength);
  MixtureOptions o;
  o.sigma_min = 0.0;
  EXPECT_FALSE(fit_gaussian_mixture(x, o).ok());
  o = {};
  o.sigma_max = 1.0;  // below sigma_min
  EXPECT_FALSE(fit_gaussian_mixture(x, o).ok());
  o = {};
  o.components = -1;
  EXPECT_FALSE(fit_gaussian_mixture(x, o).ok());
  o = {};
  o.floor_percentile = 1.5;
  EXPECT_FALSE(fit_gaussian_mixture(x, o).ok());
  o = {};
  o.max_iterations = 0;
  EXPECT_FALSE(fit_gaussian_mixture(x, o).ok());
  o = {};
  o.components = 4;  // more than the samples
  EXPECT_FALSE(fit_gaussian_mixture(std::vector<double>{1.0, 2.0, 1.0}, o).ok());
}

TEST(GaussianMixture, RecoversKnownBumpsWithGivenK) {
  MixtureOptions o;
  o.components = 6;
  const GaussianMixture m = fit(bump_curve(kBumps, kLength), o);
  EXPECT_TRUE(m.converged);
  expect_recovered(m, kBumps, 1.0, 0.05);
  EXPECT_EQ(m.windows, 1);
}

TEST(GaussianMixture, RecoversKnownBumpsWithAutomaticK) {
  const GaussianMixture m = fit(bump_curve(kBumps, kLength));
  EXPECT_TRUE(m.converged);
  expect_recovered(m, kBumps, 1.0, 0.05);
}

TEST(GaussianMixture, AutomaticKCountsClearPeaksOnly) {
  // The bump at 200 rises 0.30 above its saddle with its neighbour at 255 (43% of its height,
  // 33% of the curve's 95th percentile): clear at the default thresholds, not at stricter ones.
  const std::vector<double> x = bump_curve(kBumps, kLength);
  MixtureOptions strict;
  strict.clear_absolute = 0.35;
  EXPECT_EQ(fit(x, strict).components.size(), kBumps.size() - 1);
  strict = {};
  strict.clear_relative = 0.5;
  EXPECT_EQ(fit(x, strict).components.size(), kBumps.size() - 1);
  // Scaling the curve or stretching it in time keeps every choice (ratios only).
  std::vector<Bump> wide = kBumps;
  for (Bump& b : wide) {
    b.centre *= 3.0;
    b.sigma *= 3.0;
    b.amplitude *= 40.0;
  }
  MixtureOptions slow;
  slow.init_smoothing = 6.0;
  slow.sigma_min = 6.0;
  EXPECT_EQ(fit(bump_curve(wide, 3 * kLength), slow).components.size(), kBumps.size());
}

TEST(GaussianMixture, RecoversThreeAndFourBumps) {
  const std::vector<Bump> three = {{60, 10, 2.0}, {150, 22, 1.0}, {205, 9, 1.5}};
  expect_recovered(fit(bump_curve(three, 260)), three, 1.0, 0.05);
  const std::vector<Bump> four = {{100, 30, 0.4}, {190, 12, 1.0}, {300, 18, 0.8}, {345, 8, 0.5}};
  expect_recovered(fit(bump_curve(four, 420)), four, 1.0, 0.05);
}

TEST(GaussianMixture, IsBitIdenticalOnRepeatedRuns) {
  const std::vector<double> x = with_noise(bump_curve(kBumps, kLength), 0.03, 7);
  const GaussianMixture a = fit(x);
  for (int run = 0; run < 3; ++run) {
    const GaussianMixture b = fit(x);
    ASSERT_EQ(a.components.size(), b.components.size());
    for (std::size_t k = 0; k < a.components.size(); ++k) {
      EXPECT_EQ(a.components[k].centre, b.components[k].centre);
      EXPECT_EQ(a.components[k].sigma, b.components[k].sigma);
      EXPECT_EQ(a.components[k].amplitude, b.components[k].amplitude);
    }
    EXPECT_EQ(a.log_likelihood, b.log_likelihood);
    EXPECT_EQ(a.iterations, b.iterations);
  }
}

TEST(GaussianMixture, AutomaticKIsStableUnderNoiseAndSmoothing) {
  const std::vector<double> clean = bump_curve(kBumps, kLength);
  for (unsigned seed : {1u, 2u, 3u}) {
    for (double sd : {0.02, 0.05}) {
      const GaussianMixture m = fit(with_noise(clean, sd, seed));
      ASSERT_EQ(m.components.size(), kBumps.size()) << "noise " << sd << " seed " << seed;
      for (std::size_t k = 0; k < kBumps.size(); ++k)
        EXPECT_NEAR(m.components[k].centre, kBumps[k].centre, 2.0) << "noise " << sd;
    }
  }
  const std::vector<double> noisy = with_noise(clean, 0.05, 11);
  // (A smoothing of 8 samples, 40-57% of the overlapping pairs' sigmas, fills their dips: they
  // are no longer clear peaks. Without any, white noise of 5% of the peaks makes clear peaks of
  // its own at the 15% level: speed curves are always smoothed, see default_analysis_mixture().)
  for (double smoothing : {1.0, 2.0, 4.0}) {
    MixtureOptions o;
    o.init_smoothing = smoothing;
    EXPECT_EQ(fit(noisy, o).components.size(), kBumps.size()) << "smoothing " << smoothing;
  }
}

TEST(GaussianMixture, DegenerateCurvesGiveFiniteResults) {
  const GaussianMixture zero = fit(std::vector<double>(100, 0.0));
  EXPECT_TRUE(zero.components.empty());
  EXPECT_EQ(zero.length, 100);
  EXPECT_TRUE(all_finite(zero));
  EXPECT_EQ(evaluate_mixture(zero), std::vector<double>(100, 0.0));

  const GaussianMixture negative = fit(std::vector<double>(50, -1.0));  // clamped to zero
  EXPECT_TRUE(negative.components.empty());

  const GaussianMixture constant = fit(std::vector<double>(300, 2.0));
  EXPECT_TRUE(all_finite(constant));
  EXPECT_FALSE(constant.components.empty());

  for (int k : {0, 1}) {
    MixtureOptions o;
    o.components = k;
    const GaussianMixture single = fit(std::vector<double>{3.0}, o);
    EXPECT_TRUE(all_finite(single));
    ASSERT_EQ(single.components.size(), 1u);
    EXPECT_EQ(single.components[0].centre, 0.0);
  }

  MixtureOptions no_floor;
  no_floor.floor_percentile = 0.0;
  no_floor.components = 2;
  std::vector<double> far(400, 0.0);  // two spikes: the tails between them underflow
  far[5] = 1.0;
  far[390] = 1.0;
  EXPECT_TRUE(all_finite(fit(far, no_floor)));
}

TEST(GaussianMixture, SigmaStaysWithinItsBounds) {
  const std::vector<Bump> bumps = {{150, 70, 1.0}, {400, 0.8, 3.0}};
  MixtureOptions o;
  o.components = 2;
  o.sigma_min = 2.0;
  o.sigma_max = 40.0;
  const GaussianMixture m = fit(bump_curve(bumps, 500), o);
  ASSERT_EQ(m.components.size(), 2u);
  EXPECT_NEAR(m.components[0].sigma, 40.0, 1e-12);  // would be 70 without the bound
  EXPECT_NEAR(m.components[1].sigma, 2.0, 1e-12);   // would be 0.8
}

TEST(GaussianMixture, ReportsWhetherItConverged) {
  const std::vector<double> x = with_noise(bump_curve(kBumps, kLength), 0.03, 5);
  MixtureOptions o;
  o.components = 6;
  o.max_iterations = 2;
  const GaussianMixture early = fit(x, o);
  EXPECT_FALSE(early.converged);
  EXPECT_LE(early.iterations, 2);
  o.max_iterations = 10000;
  const GaussianMixture done = fit(x, o);
  EXPECT_TRUE(done.converged);
  EXPECT_GE(done.log_likelihood, early.log_likelihood);
}

TEST(GaussianMixture, AmplitudesComeFromTheMixingWeights) {
  const std::vector<double> x = with_noise(bump_curve(kBumps, kLength), 0.03, 9);
  const GaussianMixture m = fit(x);
  const double mass = std::accumulate(x.begin(), x.end(), 0.0);
  EXPECT_NEAR(m.mass, mass, 1e-9 * mass);
  double weights = m.background_weight;
  for (const GaussianComponent& c : m.components) {
    weights += c.weight;
    EXPECT_NEAR(c.amplitude, mass * c.weight / (c.sigma * std::sqrt(2.0 * 3.14159265358979323846)),
                1e-12 * c.amplitude);
  }
  EXPECT_NEAR(weights, 1.0, 1e-9);
  EXPECT_NEAR(m.background_level, mass * m.background_weight / kLength, 1e-15);
  EXPECT_GT(m.background_weight, 0.0);  // the rectified noise gives a floor
}

TEST(GaussianMixture, EvaluationSumsTheComponentsAndTheFloor) {
  const GaussianMixture m = fit(with_noise(bump_curve(kBumps, kLength), 0.03, 4));
  const std::vector<double> total = evaluate_mixture(m);
  ASSERT_EQ(total.size(), static_cast<std::size_t>(kLength));
  std::vector<double> sum(kLength, m.background_level);
  for (const GaussianComponent& c : m.components) {
    const std::vector<double> one = evaluate_component(c, kLength);
    for (int t = 0; t < kLength; ++t) sum[t] += one[t];
    EXPECT_NEAR(component_value(c, c.centre), c.amplitude, 1e-15);
    EXPECT_NEAR(component_value(c, c.centre + c.sigma), c.amplitude * std::exp(-0.5), 1e-12);
  }
  for (int t = 0; t < kLength; ++t) EXPECT_NEAR(total[t], sum[t], 1e-12);
  // The model follows the clean curve closely.
  const std::vector<double> clean = bump_curve(kBumps, kLength);
  double worst = 0.0;
  for (int t = 0; t < kLength; ++t) worst = std::max(worst, std::abs(total[t] - clean[t]));
  EXPECT_LT(worst, 0.05);
}

TEST(GaussianMixture, SmoothingKeepsConstantsAndIsNormalised) {
  EXPECT_EQ(smooth_gaussian(std::vector<double>{1.0, 5.0, 2.0}, 0.0),
            (std::vector<double>{1.0, 5.0, 2.0}));
  for (double v : smooth_gaussian(std::vector<double>(20, 3.0), 2.5)) EXPECT_NEAR(v, 3.0, 1e-14);
  std::vector<double> delta(101, 0.0);
  delta[50] = 1.0;
  const std::vector<double> s = smooth_gaussian(delta, 3.0);
  EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0), 1.0, 1e-14);
  EXPECT_NEAR(s[53] / s[50], std::exp(-0.5), 1e-12);  // Gaussian of sigma 3
  EXPECT_EQ(s[50 + 13], 0.0);                         // radius ceil(4 sigma) = 12
  // Edge-clamped: a step at the end is not pulled towards zero.
  const std::vector<double> ramp = smooth_gaussian(std::vector<double>{4.0, 4.0, 4.0, 0.0}, 1.0);
  EXPECT_GT(ramp[0], 3.9);
}

// The definition, one output at a time: the tap-major loop of smooth_gaussian must give the same
// bits (each output sums the same products in the same order), for curves shorter than, as long
// as and longer than the kernel.
TEST(GaussianMixture, SmoothingEqualsTheEdgeClampedSumBitForBit) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (const int n : {1, 2, 7, 25, 49, 50, 300})
    for (const double sigma : {0.4, 1.0, 3.0, 6.0, 60.0}) {
      std::vector<double> x(n);
      for (double& v : x) v = normal(rng);
      const int radius = static_cast<int>(std::min(std::ceil(4.0 * sigma), 4.0 * n + 4.0));
      std::vector<double> kernel;
      double total = 0.0;
      for (int k = -radius; k <= radius; ++k)
        total += kernel.emplace_back(std::exp(-0.5 * (k / sigma) * (k / sigma)));
      for (double& w : kernel) w /= total;
      const std::vector<double> s = smooth_gaussian(x, sigma);
      for (int t = 0; t < n; ++t) {
        double sum = 0.0;
        for (int k = -radius; k <= radius; ++k)
          sum += kernel[k + radius] * x[std::clamp(t + k, 0, n - 1)];
        ASSERT_EQ(s[t], sum) << "n " << n << ", sigma " << sigma << ", t " << t;
      }
    }
}
TEST(GaussianMixture, WindowedFitRecoversEveryBumpOnce) {
  const std::vector<Bump> bumps = long_bumps(5);
  MixtureOptions o;
  o.window_length = 2048;
  const GaussianMixture m = fit(bump_curve(bumps, kLongLength), o);
  EXPECT_EQ(m.length, kLongLength);
  EXPECT_EQ(m.windows, 13);  // the windowed path ran
  // One component per bump, none duplicated or lost at the window seams, in order.
  expect_recovered(m, bumps, 0.5, 0.05);
  double weights = m.background_weight;
  for (const GaussianComponent& c : m.components) weights += c.weight;
  EXPECT_NEAR(weights, 1.0, 1e-3);
  EXPECT_TRUE(all_finite(m));
}

TEST(GaussianMixture, CurveNoLongerThanTheWindowIsFittedWhole) {
  const std::vector<double> x = with_noise(bump_curve(kBumps, kLength), 0.03, 7);
  MixtureOptions whole;
  whole.window_length = 0;
  const GaussianMixture reference = fit(x, whole);
  EXPECT_EQ(reference.windows, 1);
  expect_same_mixture(fit(x), reference);  // default window: 8192 > 700
  MixtureOptions exact;
  exact.window_length = kLength;
  expect_same_mixture(fit(x, exact), reference);
  MixtureOptions shorter;
  shorter.window_length = kLength - 1;
  EXPECT_GT(fit(x, shorter).windows, 1);  // one sample more than the window: windowed
}

TEST(GaussianMixture, WindowedFitDoesNotDependOnTheThreadCount) {
  const std::vector<double> x = with_noise(bump_curve(long_bumps(9), kLongLength), 0.02, 3);
  MixtureOptions o;
  o.window_length = 1024;
  Result<GaussianMixture> one = fit_gaussian_mixture(x, o, 1);
  ASSERT_TRUE(one.ok());
  EXPECT_GT(one.value().windows, 1);
  for (int threads : {2, 3, 0}) {
    Result<GaussianMixture> many = fit_gaussian_mixture(x, o, threads);
    ASSERT_TRUE(many.ok());
    expect_same_mixture(many.value(), one.value());
  }
}

TEST(GaussianMixture, RefusesATooShortWindow) {
  MixtureOptions o;
  o.window_length = 63;
  EXPECT_FALSE(fit_gaussian_mixture(bump_curve(kBumps, kLength), o).ok());
  o.window_length = 64;
  EXPECT_TRUE(fit_gaussian_mixture(bump_curve(kBumps, kLength), o).ok());
}

}  // namespace
}  // namespace kosei
