// Dynamic time warping with the paper's time-difference weight (NOTES "Analysis" 3, eq. 3 and
// the corrected eq. 4).
//
// Two sequences of feature vectors a (N frames) and b (M frames), D values per frame, are aligned
// by the cumulative cost
//
//     S(k, l) = d(k, l) + min(S(k, l-1), S(k-1, l-1), S(k-1, l))
//     d(i, j) = (1 - alpha * exp(-beta * (u_i - v_j)^2)) * |a_i - b_j|
//
// where |.| is the Euclidean distance and u_i = i / (N-1), v_j = j / (M-1) are normalised times in
// [0, 1] (0 for a sequence of one frame), so that the first and the last frames of both sequences
// sit on the normalised diagonal. The path runs from (0, 0) to (N-1, M-1), one of the three steps
// at a time, and is recovered by backtracking the recorded argmins.
//
// Memory: two rows of costs plus a backpointer table of 2 bits per evaluated cell (only the
// cells inside the band), never an N x M table of numbers. Time: O(number of cells in the band);
// the inner loop computes two rows at once in SSE2 registers and evaluates the time weight
// incrementally (no exp per cell), equal to dtw_local_cost() within about 1e-12 relative.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/base/result.h"

namespace kosei {

// A non-owning row-major view of `frames` x `dims` doubles: frame f is data[f*dims, (f+1)*dims).
// Valid when frames >= 1, dims >= 1 and data points to frames*dims values that outlive the call.
struct FeatureView {
  const double* data = nullptr;
  int frames = 0;
  int dims = 0;

  const double* frame(int f) const { return data + static_cast<std::ptrdiff_t>(f) * dims; }
};

// A view of `values` as frames of `dims` values (values.size() must be a multiple of dims).
inline FeatureView feature_view(const std::vector<double>& values, int dims) {
  return {values.data(), dims > 0 ? static_cast<int>(values.size()) / dims : 0, dims};
}

// The default tolerated time difference: at |u - v| = 0.15 (15% of the length) the discount
// alpha * exp(-beta (u - v)^2) has fallen to alpha / e.
inline constexpr double kDtwDefaultBeta = 1.0 / (0.15 * 0.15);

// Parameters of dtw_align().
struct DtwOptions {
  // Discount on the diagonal, 0 <= alpha < 1 (NOTES: at 1 a match on the diagonal would cost
  // nothing whatever the features). 0 gives classic DTW; 0.5 makes a match at equal
  // normalised time cost half of the same match far from the diagonal.
  double alpha = 0.5;
  // Sharpness of the discount in normalised time units, beta >= 0 (see kDtwDefaultBeta).
  double beta = kDtwDefaultBeta;
  // Sakoe-Chiba band: cell (i, j) is evaluated when |u_i - v_j| * max(N-1, M-1) <= band, i.e.
  // `band` is a half-width in frames of the longer sequence, around the normalised diagonal.
  // Every row also keeps the cells next to the diagonal point and stays connected to the previous
  // row, so a path always exists; rows 2p and 2p+1 share the union of their ranges. 0: full
  // (exact) DTW. -1: automatic (see dtw_align()).
  int band = -1;
  // Upper bound on the backpointer table (2 bits per cell). An explicit band that needs more is an
  // error; the automatic band stops widening before it would exceed it.
  std::size_t max_backpointer_bytes = std::size_t{400} << 20;
};

// One step of a warping path: frame i of the first sequence corresponds to frame j of the second.
struct DtwStep {
  int i = 0;
  int j = 0;
  bool operator==(const DtwStep&) const = default;
};

// The alignment found by dtw_align().
struct DtwResult {
  // (0, 0) first, (N-1, M-1) last; each step increases i, j or both by exactly 1.
  std::vector<DtwStep> path;
  double cost = 0.0;               // S(N-1, M-1): sum of d(i, j) along the path
  int band = 0;                    // band half-width actually used; 0 = full
  bool touched_band_edge = false;  // path came within 1 cell of a band edge (the optimum over
                                   // all paths may differ): callers should warn
  int passes = 0;                  // dynamic-programming passes run (automatic band widening)
  std::int64_t cells = 0;          // cells evaluated in the last pass
};

// Aligns `a` and `b` (both valid views with the same dims, |values| <= 1e100) with `options`
// (0 <= alpha < 1, beta >= 0 and finite, band >= -1).
//
// Ties between predecessors are broken deterministically: diagonal, then (k-1, l), then (k, l-1).
// Automatic band: starts at ceil(0.1 * max(N, M)) frames, clamped to [64, 4096]; from 8192 frames
// instead at the largest distance from the normalised diagonal of the exact (full) alignment of
// block means (at most 1024 per sequence, the same options), plus four blocks and 64 frames. It
// doubles while the path touches the band edge, until the band covers the whole table (full DTW,
// exact) or the next band would exceed max_backpointer_bytes (then touched_band_edge stays set).
// Errors: invalid views, dims mismatch, non-finite or huge values, invalid options, or an explicit
// band whose backpointers exceed max_backpointer_bytes.
Result<DtwResult> dtw_align(const FeatureView& a, const FeatureView& b,
                            const DtwOptions& options = {});

// The local cost d(i, j) of the formula above (for tests, plots and checks; not used in the
// inner loop). Preconditions as dtw_align(), 0 <= i < a.frames, 0 <= j < b.frames.
double dtw_local_cost(const FeatureView& a, const FeatureView& b, int i, int j,
                      const DtwOptions& options);

}  // namespace kosei
