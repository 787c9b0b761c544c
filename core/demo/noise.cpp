#include "core/demo/noise.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/demo_random.h"
#include "core/base/unit_rms.h"

namespace kosei {
namespace {

constexpr double kSmoothing = 0.35;  // one-pole low-pass coefficient per frame
constexpr int kWarmUp = 64;          // frames run through the filter before the first one kept

// One channel of low-passed white noise with unit RMS.
std::vector<double> noise_channel(DemoRandom& rng, int frames) {
  std::vector<double> out(frames);
  double y1 = 0.0, y2 = 0.0;
  for (int f = -kWarmUp; f < frames; ++f) {
    y1 += kSmoothing * (rng.normal() - y1);
    y2 += kSmoothing * (y1 - y2);
    if (f >= 0) out[f] = y2;
  }
  scale_to_unit_rms(out);
  return out;
}

// For every joint, the largest rest distance to any of its descendants or End Sites (at least
// 5 cm), which is how far a rotation of that joint moves the body.
std::vector<double> joint_reach(const Skeleton& s) {
  const int n = s.joint_count();
  std::vector<Vec3> rest(n);
  for (int j = 0; j < n; ++j)
    rest[j] = j == 0 ? Vec3::Zero() : Vec3(rest[s.parents[j]] + s.offsets[j]);
  std::vector<double> reach(n, 0.05);
  for (int j = 0; j < n; ++j) {
    const Vec3 tip = s.end_sites[j] ? Vec3(rest[j] + *s.end_sites[j]) : rest[j];
    for (int a = j; a >= 0; a = s.parents[a]) {
      reach[a] = std::max({reach[a], (rest[j] - rest[a]).norm(), (tip - rest[a]).norm()});
    }
  }
  return reach;
}

// Noise channels: three rotation channels per joint, then three for the root position.
struct NoiseField {
  std::vector<std::vector<double>> channels;
  std::vector<double> reach;
};

NoiseField make_field(const Motion& m, std::uint64_t seed) {
  DemoRandom rng(seed);
  NoiseField field;
  field.reach = joint_reach(m.skeleton);
  for (int c = 0; c < 3 * m.joint_count() + 3; ++c)
    field.channels.push_back(noise_channel(rng, m.frame_count));
  return field;
}

// The motion with the noise field applied at `scale` metres of displacement per unit.
Motion apply_field(const Motion& clean, const NoiseField& field, double scale) {
  Motion m = clean;
  const int n = m.joint_count();
  for (int f = 0; f < m.frame_count; ++f) {
    for (int j = 0; j < n; ++j) {
      const auto& ch = field.channels;
      const Vec3 r(ch[3 * j][f], ch[3 * j + 1][f], ch[3 * j + 2][f]);
      m.rotation(f, j) = (m.rotation(f, j) * quat_exp(r * (scale / field.reach[j]))).normalized();
    }
    const auto& ch = field.channels;
    m.root_positions[f] += Vec3(ch[3 * n][f], ch[3 * n + 1][f], ch[3 * n + 2][f]) * scale;
  }
  return m;
}

}  // namespace

double rms_joint_distance(const Motion& a, const Motion& b) {
  double sum_sq = 0.0;
  long count = 0;
  for (int f = 0; f < a.frame_count; ++f) {
    const auto pa = world_positions(a, f);
    const auto pb = world_positions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) sum_sq += (pa[j] - pb[j]).squaredNorm();
    count += static_cast<long>(pa.size());
  }
  return count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0;
}

void add_demo_noise(Motion& motion, double noise_mm, std::uint64_t seed) {
  if (!(noise_mm > 0.0) || motion.frame_count == 0) return;
  const NoiseField field = make_field(motion, seed);
  // The displacement is linear in the (small) noise: measure it at 1 mm per unit and rescale.
  constexpr double kProbe = 0.001;
  const double probe_rms = rms_joint_distance(motion, apply_field(motion, field, kProbe));
  const double scale = probe_rms > 0.0 ? kProbe * (0.001 * noise_mm) / probe_rms : 0.0;
  motion = apply_field(motion, field, scale);
}

}  // namespace kosei
