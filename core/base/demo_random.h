// A tiny deterministic random generator for the demo generator (splitmix64, Steele, Lea and
// Flood 2014). Standard library distributions differ between implementations; these draw only on
// integer arithmetic, additions and multiplications, so one seed gives the same numbers on every
// platform and standard library.
#pragma once

#include <cstdint>

namespace kosei {

class DemoRandom {
 public:
  explicit DemoRandom(std::uint64_t seed) : state_(seed) {}

  // Next 64 random bits.
  std::uint64_t next_u64() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // +1 or -1 with equal probability.
  double sign() { return (next_u64() >> 63) != 0 ? 1.0 : -1.0; }
  // Approximately standard normal: the centred sum of four uniforms (Irwin-Hall) scaled to unit
  // variance; bounded by +-2*sqrt(3), which suits jitter better than rare huge outliers.
  double normal() {
    const double s = uniform() + uniform() + uniform() + uniform();
    return (s - 2.0) * 1.7320508075688772;
  }

 private:
  std::uint64_t state_;
};

// Seed of an independent stream `stream` derived from `seed`, so that drawing more numbers for
// one purpose (say noise) never shifts the numbers of another (say timing jitter).
inline std::uint64_t demo_stream_seed(std::uint64_t seed, std::uint64_t stream) {
  DemoRandom r(seed ^ (stream * 0xD1B54A32D192ED03ull));
  r.next_u64();
  return r.next_u64();
}

}  // namespace kosei
