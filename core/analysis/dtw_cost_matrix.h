// Internal to DTW (dtw*.cpp): the band's layout and the pass that fills its cumulative costs and
// backpointers.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/analysis/dtw.h"

namespace kosei::dtw_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Backpointer codes (2 bits per cell): 0 = from the diagonal (k-1, l-1), 1 = from (k-1, l),
// 2 or 3 = from (k, l-1). See recurse_row().

// Inclusive column range of one row of the band.
struct RowRange {
  int lo = 0;
  int hi = 0;
};

// The table's cells: one column range per row, and where each row's backpointers start.
struct BandLayout {
  std::vector<RowRange> rows;
  std::vector<std::int64_t> byte_offset;  // rows.size() + 1 entries
  std::int64_t cells = 0;
  bool full = false;
};

inline double normalised_step(int frames) {
  return frames > 1 ? 1.0 / (frames - 1) : 0.0;
}

// d(i, j) of the formula, evaluated directly (dtw_cost_matrix.cpp).
double direct_local_cost(const FeatureView& a, const FeatureView& b, int i, int j,
                         const DtwOptions& options);

// One dynamic-programming pass over the band; writes every byte of `bits` (the layout's size)
// and returns S(N-1, M-1) (dtw_cost_matrix.cpp).
double accumulate_costs(const FeatureView& a, const FeatureView& b, const DtwOptions& options,
                        const BandLayout& layout, std::uint8_t* bits);

}  // namespace kosei::dtw_detail
