#include "core/analysis/dtw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace kosei {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The paper's local cost, written out independently of core/analysis/dtw_cost_matrix.cpp.
double reference_local(const std::vector<double>& a, const std::vector<double>& b, int dims, int i,
                       int j, double alpha, double beta) {
  const int n = static_cast<int>(a.size()) / dims;
  const int m = static_cast<int>(b.size()) / dims;
  double sum = 0.0;
  for (int d = 0; d < dims; ++d) sum += std::pow(a[i * dims + d] - b[j * dims + d], 2);
  const double u = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
  const double v = m > 1 ? static_cast<double>(j) / (m - 1) : 0.0;
  return (1.0 - alpha * std::exp(-beta * (u - v) * (u - v))) * std::sqrt(sum);
}

// Exhaustive DTW on a full (N+1) x (M+1) table: the minimum over all monotone paths.
double reference_cost(const std::vector<double>& a, const std::vector<double>& b, int dims,
                      double alpha, double beta) {
  const int n = static_cast<int>(a.size()) / dims;
  const int m = static_cast<int>(b.size()) / dims;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> s(static_cast<std::size_t>(n + 1) * (m + 1), inf);
  auto at = [&](int i, int j) -> double& { return s[(i + 1) * (m + 1) + (j + 1)]; };
  s[0] = 0.0;  // before (0, 0)
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double best = std::min({at(i, j - 1), at(i - 1, j - 1), at(i - 1, j)});
      at(i, j) = best + reference_local(a, b, dims, i, j, alpha, beta);
    }
  return at(n - 1, m - 1);
}

// Checks the path's shape and returns the sum of local costs along it.
double path_cost(const DtwResult& r, const std::vector<double>& a, const std::vector<double>& b,
                 int dims, double alpha, double beta) {
  const int n = static_cast<int>(a.size()) / dims;
  const int m = static_cast<int>(b.size()) / dims;
  EXPECT_FALSE(r.path.empty());
  if (r.path.empty()) return -1.0;
  EXPECT_EQ(r.path.front(), (DtwStep{0, 0}));
  EXPECT_EQ(r.path.back(), (DtwStep{n - 1, m - 1}));
  double total = 0.0;
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    if (k > 0) {
      const int di = r.path[k].i - r.path[k - 1].i;
      const int dj = r.path[k].j - r.path[k - 1].j;
      EXPECT_TRUE((di == 0 || di == 1) && (dj == 0 || dj == 1) && di + dj > 0)
          << "step " << k << " moves by (" << di << ", " << dj << ")";
    }
    total += reference_local(a, b, dims, r.path[k].i, r.path[k].j, alpha, beta);
  }
  return total;
}

std::vector<double> random_frames(std::mt19937& rng, int frames, int dims, bool integers) {
  std::uniform_real_distribution<double> real(-1.0, 1.0);
  std::uniform_int_distribution<int> small(0, 2);
  std::vector<double> v(static_cast<std::size_t>(frames) * dims);
  for (double& x : v) x = integers ? small(rng) : real(rng);
  return v;
}

DtwResult align(const std::vector<double>& a, const std::vector<double>& b, int dims,
                const DtwOptions& o) {
  Result<DtwResult> r = dtw_align(feature_view(a, dims), feature_view(b, dims), o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : DtwResult{};
}

// A smooth 3-D signal whose frames are all distinct, at normalised time u.
std::vector<double> smooth_signal(double u) {
  return {std::sin(9.0 * u) + 0.5 * std::sin(23.0 * u), std::cos(13.0 * u) + 0.3 * u,
          std::sin(31.0 * u + 1.0)};
}

// The warp of the test: normalised time u of the first sequence appears at psi(u) in the second.
double psi(double u) {
  return u + 0.15 * std::sin(kPi * u);
}
double psi_inverse(double v) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 100; ++it) (psi(0.5 * (lo + hi)) < v ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

struct WarpPair {
  std::vector<double> a, b;
};
WarpPair warped_pair(int n, int m) {
  WarpPair p;
  for (int i = 0; i < n; ++i)
    for (double x : smooth_signal(static_cast<double>(i) / (n - 1))) p.a.push_back(x);
  for (int j = 0; j < m; ++j)
    for (double x : smooth_signal(psi_inverse(static_cast<double>(j) / (m - 1)))) p.b.push_back(x);
  return p;
}

// RMS over the path of the distance (in frames of b) to the known warp.
double warp_rms(const DtwResult& r, int n, int m) {
  double sum = 0.0;
  for (const DtwStep& s : r.path) {
    const double expected = psi(static_cast<double>(s.i) / (n - 1)) * (m - 1);
    sum += (s.j - expected) * (s.j - expected);
  }
  return std::sqrt(sum / static_cast<double>(r.path.size()));
}

// Largest |u_i - v_j| * max(N-1, M-1) along the path: the smallest band that contains it.
double band_needed(const DtwResult& r, int n, int m) {
  double worst = 0.0;
  const double longest = std::max(n - 1, m - 1);
  for (const DtwStep& s : r.path) {
    const double du = static_cast<double>(s.i) / (n - 1) - static_cast<double>(s.j) / (m - 1);
    worst = std::max(worst, std::abs(du) * longest);
  }
  return worst;
}

TEST(Dtw, RefusesInvalidInput) {
  const std::vector<double> a = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> nan = {0.0, std::nan(""), 2.0, 3.0};
  EXPECT_FALSE(dtw_align(FeatureView{}, feature_view(a, 1)).ok());
  EXPECT_FALSE(dtw_align(feature_view(a, 1), FeatureView{a.data(), 0, 1}).ok());
  EXPECT_FALSE(dtw_align(feature_view(a, 2), feature_view(a, 1)).ok());
  EXPECT_FALSE(dtw_align(feature_view(nan, 1), feature_view(a, 1)).ok());
  DtwOptions o;
  o.alpha = 1.5;
  EXPECT_FALSE(dtw_align(feature_view(a, 1), feature_view(a, 1), o).ok());
  o = {};
  o.beta = -1.0;
  EXPECT_FALSE(dtw_align(feature_view(a, 1), feature_view(a, 1), o).ok());
  o = {};
  o.band = -2;
  EXPECT_FALSE(dtw_align(feature_view(a, 1), feature_view(a, 1), o).ok());
  const std::vector<double> huge = {0.0, 1e200, 2.0, 3.0};  // its squares would overflow
  EXPECT_FALSE(dtw_align(feature_view(a, 1), feature_view(huge, 1)).ok());
  const Result<DtwResult> bad = dtw_align(feature_view(nan, 1), feature_view(a, 1));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().what().find("non-finite"), std::string::npos);
}

TEST(Dtw, LocalCostIsTheCorrectedFormula) {
  const std::vector<double> a = {0.0, 0.0, 1.0, 2.0, 3.0, 1.0};  // 3 frames of 2
  const std::vector<double> b = {1.0, 1.0, 4.0, 5.0};            // 2 frames of 2
  DtwOptions o;
  o.alpha = 0.7;
  o.beta = 10.0;
  // (i, j) = (1, 0): u = 0.5, v = 0: weight 1 - 0.7 exp(-2.5), distance |(1,2) - (1,1)| = 1.
  EXPECT_NEAR(dtw_local_cost(feature_view(a, 2), feature_view(b, 2), 1, 0, o),
              1.0 - 0.7 * std::exp(-2.5), 1e-15);
  // On the normalised diagonal the weight is 1 - alpha.
  EXPECT_NEAR(dtw_local_cost(feature_view(a, 2), feature_view(b, 2), 2, 1, o),
              0.3 * std::sqrt(1.0 + 16.0), 1e-14);
}

TEST(Dtw, ClassicDtwMatchesExhaustiveReference) {
  std::mt19937 rng(12345);
  DtwOptions o;
  o.alpha = 0.0;
  o.band = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 1 + trial % 12;
    const int m = 1 + (trial / 12) % 12;
    const int dims = 1 + trial % 3;
    const bool ties = trial % 4 == 0;  // small integers: many equal costs
    const auto a = random_frames(rng, n, dims, ties);
    const auto b = random_frames(rng, m, dims, ties);
    const DtwResult r = align(a, b, dims, o);
    const double expected = reference_cost(a, b, dims, 0.0, o.beta);
    ASSERT_NEAR(r.cost, expected, 1e-9) << n << "x" << m << " dims " << dims;
    ASSERT_NEAR(path_cost(r, a, b, dims, 0.0, o.beta), expected, 1e-9) << n << "x" << m;
  }
}

TEST(Dtw, WeightedDtwMatchesExhaustiveReference) {
  std::mt19937 rng(777);
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 1 + trial % 12;
    const int m = 1 + (trial / 12) % 12;
    const int dims = 1 + trial % 3;
    DtwOptions o;
    o.alpha = trial % 2 == 0 ? 0.5 : 0.9;
    o.beta = trial % 3 == 0 ? 3.0 : kDtwDefaultBeta;
    o.band = trial % 5 == 0 ? -1 : 0;
    const auto a = random_frames(rng, n, dims, trial % 4 == 0);
    const auto b = random_frames(rng, m, dims, trial % 4 == 0);
    const DtwResult r = align(a, b, dims, o);
    const double expected = reference_cost(a, b, dims, o.alpha, o.beta);
    ASSERT_NEAR(r.cost, expected, 1e-9) << n << "x" << m << " dims " << dims;
    ASSERT_NEAR(path_cost(r, a, b, dims, o.alpha, o.beta), expected, 1e-9) << n << "x" << m;
  }
}

TEST(Dtw, LargerTablesMatchExhaustiveReference) {
  // Long rows exercise the geometric time weight and rows computed in pairs (odd and even N).
  std::mt19937 rng(99);
  const int sizes[][3] = {{57, 40, 1}, {40, 57, 2}, {64, 64, 4}, {33, 97, 3}, {97, 33, 5}};
  for (const auto& s : sizes) {
    DtwOptions o;
    o.band = 0;
    o.beta = 20.0;
    const auto a = random_frames(rng, s[0], s[2], false);
    const auto b = random_frames(rng, s[1], s[2], false);
    const DtwResult r = align(a, b, s[2], o);
    const double expected = reference_cost(a, b, s[2], o.alpha, o.beta);
    EXPECT_NEAR(r.cost, expected, 1e-9 * expected) << s[0] << "x" << s[1];
    EXPECT_NEAR(path_cost(r, a, b, s[2], o.alpha, o.beta), expected, 1e-9 * expected);
  }
}

TEST(Dtw, VeryLargeBetaIsEvaluatedExactly) {
  std::mt19937 rng(5);
  DtwOptions o;
  o.band = 0;
  o.beta = 5000.0;  // beyond the fast weight's range for M = 9
  const auto a = random_frames(rng, 8, 2, false);
  const auto b = random_frames(rng, 9, 2, false);
  const DtwResult r = align(a, b, 2, o);
  EXPECT_NEAR(r.cost, reference_cost(a, b, 2, o.alpha, o.beta), 1e-9);
}

TEST(Dtw, EqualCostsPreferTheDiagonal) {
  const std::vector<double> zeros(5, 0.0);
  DtwOptions o;
  o.alpha = 0.0;
  const DtwResult r = align(zeros, zeros, 1, o);
  ASSERT_EQ(r.path.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(r.path[k], (DtwStep{k, k}));
}

TEST(Dtw, IdenticalInputsGiveTheDiagonalAndZeroCost) {
  const WarpPair p = warped_pair(301, 2);
  for (int dims : {1, 3}) {
    std::vector<double> a = p.a;
    if (dims == 1)
      for (std::size_t f = 0; f < a.size() / 3; ++f) a[f] = p.a[3 * f];
    a.resize(a.size() / 3 * dims);
    const DtwResult r = align(a, a, dims, DtwOptions{});
    EXPECT_EQ(r.cost, 0.0);
    ASSERT_EQ(r.path.size(), a.size() / dims);
    for (std::size_t k = 0; k < r.path.size(); ++k)
      ASSERT_EQ(r.path[k], (DtwStep{static_cast<int>(k), static_cast<int>(k)}));
  }
}

TEST(Dtw, RecoversAKnownWarp) {
  const int n = 300;
  const int m = 240;
  const WarpPair p = warped_pair(n, m);
  for (double alpha : {0.0, 0.5}) {
    DtwOptions o;
    o.alpha = alpha;
    const DtwResult r = align(p.a, p.b, 3, o);
    EXPECT_LT(warp_rms(r, n, m), 1.0) << "alpha " << alpha;
    EXPECT_FALSE(r.touched_band_edge);
  }
}

TEST(Dtw, BandedEqualsFullWhenThePathFitsAndFlagsANarrowBand) {
  const int n = 300;
  const int m = 240;
  const WarpPair p = warped_pair(n, m);
  DtwOptions full;
  full.band = 0;
  const DtwResult exact = align(p.a, p.b, 3, full);
  const double needed = band_needed(exact, n, m);
  ASSERT_GT(needed, 20.0);  // the warp is far from the diagonal

  DtwOptions banded;
  banded.band = static_cast<int>(std::ceil(needed)) + 3;
  const DtwResult inside = align(p.a, p.b, 3, banded);
  EXPECT_NEAR(inside.cost, exact.cost, 1e-12 * exact.cost);
  EXPECT_EQ(inside.path, exact.path);
  EXPECT_FALSE(inside.touched_band_edge);
  EXPECT_EQ(inside.band, banded.band);
  EXPECT_LT(inside.cells, exact.cells);

  banded.band = 5;
  const DtwResult narrow = align(p.a, p.b, 3, banded);
  EXPECT_TRUE(narrow.touched_band_edge);
  EXPECT_GT(narrow.cost, exact.cost);
  EXPECT_EQ(narrow.passes, 1);
}

TEST(Dtw, AutomaticBandWidensUntilThePathFits) {
  const int n = 1000;
  const int m = 1000;
  const WarpPair p = warped_pair(n, m);  // needs a band of about 150 frames
  DtwOptions full;
  full.band = 0;
  const DtwResult exact = align(p.a, p.b, 3, full);
  ASSERT_GT(band_needed(exact, n, m), 110.0);
  const DtwResult automatic = align(p.a, p.b, 3, DtwOptions{});
  EXPECT_GE(automatic.passes, 2);  // started at 100 frames, too narrow
  EXPECT_FALSE(automatic.touched_band_edge);
  EXPECT_GT(automatic.band, 100);
  EXPECT_EQ(automatic.path, exact.path);
  EXPECT_NEAR(automatic.cost, exact.cost, 1e-12 * exact.cost);
}

TEST(Dtw, BackpointerBudgetIsEnforced) {
  const WarpPair p = warped_pair(1000, 1000);
  DtwOptions o;
  o.band = 0;
  o.max_backpointer_bytes = 100000;  // the full table needs 250000 bytes
  EXPECT_FALSE(dtw_align(feature_view(p.a, 3), feature_view(p.b, 3), o).ok());
  o.band = -1;  // 100 frames: about 50000 bytes; 200 would need about 100000
  o.max_backpointer_bytes = 80000;
  const DtwResult r = align(p.a, p.b, 3, o);
  EXPECT_EQ(r.passes, 1);
  EXPECT_TRUE(r.touched_band_edge);  // could not widen: the caller is told
}

TEST(Dtw, LengthOneSequences) {
  const std::vector<double> one = {2.0};
  const std::vector<double> five = {1.0, 2.0, 4.0, 0.0, 3.0};
  DtwOptions o;
  o.alpha = 0.5;
  o.beta = 2.0;
  const DtwResult single = align(one, one, 1, o);
  ASSERT_EQ(single.path.size(), 1u);
  EXPECT_EQ(single.cost, 0.0);
  for (const bool swap : {false, true}) {
    const DtwResult r = swap ? align(five, one, 1, o) : align(one, five, 1, o);
    ASSERT_EQ(r.path.size(), 5u);
    const double expected = swap ? reference_cost(five, one, 1, o.alpha, o.beta)
                                 : reference_cost(one, five, 1, o.alpha, o.beta);
    EXPECT_NEAR(r.cost, expected, 1e-12);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(swap ? r.path[k].i : r.path[k].j, k);
  }
}

TEST(Dtw, VeryDifferentLengths) {
  const int n = 80;
  const int m = 240;  // 1:3
  const WarpPair p = warped_pair(n, m);
  for (const bool swap : {false, true}) {
    const DtwResult r = swap ? align(p.b, p.a, 3, DtwOptions{}) : align(p.a, p.b, 3, DtwOptions{});
    const double expected = swap ? reference_cost(p.b, p.a, 3, 0.5, kDtwDefaultBeta)
                                 : reference_cost(p.a, p.b, 3, 0.5, kDtwDefaultBeta);
    EXPECT_NEAR(r.cost, expected, 1e-9 * expected);
    if (!swap) {
      EXPECT_LT(warp_rms(r, n, m), 3.0);  // one frame of a is three of b
    }
  }
}

TEST(Dtw, NarrowBandOnVeryDifferentLengthsStaysConnected) {
  // With a band of one frame and six columns per row, each row must be widened to meet the
  // previous one, or no path would exist.
  std::mt19937 rng(8);
  const auto a = random_frames(rng, 10, 1, false);
  const auto b = random_frames(rng, 60, 1, false);
  DtwOptions o;
  o.band = 1;
  const DtwResult r = align(a, b, 1, o);
  ASSERT_TRUE(std::isfinite(r.cost));
  EXPECT_NEAR(path_cost(r, a, b, 1, o.alpha, o.beta), r.cost, 1e-9);
  EXPECT_GE(r.cost, reference_cost(a, b, 1, o.alpha, o.beta) - 1e-9);
}

TEST(Dtw, IsDeterministic) {
  std::mt19937 rng(3);
  const auto a = random_frames(rng, 200, 2, true);
  const auto b = random_frames(rng, 170, 2, true);
  const DtwResult first = align(a, b, 2, DtwOptions{});
  for (int k = 0; k < 3; ++k) {
    const DtwResult again = align(a, b, 2, DtwOptions{});
    EXPECT_EQ(again.path, first.path);
    EXPECT_EQ(again.cost, first.cost);
  }
}

// `frames` frames of smooth_signal at a random-walk time warp: normalised times from 0 to 1 whose
// increments are independent uniform draws in [0.4, 1.6] times their mean.
std::vector<double> random_walk_warped(std::mt19937& rng, int frames) {
  std::uniform_real_distribution<double> step(0.4, 1.6);
  std::vector<double> u(frames, 0.0);
  for (int j = 1; j < frames; ++j) u[j] = u[j - 1] + step(rng);
  std::vector<double> out;
  for (int j = 0; j < frames; ++j)
    for (double x : smooth_signal(u[j] / u[frames - 1])) out.push_back(x);
  return out;
}

TEST(Dtw, AutomaticBandEqualsFullDtwOnRandomWalkWarps) {
  std::mt19937 rng(21);
  for (const auto& [n, m] : {std::pair{500, 450}, std::pair{1200, 1300}, std::pair{2000, 1800}}) {
    const std::vector<double> a = random_walk_warped(rng, n);
    const std::vector<double> b = random_walk_warped(rng, m);
    DtwOptions full;
    full.band = 0;
    const DtwResult exact = align(a, b, 3, full);
    const DtwResult automatic = align(a, b, 3, DtwOptions{});
    EXPECT_FALSE(automatic.touched_band_edge) << n;
    EXPECT_GT(automatic.band, 0) << n;  // banded, not full
    EXPECT_LT(automatic.cells, exact.cells) << n;
    EXPECT_EQ(automatic.path, exact.path) << n;
    EXPECT_NEAR(automatic.cost, exact.cost, 1e-12 * exact.cost) << n;
    EXPECT_GT(band_needed(exact, n, m), 5.0) << n;  // the warp is not the diagonal
  }
}

// Long inputs (from 8192 frames) start from a band placed by a coarse alignment of block means
// instead of 10% of the length: one pass, far fewer cells, and still the exact optimum.
TEST(Dtw, CoarselyPlacedBandOfLongInputsEqualsFullDtw) {
  const int n = 8300, m = 9000;
  const WarpPair p = warped_pair(n, m);
  DtwOptions full;
  full.band = 0;
  const DtwResult exact = align(p.a, p.b, 3, full);
  const DtwResult automatic = align(p.a, p.b, 3, DtwOptions{});
  const double needed = band_needed(exact, n, m);
  ASSERT_GT(needed, 500.0);  // the warp strays far from the diagonal
  EXPECT_EQ(automatic.passes, 1);
  EXPECT_FALSE(automatic.touched_band_edge);
  EXPECT_GT(automatic.band, needed);
  EXPECT_LT(automatic.band, needed + 1000.0);  // placed by the data, not 10% of the length
  EXPECT_EQ(automatic.path, exact.path);
  EXPECT_NEAR(automatic.cost, exact.cost, 1e-12 * exact.cost);
}

}  // namespace
}  // namespace kosei
