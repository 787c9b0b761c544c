// The DTW cost matrix: local costs with the time weight, and the banded recursion over them that
// fills the cumulative costs and the backpointers (scalar rows and SSE2 row pairs).
#include "core/analysis/dtw_cost_matrix.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace kosei::dtw_detail {

// d(i, j) of the formula, evaluated directly (the reference for the fast path below).
double direct_local_cost(const FeatureView& a, const FeatureView& b, int i, int j,
                         const DtwOptions& options) {
  const double* ai = a.frame(i);
  const double* bj = b.frame(j);
  double sum = 0.0;
  for (int d = 0; d < a.dims; ++d) sum += (ai[d] - bj[d]) * (ai[d] - bj[d]);
  const double dt = i * normalised_step(a.frames) - j * normalised_step(b.frames);
  return (1.0 - options.alpha * std::exp(-options.beta * dt * dt)) * std::sqrt(sum);
}

namespace {

// The time weight without an exp per cell: with j_c the column nearest the diagonal point of
// row i, e = i (M-1)/(N-1) - j_c in [-1/2, 1/2] and m = j - j_c,
//     beta (u_i - v_j)^2 = beta h^2 (m - e)^2,   h = 1 / (M-1),
// so alpha exp(-beta (u_i - v_j)^2) = p_m * T[m] with the row-independent table
// T[m] = exp(-beta h^2 m^2) and p_m = alpha exp(-beta h^2 e^2) rho^m, rho = exp(2 beta h^2 e), a
// geometric sequence along the row (relative error about width * 1e-16).
class TimeWeight {
 public:
  TimeWeight(int n, int m, const DtwOptions& options) : n_(n), m_(m), alpha_(options.alpha) {
    beta_h2_ = options.beta * normalised_step(m) * normalised_step(m);
    // |log p_m| <= beta / (M-1) (+ one padding column); beyond exp(600) p could overflow.
    usable_ = m > 1 && options.beta / (m - 1) <= 500.0;
    if (!usable_) return;
    table_.resize(2 * static_cast<std::size_t>(m) + 1);  // m = -M .. M (one padding each side)
    for (int k = -m; k <= m; ++k) table_[k + m] = std::exp(-beta_h2_ * static_cast<double>(k) * k);
  }

  // False when the cells must be evaluated directly (M == 1 or a very large beta).
  bool usable() const { return usable_; }

  // For row i from column `first` (-1 <= first <= M): the table at `first`, p at `first`, rho.
  struct Row {
    const double* table;
    double p;
    double rho;
  };
  Row row(int i, int first) const {
    const std::int64_t num = static_cast<std::int64_t>(i) * (m_ - 1);
    const std::int64_t den = std::max(1, n_ - 1);
    const std::int64_t centre = (2 * num + den) / (2 * den);  // nearest column, halves up
    const double e = static_cast<double>(num - centre * den) / static_cast<double>(den);
    const int offset = first - static_cast<int>(centre);  // m of column `first`
    return {table_.data() + offset + m_, alpha_ * std::exp(beta_h2_ * e * (2.0 * offset - e)),
            std::exp(2.0 * beta_h2_ * e)};
  }

 private:
  int n_;
  int m_;
  double alpha_;
  double beta_h2_ = 0.0;
  bool usable_ = false;
  std::vector<double> table_;  // T[k] at k + M
};

// Euclidean distance of D-vectors; kDims = 0 reads the size from `dims`. Even and odd values are
// summed separately (shorter dependency chains), the same order as recurse_row_pair().
template <int kDims>
double distance(const double* x, const double* y, int dims) {
  if constexpr (kDims == 1) return std::abs(x[0] - y[0]);  // = sqrt((x-y)^2), without the sqrt
  const int count = kDims > 0 ? kDims : dims;
  double even = 0.0, odd = 0.0;
#pragma GCC unroll 12
  for (int d = 0; d < count; ++d) (d % 2 == 0 ? even : odd) += (x[d] - y[d]) * (x[d] - y[d]);
  return std::sqrt(even + odd);
}

// One row of the recursion over columns lo .. lo + width - 1. above[k] is S(i-1, lo + k - 1),
// row[k] receives S(i, lo + k), local(k) returns d(i, lo + k) (called with k = 0, 1, ... in turn).
template <class Local>
void recurse_row(const double* above, double* row, std::uint8_t* bits, int width, Local&& local) {
  double left = kInf;
  // Returns the cell's backpointer code, computed without branches (the data would mispredict
  // them): bit 1 = the left neighbour wins, bit 0 = up beats the diagonal.
  auto cell = [&](int k) -> unsigned {
    const double diagonal = above[k];
    const double up = above[k + 1];
    const double vertical = std::min(diagonal, up);
    const unsigned code = (left < vertical ? 2u : 0u) | (up < diagonal ? 1u : 0u);
    left = std::min(left, vertical) + local(k);
    row[k] = left;
    return code;
  };
  int k = 0;
  for (; k + 4 <= width; k += 4) {
    const unsigned c0 = cell(k), c1 = cell(k + 1), c2 = cell(k + 2), c3 = cell(k + 3);
    bits[k >> 2] = static_cast<std::uint8_t>(c0 | c1 << 2 | c2 << 4 | c3 << 6);
  }
  if (k == width) return;
  unsigned packed = 0;
  for (int s = 0; k + s < width; ++s) packed |= cell(k + s) << (2 * s);
  bits[k >> 2] = static_cast<std::uint8_t>(packed);
}

// Everything a pass needs besides the two rows of costs.
struct PassInput {
  const FeatureView& a;
  const FeatureView& b;
  const DtwOptions& options;
  const TimeWeight& weight;
  const std::vector<double>& columns;  // b transposed, column c of value d at d * (M+2) + c + 1
};

// Row i with the distance and the time weight computed inside the recursion's loop, so that
// they overlap with its dependency chain.
template <int kDims>
void fused_row(const PassInput& in, int i, RowRange r, const double* above, double* row,
               std::uint8_t* bits) {
  const double* ai = in.a.frame(i);
  const double* bj = in.b.frame(r.lo);
  const int dims = in.a.dims;
  const TimeWeight::Row w = in.weight.row(i, r.lo);
  double p = w.p;
  recurse_row(above, row, bits, r.hi - r.lo + 1, [&](int k) {
    const double cost = (1.0 - p * w.table[k]) * distance<kDims>(ai, bj + k * dims, dims);
    p *= w.rho;
    return cost;
  });
}

void direct_row(const PassInput& in, int i, RowRange r, const double* above, double* row,
                std::uint8_t* bits) {
  recurse_row(above, row, bits, r.hi - r.lo + 1,
              [&](int k) { return direct_local_cost(in.a, in.b, i, r.lo + k, in.options); });
}

// b transposed and padded with one zero column on each side (see PassInput::columns).
std::vector<double> padded_columns(const FeatureView& b) {
  const std::size_t stride = static_cast<std::size_t>(b.frames) + 2;
  std::vector<double> columns(stride * b.dims, 0.0);
  for (int j = 0; j < b.frames; ++j)
    for (int d = 0; d < b.dims; ++d) columns[d * stride + j + 1] = b.frame(j)[d];
  return columns;
}

std::uint32_t load_u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Four 2-bit codes, one in each byte of `codes`, packed into one byte (code s at bits 2s).
std::uint8_t pack_four(std::uint32_t codes) {
  return static_cast<std::uint8_t>((codes * 0x41041u) >> 18);
}

// Backpointers of a row pair from the step masks of recurse_row_pair(): mask k holds, for row i
// at column lo + k, "left wins" in bit 1 and "up beats diagonal" in bit 3, and for row i+1 at
// column lo + k - 1 the same in bits 0 and 2. `masks` has width + 4 readable bytes.
void unpack_pair_codes(const std::uint8_t* masks, int width, std::uint8_t* bits_i,
                       std::uint8_t* bits_next) {
  constexpr std::uint32_t kLow = 0x01010101u;
  for (int k = 0; k < width; k += 4) {
    const std::uint32_t mi = load_u32(masks + k);
    const std::uint32_t mn = load_u32(masks + k + 1);
    bits_i[k >> 2] = pack_four((mi & (kLow << 1)) | ((mi >> 3) & kLow));
    bits_next[k >> 2] = pack_four(((mn & kLow) << 1) | ((mn >> 2) & kLow));
  }
}

#if defined(__SSE2__)
// Rows i and i+1 (same column range) together in one SSE2 register, skewed by one column: in
// step t, lane 1 computes S(i, t) and lane 0 computes S(i+1, t-1), which needs S(i, t-1) and
// S(i, t-2) from lane 1 of the two previous steps. Two cells per instruction, and two dependency
// chains in flight. The same formulas as fused_row() (the incremental weight of row i+1 starts
// one column earlier, so it may differ in the last bits).
// above[k] is S(i-1, lo + k - 1) for k in [0, width + 1]; row[k] receives S(i+1, lo + k) for
// k in [-1, width) (row[-1] = inf); masks[k] receives step k's comparisons (unpack_pair_codes()).
template <int kDims>
void recurse_row_pair(const PassInput& in, int i, RowRange r, const double* above, double* row,
                      std::uint8_t* masks) {
  const int dims = in.a.dims;
  const int count = kDims > 0 ? kDims : dims;
  const int width = r.hi - r.lo + 1;
  const std::size_t stride = static_cast<std::size_t>(in.b.frames) + 2;
  const double* columns = in.columns.data() + r.lo;  // + d * stride + k: column lo + k - 1
  const double* a_next = in.a.frame(i + 1);
  const double* a_i = in.a.frame(i);
  const TimeWeight::Row w_next = in.weight.row(i + 1, r.lo - 1);
  const TimeWeight::Row w_i = in.weight.row(i, r.lo);
  double frames[2 * 16];  // [a(i+1), a(i)] per value, interleaved
  std::vector<double> many;
  double* pairs = frames;
  if (count > 16) many.resize(2 * static_cast<std::size_t>(count)), pairs = many.data();
  for (int d = 0; d < count; ++d) pairs[2 * d] = a_next[d], pairs[2 * d + 1] = a_i[d];
  __m128d p = _mm_set_pd(w_i.p, w_next.p);  // _mm_set_pd(lane 1, lane 0)
  const __m128d rho = _mm_set_pd(w_i.rho, w_next.rho);
  const __m128d one = _mm_set1_pd(1.0);
  __m128d result = _mm_set1_pd(kInf);              // [S(i+1, t-2), S(i, t-1)]
  __m128d up_before = _mm_set_pd(above[0], kInf);  // [S(i, t-2), S(i-1, t-1)]
  for (int k = 0; k <= width; ++k) {
    // up = [S(i, t-1), S(i-1, t)], diagonal = the previous step's up, left = previous result.
    const __m128d up = _mm_loadh_pd(_mm_unpackhi_pd(result, result), above + k + 1);
    const __m128d diagonal = up_before;
    const __m128d left = result;
    const __m128d vertical = _mm_min_pd(up, diagonal);
    const int left_wins = _mm_movemask_pd(_mm_cmplt_pd(left, vertical));
    const int up_wins = _mm_movemask_pd(_mm_cmplt_pd(up, diagonal));
    __m128d even = _mm_setzero_pd(), odd = _mm_setzero_pd();
#pragma GCC unroll 12
    for (int d = 0; d < count; ++d) {
      const __m128d diff =
          _mm_sub_pd(_mm_loadu_pd(columns + d * stride + k), _mm_loadu_pd(pairs + 2 * d));
      __m128d& sum = d % 2 == 0 ? even : odd;
      sum = _mm_add_pd(sum, _mm_mul_pd(diff, diff));
    }
    const __m128d sum = _mm_add_pd(even, odd);
    const __m128d table = _mm_loadh_pd(_mm_load_sd(w_next.table + k), w_i.table + k);
    const __m128d length =
        kDims == 1 ? _mm_andnot_pd(_mm_set1_pd(-0.0),
                                   _mm_sub_pd(_mm_loadu_pd(columns + k), _mm_loadu_pd(pairs)))
                   : _mm_sqrt_pd(sum);
    const __m128d local = _mm_mul_pd(_mm_sub_pd(one, _mm_mul_pd(p, table)), length);
    p = _mm_mul_pd(p, rho);
    result = _mm_add_pd(_mm_min_pd(_mm_min_pd(left, diagonal), up), local);
    _mm_storel_pd(row + k - 1, result);
    masks[k] = static_cast<std::uint8_t>(left_wins | (up_wins << 2));
    up_before = up;
  }
}
#endif

// Computes one row (`pair` false) or rows i and i+1 (`pair` true, same column range r) into
// `row` (row i, or row i+1 for a pair) from `above` (row i-1), and their codes into `bits`.
using RowFunction = void (*)(const PassInput&, int i, RowRange r, const double* above, double* row,
                             std::uint8_t* bits_i, std::uint8_t* bits_next,
                             std::vector<std::uint8_t>& scratch, bool pair);

template <int kDims>
void compute_rows(const PassInput& in, int i, RowRange r, const double* above, double* row,
                  std::uint8_t* bits_i, std::uint8_t* bits_next, std::vector<std::uint8_t>& scratch,
                  bool pair) {
#if defined(__SSE2__)
  if (pair) {
    const int width = r.hi - r.lo + 1;
    scratch.assign(static_cast<std::size_t>(width) + 4, 0);
    recurse_row_pair<kDims>(in, i, r, above, row, scratch.data());
    unpack_pair_codes(scratch.data(), width, bits_i, bits_next);
    return;
  }
#else
  (void)scratch;
  if (pair) {
    std::vector<double> middle(static_cast<std::size_t>(r.hi - r.lo) + 3, kInf);
    fused_row<kDims>(in, i, r, above, middle.data() + 1, bits_i);
    fused_row<kDims>(in, i + 1, r, middle.data(), row, bits_next);
    return;
  }
#endif
  (void)bits_next;
  fused_row<kDims>(in, i, r, above, row, bits_i);
}

RowFunction compute_rows_for(int dims) {
  switch (dims) {
    case 1:
      return compute_rows<1>;
    case 2:
      return compute_rows<2>;
    case 3:
      return compute_rows<3>;
    case 4:
      return compute_rows<4>;
    case 6:
      return compute_rows<6>;
    case 8:
      return compute_rows<8>;
    case 12:
      return compute_rows<12>;
    default:
      return compute_rows<0>;
  }
}

}  // namespace

// One dynamic-programming pass over the band; writes every byte of `bits` (the layout's size)
// and returns S(N-1, M-1).
double accumulate_costs(const FeatureView& a, const FeatureView& b, const DtwOptions& options,
                        const BandLayout& layout, std::uint8_t* bits) {
  const int n = a.frames;
  const int m = b.frames;
  const TimeWeight weight(n, m, options);
  const std::vector<double> columns = weight.usable() ? padded_columns(b) : std::vector<double>{};
  const PassInput in{a, b, options, weight, columns};
  const RowFunction rows = compute_rows_for(a.dims);
  // Rows indexed by j + 1, so that column -1 exists (and column M, read past the last cell of a
  // pair); prev[0] = 0 is the virtual start cell before (0, 0).
  std::vector<double> prev(static_cast<std::size_t>(m) + 2, kInf);
  std::vector<double> cur(static_cast<std::size_t>(m) + 2, kInf);
  std::vector<std::uint8_t> scratch;
  prev[0] = 0.0;
  int prev_hi = -1;
  for (int i = 0; i < n;) {
    const RowRange r = layout.rows[i];
    const bool pair = weight.usable() && i + 1 < n;
    for (int j = std::max(prev_hi + 1, r.lo); j <= std::min(r.hi + 1, m); ++j) prev[j + 1] = kInf;
    const double* above = prev.data() + r.lo;  // above[k] is column lo + k - 1 of row i-1
    double* row = cur.data() + r.lo + 1;       // row[k] is column lo + k of the last row done
    std::uint8_t* bits_i = bits + layout.byte_offset[i];
    if (!weight.usable())
      direct_row(in, i, r, above, row, bits_i);
    else
      rows(in, i, r, above, row, bits_i, pair ? bits + layout.byte_offset[i + 1] : nullptr, scratch,
           pair);
    cur[r.lo] = kInf;  // column lo - 1 of this row is outside the band
    prev_hi = r.hi;
    std::swap(prev, cur);
    i += pair ? 2 : 1;
  }
  return prev[m];
}

}  // namespace kosei::dtw_detail
