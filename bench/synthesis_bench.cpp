// Re-synthesis timings on the salsa pair (performer 1 mirrored, about 1,200 frames): the full
// blend, and Synthesiser::update() after one style ratio or one stop time changes (the editor's
// drag). Each update alternates between two values so every iteration changes one ratio.
#include <benchmark/benchmark.h>

#include "bench/long_performance.h"
#include "core/formats/bvh.h"
#include "core/synthesis/synthesis.h"

namespace kosei::bench {
namespace {

// The salsa pair analysed once per process.
const Analysis& salsa_analysis() {
  static const Analysis analysis = [] {
    std::vector<NamedMotion> in;
    for (const char* f : {"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"})
      in.push_back({f, load_bvh(shared_data(f)).value()});
    AnalysisOptions o;
    o.mirrored = {1};
    return analyse(std::move(in), o).value();
  }();
  return analysis;
}

void BM_SynthesiseSalsa(benchmark::State& state) {
  const Analysis& a = salsa_analysis();
  const BlendRatios r = uniform_ratios(ratio_shape(a).value(), 0.5, 0.5, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(synthesise(a, r));
}
BENCHMARK(BM_SynthesiseSalsa)->Unit(benchmark::kMillisecond);

// Argument: 0 = the style of the middle segment, 1 = the stop time of the middle boundary.
void BM_SynthesiserUpdateSalsa(benchmark::State& state) {
  const Analysis& a = salsa_analysis();
  const BlendRatios base = uniform_ratios(ratio_shape(a).value(), 0.5, 0.5, 0.5);
  Synthesiser s = Synthesiser::create(a, base).value();
  BlendRatios changed = base;
  std::vector<double>& aspect = state.range(0) == 0 ? changed.body.style : changed.body.stop_time;
  const size_t entry = 2 * (aspect.size() / 4);  // the middle entry's performer 0 (K = 2)
  aspect[entry] = 0.8;
  aspect[entry + 1] = 0.2;
  long long evaluated = 0;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    if (!s.update(flip ? changed : base)) state.SkipWithError("update failed");
    evaluated = s.last_work().evaluated;
  }
  state.counters["evaluated"] = static_cast<double>(evaluated);
  state.counters["of_total"] =
      static_cast<double>(s.motion().frame_count) * s.motion().joint_count();
}
BENCHMARK(BM_SynthesiserUpdateSalsa)
    ->ArgName("stop_time")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kosei::bench
