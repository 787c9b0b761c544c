// How sure each boundary of a segmentation is (issue 12, item 4): the share of perturbed copies
// of the summed speed curve whose own segmentation has a boundary near it.
//
// A boundary of the paper's method is where two neighbouring bells of a mixture meet. Whether it
// is there at all, and where, depends on the clear peaks and the fit; a different partner, a time
// warp, capture noise or another frame rate change the summed curve in three ways, which the
// perturbations imitate together (each one a deterministic draw):
//  1. the performers' share of the sum and their relative timing: every performer's curve scaled
//     by exp(s N(0, 1)), the scales normalised to a mean of 1 (a partner who moves more or less),
//     and read a smooth timing offset away (unit noise over jitter_correlation_s times
//     timing_jitter_s: a partner aligned a little differently);
//  2. the local speed: the sum multiplied by exp(a n(t)), n smoothly varying unit noise
//     (Gaussian white noise smoothed over noise_correlation_s, rescaled to unit RMS);
//  3. the timing: the curve replayed through a smooth_time_warp() (rates within 1 +- warp_rate,
//     offsets up to warp_offset_s), the local rate multiplying the speed as it would.
// Each perturbed curve is segmented by the same clear peaks and EM (at most max_rate samples per
// second, to tolerance em_tolerance), started from the original fit (refit_gaussian_mixture()),
// and its boundaries are mapped back through the warp. The
// confidence of a boundary is the share of the perturbed segmentations with a boundary within
// tolerance_s of it; the first and last boundaries (the curve's ends) have confidence 1.
// Long curves are perturbed in overlapping chunks of chunk_s seconds, each boundary scored in the
// chunk it is most central in, so the cost grows linearly with the length.
#pragma once

#include <cstdint>
#include <vector>

#include "core/analysis/gaussian_mixture.h"
#include "core/analysis/segmentation.h"

namespace kosei {

// The defaults (issue 12): with them a boundary of confidence >= 0.5 of one take reappears, within
// 100 ms, in the analyses of that take with other partners in 99.7% (eleven takes of one waving
// movement, every pair) and 96% (three walks) of the cases, against a mean F1 of all boundaries
// of 0.98 and 0.90; 78% and 76% of the boundaries are that confident (kosei-cli stability
// partners). Weaker perturbations (a third of these spreads, no timing offsets) left 90-95% of the
// boundaries confident without telling the unstable ones apart. 16 perturbations, not 8: a
// confidence is a share of draws, and with 8 the walks' confident share reappearing ranged over
// 0.93-0.97 with the seed (6 seeds; 0.95-0.98 with 16). The refits stop at a relative change of
// 1e-5 (1e-6 gave the same figures for about a third more cost; 1e-4 stopped them near their start
// and made boundaries look surer than they are: 0.92-0.96).
struct ConfidenceOptions {
  int perturbations = 16;  // per chunk; 0: no perturbations, every confidence 1
  double tolerance_s = 0.05;
  double weight_spread = 0.7;  // s
  double timing_jitter_s = 0.05;
  double jitter_correlation_s = 0.5;
  double noise = 0.3;  // a
  double noise_correlation_s = 0.05;
  double warp_rate = 0.15;
  double warp_offset_s = 0.1;
  double max_rate = 60.0;  // samples per second of the perturbed copies
  double em_tolerance = 1e-5;
  double chunk_s = 20.0;
  std::uint64_t seed = 1;
};

// The confidence of every entry of `boundaries` (the segmentation of the sum of `contributions`
// by `mixture`, fitted with `mixture_options`, cut with `segment_options`), in [0, 1].
// contributions[k][t] is performer k's speed at sample t; all of one length, the mixture's.
// `fps`: samples per second of the curve. Deterministic (the seed); does not depend on threads.
std::vector<double> boundary_confidences(const std::vector<std::vector<double>>& contributions,
                                         const GaussianMixture& mixture,
                                         const SegmentBoundaries& boundaries,
                                         const MixtureOptions& mixture_options,
                                         const MixtureSegmentOptions& segment_options,
                                         const ConfidenceOptions& options, double fps);

}  // namespace kosei
