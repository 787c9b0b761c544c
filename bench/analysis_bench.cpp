// Whole-pipeline timings at the default size: the built-in demo pair (about 1,200 frames each at
// 120 Hz), the salsa pair (1,197 frames, performer 1 mirrored) and the three Bandai walks (30 fps,
// K = 3), the last two with one thread and with the automatic choice (AnalysisOptions::threads);
// and, one thread with each stage's mean milliseconds as counters (Analysis::timings), the salsa
// pair and the salsa pair slowed to 1,690 frames (bench/long_performance.h: tempo_scaled()).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "bench/long_performance.h"
#include "core/analysis/analysis.h"
#include "core/demo/demo.h"
#include "core/formats/bvh.h"

namespace kosei::bench {
namespace {

void BM_AnalyseDemoPair(benchmark::State& state) {
  const auto pair = generate_demo_pair();
  const std::vector<NamedMotion> inputs = {{"a", pair[0].motion}, {"b", pair[1].motion}};
  AnalysisOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = analyse(inputs, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyseDemoPair)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The shared files `relative`, loaded once.
std::vector<NamedMotion> shared_inputs(const std::vector<std::string>& relative) {
  std::vector<NamedMotion> out;
  for (const std::string& f : relative) out.push_back({f, load_bvh(shared_data(f)).value()});
  return out;
}

// Argument: threads (0 = hardware concurrency).
void BM_AnalyseSalsaPair(benchmark::State& state) {
  const auto inputs = shared_inputs({"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"});
  AnalysisOptions o;
  o.mirrored = {1};
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = analyse(inputs, o);
    if (!r) state.SkipWithError(r.error().what().c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyseSalsaPair)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// Analyses `inputs` (performer 1 mirrored) on one thread, reporting every stage's mean time.
void analyse_with_stage_counters(benchmark::State& state, const std::vector<NamedMotion>& inputs) {
  AnalysisOptions o;
  o.mirrored = {1};
  o.threads = 1;
  std::map<std::string, double> stage_ms;
  for (auto _ : state) {
    auto r = analyse(inputs, o);
    if (!r) {
      state.SkipWithError(r.error().what().c_str());
      return;
    }
    for (const StageTiming& t : r->timings) stage_ms[t.stage] += t.ms;
    benchmark::DoNotOptimize(r);
  }
  for (const auto& [stage, ms] : stage_ms)
    state.counters[stage + "_ms"] = benchmark::Counter(ms, benchmark::Counter::kAvgIterations);
}

void BM_AnalyseSalsaStages(benchmark::State& state) {
  analyse_with_stage_counters(
      state, shared_inputs({"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"}));
}
BENCHMARK(BM_AnalyseSalsaStages)->Unit(benchmark::kMillisecond);

// Argument: frames per performer.
void BM_AnalyseSlowSalsaStages(benchmark::State& state) {
  auto inputs = slow_salsa_pair(static_cast<int>(state.range(0)));
  if (!inputs) {
    state.SkipWithError(inputs.error().what().c_str());
    return;
  }
  analyse_with_stage_counters(state, *inputs);
}
BENCHMARK(BM_AnalyseSlowSalsaStages)->ArgName("frames")->Arg(1690)->Unit(benchmark::kMillisecond);

// Argument: threads (0 = hardware concurrency).
void BM_AnalyseBandaiWalks(benchmark::State& state) {
  const auto inputs = shared_inputs({"bandai-styles/dataset-2_walk_normal_001.bvh",
                                     "bandai-styles/dataset-2_walk_masculine_001.bvh",
                                     "bandai-styles/dataset-2_walk_feminine_001.bvh"});
  AnalysisOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto r = analyse(inputs, o);
    if (!r) state.SkipWithError(r.error().what().c_str());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyseBandaiWalks)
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
