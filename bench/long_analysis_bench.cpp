// Whole-pipeline timings at scale: the salsa pair lengthened to 10 minutes at 120 Hz (72,000
// frames each, bench/long_performance.h), performer 1 mirrored, as the CLI would analyse it.
// Counters: each stage's milliseconds, the DTW band, whether the path touched its edge, and the
// process's peak resident set during analyse() (the inputs, moved into analyse(), included).
#include <benchmark/benchmark.h>

#include <utility>

#include "bench/long_performance.h"

namespace kosei::bench {
namespace {

// Arguments: frames per performer, threads (0 = hardware concurrency).
void BM_AnalyseLongSalsaPair(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  AnalysisOptions options;
  options.mirrored = {1};
  options.threads = static_cast<int>(state.range(1));
  double peak = 0.0;
  Analysis last;
  for (auto _ : state) {
    state.PauseTiming();
    auto inputs = long_salsa_pair(frames);
    if (!inputs) {
      state.SkipWithError(inputs.error().what().c_str());
      break;
    }
    reset_peak_rss();
    state.ResumeTiming();
    auto r = analyse(std::move(inputs.value()), options);
    state.PauseTiming();
    if (!r) {
      state.SkipWithError(r.error().what().c_str());
      break;
    }
    peak = std::max(peak, peak_rss_mib());
    last = std::move(r.value());
    state.ResumeTiming();
  }
  if (last.performers.empty()) return;
  for (const StageTiming& t : last.timings) state.counters[t.stage + "_ms"] = t.ms;
  state.counters["peak_rss_mb"] = peak;
  state.counters["band"] = last.alignments[1].band;
  state.counters["touched_edge"] = last.alignments[1].touched_band_edge ? 1 : 0;
  state.counters["segments"] = last.body.boundaries.segment_count();
}
BENCHMARK(BM_AnalyseLongSalsaPair)
    ->ArgNames({"frames", "threads"})
    ->Args({72000, 1})
    ->Args({72000, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kosei::bench
