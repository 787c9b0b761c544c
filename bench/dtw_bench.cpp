// DTW timings: the paper's 10 s pair (1200 x 1200 frames at 120 Hz) and a 10 min pair (72,000
// frames; the automatic band, 7,200 frames, needs about 250 MB of backpointers).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/analysis/dtw.h"

namespace kosei {
namespace {

// `frames` frames of `dims` smooth values, time-warped by `warp` (0 = none).
std::vector<double> features(int frames, int dims, double warp) {
  std::vector<double> v(static_cast<std::size_t>(frames) * dims);
  for (int f = 0; f < frames; ++f) {
    const double u = static_cast<double>(f) / (frames - 1);
    const double w = u + warp * std::sin(3.14159265358979 * u);
    for (int d = 0; d < dims; ++d)
      v[static_cast<std::size_t>(f) * dims + d] =
          std::sin(40.0 * w * (d + 1) + d) + 0.5 * std::cos(13.0 * w + d);
  }
  return v;
}

// Arguments: frames, dims, band (0 = full, -1 = automatic).
void BM_Dtw(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const int dims = static_cast<int>(state.range(1));
  const std::vector<double> a = features(frames, dims, 0.0);
  const std::vector<double> b = features(frames, dims, 0.05);
  DtwOptions options;
  options.band = static_cast<int>(state.range(2));
  std::int64_t cells = 0;
  for (auto _ : state) {
    Result<DtwResult> r = dtw_align(feature_view(a, dims), feature_view(b, dims), options);
    if (!r.ok()) {
      state.SkipWithError(r.error().what().c_str());
      break;
    }
    cells = r->cells;
    benchmark::DoNotOptimize(r->cost);
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Dtw)
    ->ArgNames({"frames", "dims", "band"})
    ->Args({1200, 1, 0})
    ->Args({1200, 3, 0})  // one effector's velocity, as the analysis pipeline aligns
    ->Args({1200, 3, -1})
    ->Args({1200, 12, 0})  // four effectors
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Dtw)
    ->ArgNames({"frames", "dims", "band"})
    ->Args({72000, 1, -1})
    ->Args({72000, 3, -1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace kosei
