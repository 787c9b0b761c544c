// Sampling of glTF animation tracks (LINEAR, STEP, CUBICSPLINE) and the motion's time base: the
// distinct key times when they are uniform, else a 30 Hz grid.
#include <algorithm>
#include <cmath>

#include "core/formats/gltf_reader.h"
#include "core/model/timebase.h"

namespace kosei::gltf_detail {

// Value of `track` at time `t` into out[0 .. width).
void sample_track(const Track& tr, double t, double* out) {
  const size_t w = static_cast<size_t>(tr.width);
  const bool cubic = tr.interpolation == Interpolation::CubicSpline;
  auto value = [&](size_t k) { return tr.values.data() + (cubic ? 3 * k + 1 : k) * w; };
  const size_t n = tr.times.size();
  const size_t k =
      static_cast<size_t>(std::upper_bound(tr.times.begin(), tr.times.end(), t) - tr.times.begin());
  // Keys k-1 and k bracket t: times[k-1] <= t < times[k].
  if (k == 0 || k == n || tr.times[k - 1] == t || tr.interpolation == Interpolation::Step) {
    const double* v = value(k == 0 ? 0 : k - 1);
    std::copy(v, v + w, out);
  } else {
    const double t0 = tr.times[k - 1], dt = tr.times[k] - t0;
    const double s = (t - t0) / dt;
    const double* a = value(k - 1);
    const double* b = value(k);
    if (!cubic && tr.path == Path::Rotation) {
      const Quat q = quat_slerp_shortest(Quat(a[3], a[0], a[1], a[2]).normalized(),
                                         Quat(b[3], b[0], b[1], b[2]).normalized(), s);
      std::copy(q.coeffs().data(), q.coeffs().data() + 4, out);
    } else if (!cubic) {
      for (size_t c = 0; c < w; ++c) out[c] = a[c] + (b[c] - a[c]) * s;
    } else {
      const double* out_tangent = tr.values.data() + (3 * (k - 1) + 2) * w;
      const double* in_tangent = tr.values.data() + (3 * k) * w;
      const double s2 = s * s, s3 = s2 * s;
      for (size_t c = 0; c < w; ++c)
        out[c] = (2 * s3 - 3 * s2 + 1) * a[c] + (s3 - 2 * s2 + s) * dt * out_tangent[c] +
                 (-2 * s3 + 3 * s2) * b[c] + (s3 - s2) * dt * in_tangent[c];
    }
  }
  if (tr.path == Path::Rotation) {
    const double norm =
        std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    for (size_t c = 0; c < 4; ++c) out[c] /= norm;
  }
}

Result<TimeBase> time_base(const std::vector<Track>& tracks, const std::string& name) {
  std::vector<double> all;
  for (const Track& t : tracks) all.insert(all.end(), t.times.begin(), t.times.end());
  std::sort(all.begin(), all.end());
  std::vector<double> keys;
  for (double t : all)
    if (keys.empty() || t - keys.back() > 1e-6 * std::max(1.0, std::abs(t))) keys.push_back(t);
  TimeBase tb;
  if (keys.size() == 1) {
    tb.times = keys;
    return tb;
  }
  const double first = keys.front(), last = keys.back();
  const double dt = (last - first) / static_cast<double>(keys.size() - 1);
  bool uniform = true;
  for (size_t i = 0; i < keys.size() && uniform; ++i)
    uniform = std::abs(keys[i] - (first + static_cast<double>(i) * dt)) <= 0.01 * dt;
  if (uniform) {
    tb.times = std::move(keys);
    tb.frame_time = normalise_frame_time(dt);
    return tb;
  }
  const double steps = (last - first) * kFallbackFps;
  if (!(steps < kMaxFrames)) return Error{name, 0, "the animation is too long"};
  if (steps > kMaxResampledPerKey * static_cast<double>(keys.size()))
    return Error{name, 0,
                 "the animation's " + std::to_string(keys.size()) + " key times span " +
                     std::to_string(last - first) +
                     " s unevenly: too sparse to resample at 30 fps (broken key times?)"};
  const int count = static_cast<int>(std::floor(steps + 1e-9)) + 1;
  for (int f = 0; f < count; ++f) tb.times.push_back(first + f / kFallbackFps);
  return tb;
}

}  // namespace kosei::gltf_detail
