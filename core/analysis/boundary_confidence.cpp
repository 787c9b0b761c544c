#include "core/analysis/boundary_confidence.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/time_warp.h"
#include "core/base/demo_random.h"
#include "core/base/unit_rms.h"

namespace kosei {
namespace {

// A stretch [first, first + length) of the curve, and the boundaries scored in it.
struct Chunk {
  int first = 0;
  int length = 0;
  std::vector<int> scored;  // indices into the boundaries
};

// One chunk for a curve up to chunk_s long, else chunks of chunk_s overlapping by a quarter,
// every interior boundary scored in the chunk whose middle is nearest.
std::vector<Chunk> plan_chunks(int length, const SegmentBoundaries& b, double chunk_samples) {
  const int size = std::max(64, static_cast<int>(chunk_samples));
  std::vector<Chunk> chunks;
  if (length <= size) {
    chunks.push_back({0, length, {}});
  } else {
    const int step = size - size / 4;
    for (int first = 0;; first += step) {
      const int start = std::min(first, length - size);
      chunks.push_back({start, size, {}});
      if (start + size >= length) break;
    }
  }
  for (int i = 1; i + 1 < static_cast<int>(b.position.size()); ++i) {
    size_t best = 0;
    double nearest = 1e300;
    for (size_t c = 0; c < chunks.size(); ++c) {
      const double d = std::abs(b.position[i] - (chunks[c].first + 0.5 * chunks[c].length));
      if (d < nearest) nearest = d, best = c;
    }
    chunks[best].scored.push_back(i);
  }
  return chunks;
}

// x at fractional sample u (linear, clamped to the ends).
double sample_at(const std::vector<double>& x, double u) {
  const double last = static_cast<double>(x.size() - 1);
  const double v = std::clamp(u, 0.0, last);
  const size_t i = static_cast<size_t>(std::floor(v));
  const size_t j = std::min(i + 1, x.size() - 1);
  return x[i] + (v - static_cast<double>(i)) * (x[j] - x[i]);
}

// Smoothly varying noise of unit RMS, `length` samples, correlated over `correlation` samples:
// white noise on a grid of spacing h = max(1, correlation / 4) samples, smoothed by a Gaussian
// of correlation / h grid steps and read between the grid points linearly, then rescaled. At
// h = 1 that is white noise smoothed at every sample; a coarser grid gives the same kind of
// curve at a cost that does not grow with the correlation (the timing offsets, correlated over
// 0.5 s, took 481 kernel taps per sample at 120 Hz: a sixth of the salsa pair's analysis).
std::vector<double> smooth_noise(DemoRandom& rng, int length, double correlation) {
  const double h = std::max(1.0, correlation / 4.0);
  const int grid = static_cast<int>(std::ceil(std::max(0, length - 1) / h)) + 1;
  std::vector<double> g(static_cast<size_t>(grid));
  for (double& v : g) v = rng.normal();
  g = smooth_gaussian(g, correlation / h);
  std::vector<double> n(static_cast<size_t>(std::max(0, length)));
  for (int t = 0; t < length; ++t) n[t] = sample_at(g, t / h);
  scale_to_unit_rms(n);
  return n;
}

// One perturbed copy of a chunk's curve and the warp it was replayed through, sampled at `rate`
// samples per second (frame_time 1 / rate of the warp).
struct Perturbed {
  std::vector<double> curve;
  TimeWarp warp;
};

// The reweighted sum of the chunk's contributions, each performer's read a smooth timing offset
// away (unit noise times timing_jitter_s), times the smooth multiplicative noise.
std::vector<double> perturbed_sum(const std::vector<std::vector<double>>& contributions,
                                  const Chunk& chunk, const ConfidenceOptions& o, double fps,
                                  DemoRandom& rng) {
  const size_t k_count = contributions.size();
  std::vector<double> w(k_count);
  double mean = 0.0;
  for (double& v : w)
    mean += (v = std::exp(o.weight_spread * rng.normal())) / static_cast<double>(k_count);
  std::vector<double> x(static_cast<size_t>(chunk.length), 0.0);
  std::vector<double> own(static_cast<size_t>(chunk.length));
  for (size_t k = 0; k < k_count; ++k) {
    const std::vector<double> d = smooth_noise(rng, chunk.length, o.jitter_correlation_s * fps);
    std::copy_n(contributions[k].begin() + chunk.first, chunk.length, own.begin());
    for (int t = 0; t < chunk.length; ++t)
      x[t] += w[k] / mean * sample_at(own, t + o.timing_jitter_s * fps * d[t]);
  }
  const std::vector<double> n = smooth_noise(rng, chunk.length, o.noise_correlation_s * fps);
  for (int t = 0; t < chunk.length; ++t) x[t] *= std::exp(o.noise * n[t]);
  return x;
}

Perturbed perturb(const std::vector<std::vector<double>>& contributions, const Chunk& chunk,
                  const ConfidenceOptions& o, double fps, double rate, std::uint64_t seed) {
  DemoRandom rng(seed);
  const std::vector<double> x = perturbed_sum(contributions, chunk, o, fps, rng);
  SmoothWarpOptions wo;
  wo.min_rate = 1.0 - o.warp_rate;
  wo.max_rate = 1.0 + o.warp_rate;
  wo.max_offset = o.warp_offset_s;
  wo.max_period = 4.0;
  Perturbed p;
  p.warp = smooth_time_warp((chunk.length - 1) / fps, 1.0 / rate, rng.next_u64(), wo);
  const int frames = p.warp.frame_count();
  p.curve.resize(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
    const double speed_up =
        b > a ? (p.warp.source[b] - p.warp.source[a]) * rate / static_cast<double>(b - a) : 1.0;
    p.curve[f] = sample_at(x, p.warp.source[f] * fps) * speed_up;
  }
  return p;
}

// The original mixture's components in a chunk, moved to the perturbed copy's time and samples.
GaussianMixture chunk_start(const GaussianMixture& m, const Chunk& chunk, const TimeWarp& warp,
                            double fps, double rate) {
  GaussianMixture s;
  s.length = warp.frame_count();
  for (GaussianComponent c : m.components) {
    const double local = c.centre - chunk.first;
    if (local < -3.0 * c.sigma || local > chunk.length + 3.0 * c.sigma) continue;
    c.centre = warp.copy_time(local / fps) * rate;
    c.sigma *= rate / fps;
    s.components.push_back(c);
  }
  return s;
}

// The mixture options for a curve sampled at `rate` instead of `fps` samples per second.
MixtureOptions resampled_options(const MixtureOptions& m, double fps, double rate,
                                 double tolerance) {
  MixtureOptions out = m;
  const double scale = rate / fps;
  out.sigma_min = std::max(0.5, m.sigma_min * scale);
  out.sigma_max = m.sigma_max > 0.0 ? std::max(out.sigma_min, m.sigma_max * scale) : 0.0;
  out.init_smoothing = m.init_smoothing * scale;
  out.tolerance = std::max(m.tolerance, tolerance);
  return out;
}

}  // namespace

std::vector<double> boundary_confidences(const std::vector<std::vector<double>>& contributions,
                                         const GaussianMixture& mixture,
                                         const SegmentBoundaries& boundaries,
                                         const MixtureOptions& mixture_options,
                                         const MixtureSegmentOptions& segment_options,
                                         const ConfidenceOptions& o, double fps) {
  std::vector<double> out(boundaries.position.size(), 1.0);
  const int length = contributions.empty() ? 0 : static_cast<int>(contributions[0].size());
  if (o.perturbations <= 0 || out.size() <= 2 || length < 2 || !(fps > 0.0)) return out;
  const double tolerance = o.tolerance_s * fps;
  // Perturbed copies are fitted at no more than max_rate samples per second (every step-th
  // sample's time), which halves the cost at 120 Hz and moves no boundary by more than a sample.
  const double step = std::max(1.0, std::floor(fps / o.max_rate));
  const double rate = fps / step;
  const MixtureOptions refit_options =
      resampled_options(mixture_options, fps, rate, o.em_tolerance);
  std::vector<int> hits(out.size(), 0);
  const std::vector<Chunk> chunks = plan_chunks(length, boundaries, o.chunk_s * fps);
  for (size_t c = 0; c < chunks.size(); ++c) {
    const Chunk& chunk = chunks[c];
    if (chunk.scored.empty()) continue;
    for (int m = 0; m < o.perturbations; ++m) {
      const std::uint64_t seed = demo_stream_seed(o.seed, c * 1000003u + static_cast<unsigned>(m));
      const Perturbed p = perturb(contributions, chunk, o, fps, rate, seed);
      auto fit = refit_gaussian_mixture(p.curve, chunk_start(mixture, chunk, p.warp, fps, rate),
                                        refit_options);
      if (!fit) continue;  // a perturbation that cannot be fitted supports nothing
      const SegmentBoundaries cut = segment_by_mixture(*fit, segment_options);
      std::vector<double> back;
      for (size_t b = 1; b + 1 < cut.position.size(); ++b)
        back.push_back(chunk.first + p.warp.source_time(cut.position[b] / rate) * fps);
      for (int i : chunk.scored) {
        const double at = boundaries.position[i];
        const bool found = std::any_of(back.begin(), back.end(),
                                       [&](double x) { return std::abs(x - at) <= tolerance; });
        hits[i] += found ? 1 : 0;
      }
    }
  }
  for (size_t i = 1; i + 1 < out.size(); ++i)
    out[i] = static_cast<double>(hits[i]) / o.perturbations;
  return out;
}

}  // namespace kosei
