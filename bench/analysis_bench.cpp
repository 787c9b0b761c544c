// Whole-pipeline timings at the default size: the built-in demo pair (about 1,200 frames each at
// 120 Hz), the salsa pair (1,197 frames, performer 1 mirrored) and the three Bandai walks (30 fps,
// K = 3), the last two with one thread and with the automatic choice (AnalysisOptions::threads).
#include <benchmark/benchmark.h>

#include "bench/long_performance.h"
#include "core/analysis.h"
#include "core/bvh.h"
#include "core/demo.h"

namespace kosei::bench {
namespace {

void BM_AnalyzeDemoPair(benchmark::State& state) {
  const auto pair = generate_demo_pair();
  const std::vector<NamedMotion> inputs = {{"a", pair[0].motion}, {"b", pair[1].motion}};
  AnalysisOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = analyze(inputs, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyzeDemoPair)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The shared files `relative`, loaded once.
std::vector<NamedMotion> shared_inputs(const std::vector<std::string>& relative) {
  std::vector<NamedMotion> out;
  for (const std::string& f : relative) out.push_back({f, load_bvh(shared_data(f)).value()});
  return out;
}

// Argument: threads (0 = hardware concurrency).
void BM_AnalyzeSalsaPair(benchmark::State& state) {
  const auto inputs = shared_inputs({"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"});
  AnalysisOptions o;
  o.mirrored = {1};
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = analyze(inputs, o);
    if (!r) state.SkipWithError(r.error().what().c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyzeSalsaPair)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// Argument: threads (0 = hardware concurrency).
void BM_AnalyzeBandaiWalks(benchmark::State& state) {
  const auto inputs = shared_inputs({"bandai-styles/dataset-2_walk_normal_001.bvh",
                                     "bandai-styles/dataset-2_walk_masculine_001.bvh",
                                     "bandai-styles/dataset-2_walk_feminine_001.bvh"});
  AnalysisOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = analyze(inputs, o);
    if (!r) state.SkipWithError(r.error().what().c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyzeBandaiWalks)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(0)
    ->Arg(2)  // forced: the automatic choice is 1 thread at this size
    ->Unit(benchmark::kMillisecond);

void BM_GenerateDemoPair(benchmark::State& state) {
  for (auto _ : state) {
    auto pair = generate_demo_pair();
    benchmark::DoNotOptimize(pair);
  }
}
BENCHMARK(BM_GenerateDemoPair)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kosei::bench
