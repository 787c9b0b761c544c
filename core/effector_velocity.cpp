#include "core/effector_velocity.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/floor_alignment.h"
#include "core/gaussian_mixture.h"

namespace kosei {
namespace {

// Body-frame positions of several joints: frames x joints.size() (frame-major).
std::vector<Vec3> body_frame_positions_of(const Motion& motion, const BodyMap& map,
                                          std::span<const int> joints) {
  const std::vector<double> headings = body_headings(motion, map);
  const int waist = std::max(0, map.joint(BodyPart::Waist));
  const size_t n = joints.size();
  std::vector<Vec3> out(static_cast<size_t>(motion.frame_count) * n);
  std::vector<Transform> xf;
  for (int f = 0; f < motion.frame_count; ++f) {
    world_transforms(motion, f, xf);
    const Quat to_body = quat_axis_angle(Axis::Y, -headings[f]);
    for (size_t e = 0; e < n; ++e)
      out[f * n + e] = to_body * (xf[joints[e]].translation - xf[waist].translation);
  }
  return out;
}

bool options_valid(const VelocityOptions& o, std::string& problem) {
  if (!(o.smoothing_s >= 0.0) || !std::isfinite(o.smoothing_s))
    problem = "smoothing must be a finite number of seconds >= 0";
  else if (!(o.percentile > 0.0 && o.percentile <= 100.0))
    problem = "the normalisation percentile must lie in (0, 100]";
  else if (!(o.outlier_factor >= 1.0) || !std::isfinite(o.outlier_factor))
    problem = "the outlier factor must be finite and >= 1";
  return problem.empty();
}

// The normalisation scale of a raw summed speed: its percentile, or 1 when that is 0.
double speed_scale(const std::vector<double>& raw, const VelocityOptions& o) {
  const double p = percentile(raw, o.percentile);
  return p > 0.0 ? p : 1.0;
}

}  // namespace

double percentile(std::span<const double> values, double p) {
  if (values.empty()) return 0.0;
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Status validate_effectors(const Motion& motion, const BodyMap& map,
                          std::span<const BodyPart> effectors, const VelocityOptions& options) {
  std::string problem;
  if (!options_valid(options, problem)) return Error{"", 0, problem};
  if (effectors.empty()) return Error{"", 0, "no end effectors given"};
  const int joints = motion.joint_count();
  for (BodyPart part : effectors) {
    const int j = map.joint(part);
    if (j < 0 || j >= joints)
      return Error{"", 0,
                   std::string("the body map has no joint for '") + body_part_name(part) + "'"};
  }
  const int waist = map.joint(BodyPart::Waist);
  if (waist < 0 || waist >= joints) return Error{"", 0, "the body map has no waist"};
  if (hip_joints(motion.skeleton, map)[0] < 0)
    return Error{"", 0, "the body map has no pair of hips to measure the heading from"};
  return Ok{};
}

std::vector<Vec3> body_frame_positions(const Motion& motion, const BodyMap& map,
                                       int effector_joint) {
  const int joints[1] = {effector_joint};
  return body_frame_positions_of(motion, map, joints);
}

int repair_glitches(std::vector<Vec3>& track, double factor) {
  const int n = static_cast<int>(track.size());
  if (n < 3 || !(factor > 0.0)) return 0;
  std::vector<double> steps(n - 1);
  for (int f = 1; f < n; ++f) steps[f - 1] = (track[f] - track[f - 1]).norm();
  const double limit = factor * percentile(steps, 95.0);
  if (!(limit > 0.0)) return 0;
  std::vector<bool> bad(n, false);
  for (int f = 1; f < n; ++f)
    if (steps[f - 1] > limit) bad[f - 1] = bad[f] = true;
  int repaired = 0, last_good = -1;
  for (int f = 0; f <= n; ++f) {
    if (f < n && bad[f]) continue;
    // Frames (last_good, f) are glitched: interpolate between the good frames around them.
    for (int g = last_good + 1; g < f; ++g) {
      ++repaired;
      if (last_good < 0 && f >= n) return 0;  // nothing good to repair from
      if (last_good < 0) {
        track[g] = track[f];
      } else if (f >= n) {
        track[g] = track[last_good];
      } else {
        const double w = static_cast<double>(g - last_good) / (f - last_good);
        track[g] = (1.0 - w) * track[last_good] + w * track[f];
      }
    }
    last_good = f;
  }
  return repaired;
}

std::vector<Vec3> differentiate_positions(std::span<const Vec3> positions, double frame_time,
                                          double smoothing_s) {
  const size_t n = positions.size();
  std::vector<Vec3> smooth(n);
  std::vector<double> coord(n);
  for (int c = 0; c < 3; ++c) {
    for (size_t f = 0; f < n; ++f) coord[f] = positions[f][c];
    const std::vector<double> s = smooth_gaussian(coord, smoothing_s / frame_time);
    for (size_t f = 0; f < n; ++f) smooth[f][c] = s[f];
  }
  std::vector<Vec3> v(n, Vec3::Zero());
  if (n < 2) return v;
  v[0] = (smooth[1] - smooth[0]) / frame_time;
  v[n - 1] = (smooth[n - 1] - smooth[n - 2]) / frame_time;
  for (size_t f = 1; f + 1 < n; ++f) v[f] = (smooth[f + 1] - smooth[f - 1]) / (2.0 * frame_time);
  return v;
}

EffectorTrack effector_track(const Motion& motion, const BodyMap& map, int joint,
                             const VelocityOptions& options) {
  EffectorTrack t;
  t.joint = joint;
  t.positions = body_frame_positions(motion, map, joint);
  t.velocities = differentiate_positions(t.positions, motion.frame_time, options.smoothing_s);
  return t;
}

EffectorVelocities effector_velocities(const Motion& motion, const BodyMap& map,
                                       std::span<const BodyPart> effectors,
                                       const VelocityOptions& options) {
  EffectorVelocities out;
  if (!validate_effectors(motion, map, effectors, options)) return out;
  const int frames = motion.frame_count, n = static_cast<int>(effectors.size());
  std::vector<int> joints;
  for (BodyPart part : effectors) joints.push_back(map.joint(part));
  const std::vector<Vec3> all = body_frame_positions_of(motion, map, joints);

  out.frames = frames;
  out.effectors = n;
  out.parts.assign(effectors.begin(), effectors.end());
  out.velocities.resize(all.size());
  std::vector<Vec3> track(frames);
  for (int e = 0; e < n; ++e) {
    for (int f = 0; f < frames; ++f) track[f] = all[static_cast<size_t>(f) * n + e];
    out.repaired_frames += repair_glitches(track, options.glitch_factor);
    const std::vector<Vec3> v =
        differentiate_positions(track, motion.frame_time, options.smoothing_s);
    for (int f = 0; f < frames; ++f) out.velocities[static_cast<size_t>(f) * n + e] = v[f];
  }

  std::vector<double> raw(frames, 0.0);
  for (int f = 0; f < frames; ++f)
    for (int e = 0; e < n; ++e) raw[f] += out.velocities[static_cast<size_t>(f) * n + e].norm();
  out.scale = speed_scale(raw, options);

  out.features.resize(static_cast<size_t>(frames) * n * 3);
  out.speed.resize(frames);
  for (int f = 0; f < frames; ++f) {
    const double s = raw[f] / out.scale;
    double gain = 1.0 / out.scale;
    if (s > options.outlier_factor) {
      gain *= options.outlier_factor / s;
      ++out.clamped_frames;
    }
    out.speed[f] = std::min(s, options.outlier_factor);
    for (int e = 0; e < n; ++e) {
      const Vec3 v = out.velocities[static_cast<size_t>(f) * n + e] * gain;
      for (int c = 0; c < 3; ++c) out.features[(static_cast<size_t>(f) * n + e) * 3 + c] = v[c];
    }
  }
  return out;
}

std::vector<double> subset_speed(const EffectorVelocities& v, std::span<const int> subset,
                                 const VelocityOptions& options) {
  std::vector<double> raw(static_cast<size_t>(v.frames), 0.0);
  for (int f = 0; f < v.frames; ++f)
    for (int e : subset) raw[f] += v.velocities[static_cast<size_t>(f) * v.effectors + e].norm();
  const double scale = speed_scale(raw, options);
  for (double& s : raw) s = std::min(s / scale, options.outlier_factor);
  return raw;
}

std::vector<double> effector_features(const Motion& motion, const BodyMap& map,
                                      std::span<const BodyPart> effectors,
                                      const VelocityOptions& options) {
  return effector_velocities(motion, map, effectors, options).features;
}

std::vector<double> normalised_effector_speed(const Motion& motion, const BodyMap& map,
                                              std::span<const BodyPart> effectors,
                                              const VelocityOptions& options) {
  return effector_velocities(motion, map, effectors, options).speed;
}

}  // namespace kosei
