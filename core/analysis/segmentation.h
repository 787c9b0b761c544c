// Segment boundaries of a speed curve (NOTES "Analysis" 4).
//
// The paper's method cuts where neighbouring weighted Gaussians of a fitted mixture intersect;
// its earlier method, kept as a baseline, cuts at the speed minima (zero acceleration), which
// over-segments on capture jitter. Both return boundaries in samples of the curve they were given
// (for the summed curve of an alignment: path indices), which path_frame() maps back to frames.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/analysis/dtw.h"
#include "core/analysis/gaussian_mixture.h"

namespace kosei {

// Boundaries of a curve of L samples, first 0, last L-1 (a single 0 when L == 1), both arrays
// strictly increasing and of the same size: position[b] in samples, index[b] = round(position[b]).
// Boundaries closer than one sample after rounding are merged into the earlier one.
struct SegmentBoundaries {
  std::vector<double> position;
  std::vector<int> index;
  int segment_count() const { return index.empty() ? 0 : static_cast<int>(index.size()) - 1; }
};

// The t in [min(a.centre, b.centre), max(a.centre, b.centre)] where the weighted Gaussians
// meet, A_a exp(-(t-c_a)^2 / 2 s_a^2) = A_b exp(-(t-c_b)^2 / 2 s_b^2), from the quadratic in t.
// nullopt when one dominates the other over the whole interval, when the centres coincide, or
// when an amplitude is not > 0.
std::optional<double> gaussian_intersection(const GaussianComponent& a, const GaussianComponent& b);

// Parameters of segment_by_mixture().
struct MixtureSegmentOptions {
  // Components whose amplitude is below this fraction of the largest amplitude are ignored.
  double min_relative_amplitude = 0.02;
};

// Boundaries of the mixture's curve (mixture.length samples): with the kept components sorted by
// centre, one boundary between each pair of neighbours at gaussian_intersection(), or, without an
// intersection, at the minimum of the mixture (kept components) between their centres. Pairs with
// coinciding centres give no boundary. A zero-length mixture gives no boundaries.
SegmentBoundaries segment_by_mixture(const GaussianMixture& mixture,
                                     const MixtureSegmentOptions& options = {});

// Parameters of segment_by_speed_minima().
struct SpeedMinimaOptions {
  double smoothing_sigma = 1.0;  // light Gaussian smoothing (samples) before differentiating
  int min_separation = 0;        // a minimum closer than this to the previous boundary is ignored
};

// The baseline: a boundary at every sample t (0 < t < L-1) where the discrete derivative
// s(t) - s(t-1) of the smoothed speed s is negative and s(t+1) - s(t) is >= 0 (a speed minimum,
// zero acceleration), scanning left to right from boundary 0 and skipping minima closer than
// min_separation samples to the last accepted boundary. Empty speed gives no boundaries.
SegmentBoundaries segment_by_speed_minima(std::span<const double> speed,
                                          const SpeedMinimaOptions& options = {});

// A point of a warping path, as (fractional) frames of both sequences.
struct PathFrame {
  double i = 0.0;  // frame of the first sequence
  double j = 0.0;  // frame of the second sequence
};

// The frames at path index p (clamped to [0, path.size()-1]); a fractional p interpolates
// linearly between path[floor(p)] and the next step. Precondition: !path.empty().
PathFrame path_frame(std::span<const DtwStep> path, double p);

// path_frame() of every boundary position.
std::vector<PathFrame> path_frames(std::span<const DtwStep> path,
                                   const SegmentBoundaries& boundaries);

}  // namespace kosei
