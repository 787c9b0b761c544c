// The blending formulas: rotations blended by weight (two performers along one arc, more by a
// Karcher mean) and the blended boundary frames.
#include "core/synthesis/synthesis.h"

#include <algorithm>
#include <cmath>

namespace kosei {
namespace {

// --- Blending helpers ---

// The index of the largest weight (the first of equals).
size_t heaviest(std::span<const double> w) {
  size_t base = 0;
  for (size_t k = 1; k < w.size(); ++k)
    if (w[k] > w[base]) base = k;
  return base;
}

// True when w[k] is 1 and every other weight 0.
bool only(std::span<const double> w, size_t k) {
  for (size_t i = 0; i < w.size(); ++i)
    if (w[i] != (i == k ? 1.0 : 0.0)) return false;
  return true;
}

// The rotation vector of q without choosing the shorter arc: angles up to 2 pi when w < 0, so
// that a sign-continuous sequence of q gives a continuous sequence of vectors. Falls back to
// quat_log() at the singular point q = -1 (a full turn about an undefined axis).
Vec3 log_unflipped(const Quat& q) {
  const double vn = q.vec().norm();
  if (vn < 1e-12) return quat_log(q);
  return q.vec() * (2.0 * std::atan2(vn, q.w()) / vn);
}

// r^x along r's own arc (no flip): (cos(x h), sin(x h) axis) for r = (cos h, sin h axis),
// h in [0, pi]; quat_exp(x * log_unflipped(r)) with one sine and one cosine.
Quat power_along(const Quat& r, double x) {
  const double vn = r.vec().norm();
  if (vn < 1e-12) {
    if (r.w() > 0.0) return Quat(1.0, x * r.x(), x * r.y(), x * r.z());  // exact to rounding
    return quat_exp(x * quat_log(r));
  }
  const double h = x * std::atan2(vn, r.w());
  const double s = std::sin(h) / vn;
  return Quat(std::cos(h), r.x() * s, r.y() * s, r.z() * s);
}

// The weighted Karcher mean for K > 2 from the base m (see blend_rotations()).
template <typename Log>
Quat karcher_mean(Quat m, std::span<const Quat> q, std::span<const double> w, Log log) {
  for (int step = 0; step < 32; ++step) {
    Vec3 v = Vec3::Zero();
    for (size_t k = 0; k < q.size(); ++k)
      if (w[k] != 0.0) v += w[k] * log(m.conjugate() * q[k]);
    if (v.norm() < 1e-13) break;
    m = (m * quat_exp(v)).normalized();
  }
  return m;
}
}  // namespace

// --- Blending formulas ---

Quat blend_rotations(std::span<const Quat> q, std::span<const double> w) {
  const size_t base = heaviest(w);
  if (only(w, base)) return q[base];
  if (q.size() == 2) {
    const size_t other = 1 - base;
    const Quat r = quat_same_hemisphere(q[base].conjugate() * q[other], Quat::Identity());
    return (q[base] * power_along(r, w[other])).normalized();
  }
  return karcher_mean(q[base], q, w, [](const Quat& r) { return quat_log(r); });
}

Quat blend_rotations_tracked(std::span<const Quat> q, std::span<const double> w,
                             std::span<Quat> previous) {
  for (size_t k = 0; k < q.size(); ++k) previous[k] = quat_same_hemisphere(q[k], previous[k]);
  const size_t base = heaviest(w);
  if (only(w, base)) return q[base];
  const Quat& m = previous[base];
  if (q.size() == 2) {
    const size_t other = 1 - base;
    return (m * power_along(m.conjugate() * previous[other], w[other])).normalized();
  }
  return karcher_mean(m, previous, w, log_unflipped);
}

std::vector<double> minimum_segment_lengths(std::span<const int> frames, int performers) {
  const int segments = static_cast<int>(frames.size()) / performers - 1;
  std::vector<double> out(std::max(segments, 0), 1.0);
  for (int s = 0; s < segments; ++s)
    for (int k = 0; k < performers; ++k)
      if (frames[static_cast<size_t>(s + 1) * performers + k] ==
          frames[static_cast<size_t>(s) * performers + k])
        out[s] = 0.0;
  return out;
}

std::vector<double> blend_boundary_frames(std::span<const int> frames,
                                          std::span<const double> weights, int performers,
                                          double last) {
  const int n = static_cast<int>(frames.size()) / performers;
  const std::vector<double> minimum = minimum_segment_lengths(frames, performers);
  std::vector<double> e(n, 0.0);
  for (int b = 1; b + 1 < n; ++b)
    for (int k = 0; k < performers; ++k) {
      const size_t i = static_cast<size_t>(b) * performers + k;
      e[b] += weights[i] * frames[i];
    }
  e[n - 1] = last;
  for (int b = 1; b + 1 < n; ++b) e[b] = std::max(e[b], e[b - 1] + minimum[b - 1]);
  for (int b = n - 2; b >= 1; --b) e[b] = std::min(e[b], e[b + 1] - minimum[b]);
  return e;
}

double blended_last_frame(std::span<const int> frames, std::span<const double> weights,
                          int performers, int least) {
  const size_t first = frames.size() - static_cast<size_t>(performers);
  double x = 0.0;
  for (int k = 0; k < performers; ++k) x += weights[first + k] * frames[first + k];
  return std::max(x, static_cast<double>(least));
}

int blend_frame_count(double last) {
  return static_cast<int>(std::floor(last + 1e-9)) + 1;
}

}  // namespace kosei
