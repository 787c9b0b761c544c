// A curve as a sum of Gaussian bumps, fitted by EM (NOTES "Analysis" 4, the corrected eq. 5).
//
// Model, for t = 0 .. L-1 in samples (on a DTW path: path indices):
//
//     x(t) ≈ b + sum_k A_k exp(-(t - c_k)^2 / (2 sigma_k^2))
//
// i.e. the paper's w_i exp(-s_i^2 (t - c_i)^2) with w = A and s^2 = 1 / (2 sigma^2), plus a
// constant floor b >= 0. EM fits densities, so the curve, with negative values clamped to 0, is
// treated as sample weights over t: the normalised curve x(t) / W, W = sum_t x(t), is modelled as
// the mixture density p(t) = pi_b / L + sum_k pi_k N(t; c_k, sigma_k). The floor's weight pi_b is
// not fitted but fixed from a low percentile of the smoothed curve: it absorbs the level that
// real speed curves never drop below and the rectified noise between movements, so that no
// Gaussian has to, without letting a fitted uniform component explain moderate bumps away.
// Amplitudes follow from the mixing weights: A_k = W pi_k / (sigma_k sqrt(2 pi)), b = W pi_b / L.
//
// The fit is deterministic (bit-identical for identical input and options). Components near the
// ends of the curve are fitted as if the curve continued (no truncation correction), so a bump cut
// by an end is estimated slightly narrower and shifted inwards.
#pragma once

#include <span>
#include <vector>

#include "core/base/result.h"

namespace kosei {

// One Gaussian of a fitted mixture; t and sigma in samples.
struct GaussianComponent {
  double centre = 0.0;     // c
  double sigma = 1.0;      // > 0
  double weight = 0.0;     // mixing weight pi (all weights and the background sum to 1)
  double amplitude = 0.0;  // A: peak height in curve units
};

// Parameters of fit_gaussian_mixture().
struct MixtureOptions {
  // Number of Gaussians K; 0 chooses it automatically: one per clear peak (see
  // fit_gaussian_mixture()).
  int components = 0;
  // A clear peak of the smoothed curve rises above its saddle (its persistence) by at least
  // clear_relative of its own height and by at least clear_absolute times the 95th percentile of
  // the smoothed curve. Both are ratios, so the choice does not depend on the curve's units, its
  // length, its sampling rate or its tempo.
  double clear_relative = 0.3;
  double clear_absolute = 0.15;
  // Bounds on every sigma, in samples: sigma_min > 0, and sigma_max >= sigma_min or 0 for no
  // upper bound (the default: a movement may last as long as it does).
  double sigma_min = 2.0;
  double sigma_max = 0.0;
  // The floor b is this percentile (0..1) of the smoothed curve (at most half of the mass);
  // 0 = no floor.
  double floor_percentile = 0.05;
  // EM stops when the log-likelihood changes by less than tolerance * |log-likelihood| between
  // two iterations, or when no centre or sigma moves by more than 1e-9 samples and no weight by
  // more than 1e-12; otherwise after max_iterations (converged = false).
  double tolerance = 1e-10;
  int max_iterations = 10000;
  // Gaussian smoothing (sigma in samples) of the curve before its peaks are located.
  double init_smoothing = 2.0;
  // n of the BIC reported with the fit; 0 = L (the curve read as a histogram of L samples).
  double sample_size = 0.0;
  // Automatic K on a curve longer than this many samples is fitted in overlapping windows (see
  // fit_gaussian_mixture()); 0 = never. The default, 8192 samples (68 s at 120 Hz), keeps every
  // take of ordinary length, slowed down three times, on the whole-curve fit, and bounds the cost
  // and the iterations of one EM run on hour-long timelines. Requires 0 or >= 64.
  int window_length = 8192;
};

// A fitted mixture.
struct GaussianMixture {
  std::vector<GaussianComponent> components;  // sorted by centre
  double background_weight = 0.0;             // pi_b (0 without a floor)
  double background_level = 0.0;              // b, curve units
  int length = 0;                             // L
  double mass = 0.0;                          // W = sum of the clamped curve
  // n * sum_t (x(t) / W) log p(t), with n the BIC sample size; 0 for a zero curve.
  double log_likelihood = 0.0;
  double bic = 0.0;       // -2 log_likelihood + (3K - 1) log n
  int iterations = 0;     // EM steps of this fit (windowed: summed over the windows)
  bool converged = true;  // false when max_iterations stopped EM (windowed: in some window)
  int windows = 1;        // curves fitted: 1, or the number of windows of a windowed fit
};

// Fits the mixture to `curve` (L >= 1 finite values; negative values count as 0).
//
// Initialisation: the curve is smoothed (init_smoothing) and its local maxima ranked by
// persistence (height above the saddle where they merge with a higher peak, curve_peaks.h).
// Automatic K starts one component at every clear peak (see MixtureOptions); a given K starts at
// the K most persistent peaks (further ones, if K exceeds the peaks, at the midpoints of the
// widest gaps). Sigma starts from the half-height width, weights from the peak heights. EM then
// runs to convergence with sigma clamped to [sigma_min, sigma_max] in every M step, accelerated
// by SQUAREM extrapolation (kept only when it does not lose likelihood); each component is
// evaluated within 9 sigma of its centre (beyond, it is below 3e-18 of its peak).
//
// Why clear peaks choose K (issue 12): each movement is one bell of speed (Flash and Hogan), so a
// movement is a peak that a real pause separates from its neighbours. Persistence relative to the
// peak's height and to the curve's level does not depend on units, rate, length or tempo. The
// BIC search it replaces (n = L, fixed sigma bounds) chose 13 or 11 components for the same salsa
// take against itself or against a warped copy, cut the eleven takes of one waving movement into
// 2 to 4 segments where each of their ~24 strokes is a clear peak, and gave a mean F1 of 0.25
// between the boundaries of one take with different partners; with clear peaks, 0.92 (kosei-cli
// stability partners on the eleven takes; 0.94 on the three walks).
// A zero curve gives no components. Errors: empty or non-finite curve, invalid options, more
// components than samples.
//
// Windowed fit (automatic K and L > window_length > 0; otherwise the whole curve is fitted as
// above, bit for bit as without windows): one EM run over a long curve with hundreds of
// components converges slowly, and its cost grows with K * L. The curve is split into n = ceil((L -
// O) / (W - O)) windows of W = window_length samples, O = W / 4, starting evenly at round(i (L - W)
// / (n - 1)) (so neighbours overlap by at least O). Between window i and i+1 a cut is placed at the
// lowest sample of the curve smoothed by max(init_smoothing, sigma_min) within the middle half of
// their overlap (ties: the first), i.e. in a pause rather than inside a movement, at least O / 4
// from either window's end. Every window is fitted independently as above (its own floor, BIC and
// clear peaks), and keeps the components whose centre c lies in [cut before, cut after),
// so each bump is kept once. The merged mixture holds them sorted by centre with their
// amplitudes and sigmas, weights A sigma sqrt(2 pi) / W (of the whole curve's mass), a floor b
// averaging the windows' floors over their cut intervals; log_likelihood, bic and iterations
// are the sums over the windows, converged their conjunction, windows their number.
// `threads` (0 = std::thread::hardware_concurrency()) fits windows in parallel; the result does
// not depend on it.
Result<GaussianMixture> fit_gaussian_mixture(std::span<const double> curve,
                                             const MixtureOptions& options = {}, int threads = 1);

// fit_gaussian_mixture() with automatic K of a curve close to one fitted before (a perturbed copy
// of it, samples in the same units): the same clear peaks choose K, but each starts from the
// nearest component of `start` within 3 of its sigmas (greedily by distance, each component once)
// instead of from the curve's shape, so EM needs few iterations; never windowed. Errors: those
// of fit_gaussian_mixture().
Result<GaussianMixture> refit_gaussian_mixture(std::span<const double> curve,
                                               const GaussianMixture& start,
                                               const MixtureOptions& options = {});

// A exp(-(t - c)^2 / (2 sigma^2)).
double component_value(const GaussianComponent& component, double t);

// The model curve b + sum_k A_k exp(-(t - c_k)^2 / 2 sigma_k^2) at one t.
double mixture_value(const GaussianMixture& mixture, double t);

// component_value() at t = 0 .. length-1.
std::vector<double> evaluate_component(const GaussianComponent& component, int length);

// The model curve b + sum_k A_k exp(...) at t = 0 .. mixture.length-1.
std::vector<double> evaluate_mixture(const GaussianMixture& mixture);

// Gaussian smoothing of `x` with standard deviation `sigma` samples: a normalised kernel of
// radius ceil(4 sigma) (at most 4 L + 4), samples beyond the ends replaced by the end samples
// (edge-clamped). sigma <= 0 (or NaN) returns a copy. Same length as x.
std::vector<double> smooth_gaussian(std::span<const double> x, double sigma);

}  // namespace kosei
