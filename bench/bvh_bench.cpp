// BVH parsing throughput on the salsa lead (1.5 MB, 1,197 frames, 132 channels): the text
// already in memory, parsed into a Motion (parse_bvh: tokens, numbers, rotations).
#include <benchmark/benchmark.h>

#include "bench/long_performance.h"
#include "core/base/file_io.h"
#include "core/formats/bvh.h"

namespace kosei::bench {
namespace {

void BM_ParseBvhSalsa(benchmark::State& state) {
  const std::string path = shared_data("cmu-salsa/60_10_scaled.bvh");
  auto text = read_text_file(path);
  if (!text) {
    state.SkipWithError(text.error().what().c_str());
    return;
  }
  for (auto _ : state) {
    auto m = parse_bvh(*text, path);
    if (!m) state.SkipWithError(m.error().what().c_str());
    benchmark::DoNotOptimize(m);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_ParseBvhSalsa)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kosei::bench
