#include "core/analysis/dtw.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/analysis/dtw_cost_matrix.h"

namespace kosei {
namespace {

using dtw_detail::accumulate_costs;
using dtw_detail::BandLayout;
using dtw_detail::direct_local_cost;
using dtw_detail::normalised_step;
using dtw_detail::RowRange;

// Larger feature values could overflow the squared distances and the cumulative costs.
constexpr double kMaxValue = 1e100;

// Column range of row i in the band of half-width `band` frames of the longer sequence.
RowRange band_row(int n, int m, int band, int i, int prev_hi) {
  const int longest = std::max(n - 1, m - 1);
  const double half_width = static_cast<double>(band) * (m - 1) / longest;
  const std::int64_t num = static_cast<std::int64_t>(i) * (m - 1);
  const auto below = static_cast<int>(num / (n - 1));
  const int above = below + (num % (n - 1) != 0 ? 1 : 0);
  const double centre = static_cast<double>(num) / (n - 1);
  RowRange r;
  r.lo = std::min(below, static_cast<int>(std::ceil(centre - half_width)));
  r.hi = std::max(above, static_cast<int>(std::floor(centre + half_width)));
  r.lo = std::max(0, std::min(r.lo, prev_hi + 1));  // stay connected to the previous row
  r.hi = std::min(m - 1, r.hi);
  return r;
}

// Row ranges of the band (0 = full). Rows 2p and 2p+1 share the union of their ranges, so that
// they can be computed together (recurse_row_pair()).
BandLayout band_layout(int n, int m, int band) {
  BandLayout layout;
  layout.rows.assign(n, RowRange{0, m - 1});
  layout.byte_offset.resize(static_cast<std::size_t>(n) + 1);
  layout.full = band <= 0 || band >= std::max(n - 1, m - 1) || n == 1 || m == 1;
  if (!layout.full) {
    int prev_hi = -1;
    for (int i = 0; i < n; ++i)
      layout.rows[i] = band_row(n, m, band, i, prev_hi), prev_hi = layout.rows[i].hi;
    for (int i = 0; i + 1 < n; i += 2) layout.rows[i].hi = layout.rows[i + 1].hi;
    for (int i = 0; i + 1 < n; i += 2) layout.rows[i + 1].lo = layout.rows[i].lo;
  }
  for (int i = 0; i < n; ++i) {
    const int width = layout.rows[i].hi - layout.rows[i].lo + 1;
    layout.cells += width;
    layout.byte_offset[i + 1] = layout.byte_offset[i] + (width + 3) / 4;
  }
  return layout;
}

unsigned backpointer(const BandLayout& layout, const std::uint8_t* bits, int i, int j) {
  const int k = j - layout.rows[i].lo;
  const std::uint8_t byte = bits[layout.byte_offset[i] + (k >> 2)];
  return (byte >> (2 * (k & 3))) & 3u;
}

bool near_band_edge(const BandLayout& layout, int m, int i, int j) {
  if (layout.full) return false;
  const RowRange r = layout.rows[i];
  return (r.lo > 0 && j - r.lo <= 1) || (r.hi < m - 1 && r.hi - j <= 1);
}

// Follows the backpointers from (N-1, M-1) to (0, 0).
void backtrack(const BandLayout& layout, const std::uint8_t* bits, int n, int m,
               DtwResult& result) {
  result.path.clear();
  result.path.reserve(static_cast<std::size_t>(n) + m);
  result.touched_band_edge = false;
  int i = n - 1;
  int j = m - 1;
  for (;;) {
    result.path.push_back({i, j});
    if (near_band_edge(layout, m, i, j)) result.touched_band_edge = true;
    if (i == 0 && j == 0) break;
    const unsigned code = backpointer(layout, bits, i, j);
    if ((code & 2u) == 0) --i;  // diagonal or up
    if (code != 1u) --j;        // diagonal or left
  }
  std::reverse(result.path.begin(), result.path.end());
}

std::string validate_view(const FeatureView& v, const char* name) {
  if (v.data == nullptr || v.frames < 1 || v.dims < 1)
    return std::string("DTW: sequence ") + name + " is empty";
  const std::int64_t count = static_cast<std::int64_t>(v.frames) * v.dims;
  for (std::int64_t k = 0; k < count; ++k)
    if (!(std::abs(v.data[k]) <= kMaxValue))  // also catches NaN and infinities
      return std::string("DTW: sequence ") + name + " has a non-finite or huge value at frame " +
             std::to_string(k / v.dims);
  return {};
}

std::string validate(const FeatureView& a, const FeatureView& b, const DtwOptions& o) {
  if (auto e = validate_view(a, "a"); !e.empty()) return e;
  if (auto e = validate_view(b, "b"); !e.empty()) return e;
  if (a.dims != b.dims)
    return "DTW: sequences have " + std::to_string(a.dims) + " and " + std::to_string(b.dims) +
           " values per frame";
  // alpha = 1 would make every match on the normalised diagonal free, whatever the features.
  if (!(o.alpha >= 0.0 && o.alpha < 1.0)) return "DTW: alpha must lie in [0, 1)";
  if (!(o.beta >= 0.0 && std::isfinite(o.beta))) return "DTW: beta must be finite and >= 0";
  if (o.band < -1) return "DTW: band must be -1 (automatic), 0 (full) or a half-width > 0";
  return {};
}

// The first band of the automatic choice: 10% of the longer sequence, at least 64 frames and at
// most 4096 (34 s at 120 Hz; beyond that the band widens only when the path needs it).
std::int64_t initial_automatic_band(int longest) {
  const std::int64_t tenth = (std::int64_t{longest} + 9) / 10;
  return std::clamp<std::int64_t>(tenth, 64, 4096);
}

// Inputs from this many frames (about 68 s at 120 Hz) get their first band from a coarse
// alignment; shorter ones start at 10%, which costs less than the estimate would save.
constexpr int kLongInput = 8192;

// Frames of the coarse sequences that estimate the first band of long inputs.
constexpr int kCoarseFrames = 1024;

// `v` shortened to ceil(frames / factor) frames, each the mean of `factor` consecutive frames
// (the last of fewer).
std::vector<double> block_means(const FeatureView& v, int factor) {
  const int blocks = (v.frames + factor - 1) / factor;
  std::vector<double> out(static_cast<std::size_t>(blocks) * v.dims, 0.0);
  for (int k = 0; k < blocks; ++k) {
    const int first = k * factor;
    const int last = std::min(v.frames, first + factor);
    double* o = out.data() + static_cast<std::ptrdiff_t>(k) * v.dims;
    for (int f = first; f < last; ++f)
      for (int d = 0; d < v.dims; ++d) o[d] += v.frame(f)[d];
    for (int d = 0; d < v.dims; ++d) o[d] /= (last - first);
  }
  return out;
}

// The first band of the automatic choice for inputs longer than kLongInput frames: how far the
// exact alignment of the block means (kCoarseFrames per sequence at most) strays from the
// normalised diagonal, in frames of the longer input, plus a margin of four blocks and 64 frames
// for where the path runs inside a block. The coarse path only places the band: the pass over the
// band is exact and the band still widens when its path touches the edge.
std::int64_t coarse_band(const FeatureView& a, const FeatureView& b, const DtwOptions& options) {
  const int longest = std::max(a.frames, b.frames);
  const int factor = (longest + kCoarseFrames - 1) / kCoarseFrames;
  const std::vector<double> ca = block_means(a, factor);
  const std::vector<double> cb = block_means(b, factor);
  DtwOptions coarse = options;
  coarse.band = 0;
  auto r = dtw_align(feature_view(ca, a.dims), feature_view(cb, b.dims), coarse);
  if (!r) return initial_automatic_band(longest);
  // Block centres in frames of each input, and their normalised times.
  const double ua = normalised_step(a.frames);
  const double ub = normalised_step(b.frames);
  double worst = 0.0;
  for (const DtwStep& s : r->path) {
    const double u = std::min(a.frames - 1.0, (s.i + 0.5) * factor - 0.5) * ua;
    const double v = std::min(b.frames - 1.0, (s.j + 0.5) * factor - 0.5) * ub;
    worst = std::max(worst, std::abs(u - v));
  }
  const double frames = worst * (longest - 1) + 4.0 * factor + 64.0;
  return std::max<std::int64_t>(64, static_cast<std::int64_t>(std::ceil(frames)));
}

std::string too_large(const BandLayout& layout, std::size_t limit) {
  return "DTW: the band needs " + std::to_string(layout.byte_offset.back() >> 20) +
         " MiB of backpointers, more than the limit of " + std::to_string(limit >> 20) +
         " MiB; use a narrower band";
}

}  // namespace

double dtw_local_cost(const FeatureView& a, const FeatureView& b, int i, int j,
                      const DtwOptions& options) {
  return direct_local_cost(a, b, i, j, options);
}

Result<DtwResult> dtw_align(const FeatureView& a, const FeatureView& b, const DtwOptions& options) {
  if (auto e = validate(a, b, options); !e.empty()) return Error{{}, 0, e};
  const int n = a.frames;
  const int m = b.frames;
  const bool automatic = options.band == -1;
  const int longest = std::max(n, m);
  std::int64_t band = !automatic              ? options.band
                      : longest >= kLongInput ? coarse_band(a, b, options)
                                              : initial_automatic_band(longest);
  DtwResult result;
  std::unique_ptr<std::uint8_t[]> bits;  // not zeroed: every byte is written by the pass
  for (;;) {
    const BandLayout layout =
        band_layout(n, m, static_cast<int>(std::min<std::int64_t>(band, longest)));
    if (static_cast<std::uint64_t>(layout.byte_offset.back()) > options.max_backpointer_bytes) {
      if (!automatic || result.passes == 0)
        return Error{{}, 0, too_large(layout, options.max_backpointer_bytes)};
      break;  // keep the previous pass; its touched_band_edge is set
    }
    bits.reset();
    bits = std::make_unique_for_overwrite<std::uint8_t[]>(
        static_cast<std::size_t>(layout.byte_offset.back()));
    result.cost = accumulate_costs(a, b, options, layout, bits.get());
    backtrack(layout, bits.get(), n, m, result);
    result.band = layout.full ? 0 : static_cast<int>(band);
    result.cells = layout.cells;
    ++result.passes;
    if (!automatic || layout.full || !result.touched_band_edge) break;
    band *= 2;
  }
  return result;
}

}  // namespace kosei
