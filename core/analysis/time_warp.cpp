#include "core/analysis/time_warp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/demo_random.h"
#include "core/model/timebase.h"

namespace kosei {
namespace {

// Linear interpolation in the sorted table (xs, ys) at x, extrapolated with the end slopes.
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const size_t n = xs.size();
  if (n == 0) return x;
  if (n == 1) return ys[0] + (x - xs[0]);
  size_t hi = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
  hi = std::clamp<size_t>(hi, 1, n - 1);
  const size_t lo = hi - 1;
  const double u = (x - xs[lo]) / (xs[hi] - xs[lo]);
  return ys[lo] + u * (ys[hi] - ys[lo]);
}

std::vector<double> copy_times(const TimeWarp& w) {
  std::vector<double> s(w.source.size());
  for (size_t f = 0; f < s.size(); ++f) s[f] = static_cast<double>(f) * w.frame_time;
  return s;
}

// d(s) = sum_m A_m (sin(2 pi s / P_m + phi_m) - sin(phi_m)): zero at s = 0.
struct Wander {
  double amplitude[4] = {};
  double omega[4] = {};
  double phase[4] = {};
  double value(double s) const {
    double d = 0.0;
    for (int m = 0; m < 4; ++m)
      d += amplitude[m] * (std::sin(omega[m] * s + phase[m]) - std::sin(phase[m]));
    return d;
  }
  double slope(double s) const {
    double d = 0.0;
    for (int m = 0; m < 4; ++m) d += amplitude[m] * omega[m] * std::cos(omega[m] * s + phase[m]);
    return d;
  }
};

Wander random_wander(std::uint64_t seed, const SmoothWarpOptions& o) {
  DemoRandom rng(seed);
  Wander w;
  for (int m = 0; m < 4; ++m) {
    w.amplitude[m] = rng.uniform(0.5, 1.0);
    w.omega[m] = 2.0 * std::numbers::pi / rng.uniform(o.min_period, o.max_period);
    w.phase[m] = rng.uniform(0.0, 2.0 * std::numbers::pi);
  }
  return w;
}

// The largest scale c with |c d| <= max_offset and min_rate <= 1 + c d' <= max_rate on a grid of
// half frames over [0, span].
double wander_scale(const Wander& w, double span, double frame_time, const SmoothWarpOptions& o) {
  double offset = 0.0, up = 0.0, down = 0.0;
  for (double s = 0.0; s <= span; s += 0.5 * frame_time) {
    offset = std::max(offset, std::abs(w.value(s)));
    up = std::max(up, w.slope(s));
    down = std::max(down, -w.slope(s));
  }
  double c = offset > 0.0 ? o.max_offset / offset : 0.0;
  if (up > 0.0) c = std::min(c, (o.max_rate - 1.0) / up);
  if (down > 0.0) c = std::min(c, (1.0 - o.min_rate) / down);
  return c;
}

}  // namespace

double TimeWarp::source_time(double s) const {
  return interpolate(copy_times(*this), source, s);
}

double TimeWarp::copy_time(double t) const {
  return interpolate(source, copy_times(*this), t);
}

TimeWarp smooth_time_warp(double duration, double frame_time, std::uint64_t seed,
                          const SmoothWarpOptions& options) {
  const Wander wander = random_wander(seed, options);
  // The copy lasts at most duration / min_rate; check the bounds over all of it.
  const double span = duration / options.min_rate + frame_time;
  const double c = wander_scale(wander, span, frame_time, options);
  TimeWarp warp;
  warp.frame_time = frame_time;
  for (int f = 0;; ++f) {
    const double s = f * frame_time;
    const double t = s + c * wander.value(s);
    if (t > duration + 1e-9 * frame_time || s > span) break;
    warp.source.push_back(std::min(t, duration));
  }
  return warp;
}

TimeWarp slow_down_warp(double duration, double frame_time, double factor) {
  TimeWarp warp;
  warp.frame_time = frame_time;
  const int frames = static_cast<int>(std::floor(duration * factor / frame_time + 1e-9)) + 1;
  for (int f = 0; f < frames; ++f)
    warp.source.push_back(std::min(duration, f * frame_time / factor));
  return warp;
}

Motion apply_time_warp(const Motion& motion, const TimeWarp& warp) {
  Motion out;
  out.skeleton = motion.skeleton;
  out.frame_time = warp.frame_time;
  out.resize(warp.frame_count(), !motion.translations.empty());
  std::vector<Quat> pose;
  std::vector<Vec3> translations;
  for (int f = 0; f < warp.frame_count(); ++f) {
    Vec3 root;
    sample_pose(motion, warp.source[f], pose, root, &translations);
    std::copy(pose.begin(), pose.end(), out.pose(f).begin());
    out.root_positions[f] = root;
    if (!motion.translations.empty())
      std::copy(translations.begin(), translations.end(),
                out.translations.begin() + static_cast<std::ptrdiff_t>(f) * out.joint_count());
  }
  return out;
}

}  // namespace kosei
