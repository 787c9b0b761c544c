// Gaussian mixture timings: EM on a 1500-sample speed curve (about 12 movements, jitter, floor).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/analysis/gaussian_mixture.h"
#include "core/analysis/segmentation.h"

namespace kosei {
namespace {

std::vector<double> speed_curve(int length) {
  std::vector<double> x(length, 0.05);
  for (int k = 0; k < 12; ++k) {
    const double c = 60.0 + k * 118.0 + 15.0 * std::sin(k);
    const double s = 15.0 + 8.0 * std::sin(3.0 * k);
    const double a = 1.0 + 0.5 * std::cos(2.0 * k);
    for (int t = 0; t < length; ++t) x[t] += a * std::exp(-0.5 * std::pow((t - c) / s, 2));
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> jitter(0.0, 0.04);
  for (double& v : x) v = std::max(0.0, v + jitter(rng));
  return x;
}

// Argument: number of components (0 = automatic).
void BM_GaussianMixture(benchmark::State& state) {
  const std::vector<double> x = speed_curve(1500);
  MixtureOptions options;
  options.components = static_cast<int>(state.range(0));
  int k = 0;
  int iterations = 0;
  for (auto _ : state) {
    Result<GaussianMixture> m = fit_gaussian_mixture(x, options);
    if (!m.ok()) {
      state.SkipWithError(m.error().what().c_str());
      break;
    }
    k = static_cast<int>(m->components.size());
    iterations = m->iterations;
    benchmark::DoNotOptimize(m->log_likelihood);
  }
  state.counters["K"] = k;
  state.counters["em_steps"] = iterations;
}
BENCHMARK(BM_GaussianMixture)->ArgName("K")->Arg(0)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_SegmentByMixture(benchmark::State& state) {
  const std::vector<double> x = speed_curve(1500);
  const GaussianMixture m = fit_gaussian_mixture(x).value();
  for (auto _ : state) benchmark::DoNotOptimize(segment_by_mixture(m).index.data());
}
BENCHMARK(BM_SegmentByMixture)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kosei
