// Whole-pipeline timings on the built-in demo pair (about 1,200 frames each at 120 Hz).
#include <benchmark/benchmark.h>

#include "core/analysis.h"
#include "core/demo.h"

namespace kosei {
namespace {

void BM_AnalyzeDemoPair(benchmark::State& state) {
  const auto pair = generate_demo_pair();
  const std::vector<NamedMotion> inputs = {{"a", pair[0].motion}, {"b", pair[1].motion}};
  for (auto _ : state) {
    auto r = analyze(inputs);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AnalyzeDemoPair)->Unit(benchmark::kMillisecond);

void BM_GenerateDemoPair(benchmark::State& state) {
  for (auto _ : state) {
    auto pair = generate_demo_pair();
    benchmark::DoNotOptimize(pair);
  }
}
BENCHMARK(BM_GenerateDemoPair)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kosei
