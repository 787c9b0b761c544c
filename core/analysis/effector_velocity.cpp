#include "core/analysis/effector_velocity.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/analysis/gaussian_mixture.h"
#include "core/base/quantile.h"
#include "core/prepare/floor_alignment.h"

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

// body_frame_positions_of() split into one track per joint.
std::vector<std::vector<Vec3>> body_frame_tracks(const Motion& motion, const BodyMap& map,
                                                 std::span<const int> joints) {
  const std::vector<Vec3> all = body_frame_positions_of(motion, map, joints);
  const size_t n = joints.size();
  std::vector<std::vector<Vec3>> out(n, std::vector<Vec3>(motion.frame_count));
  for (size_t f = 0; f < static_cast<size_t>(motion.frame_count); ++f)
    for (size_t e = 0; e < n; ++e) out[e][f] = all[f * n + e];
  return out;
}

// The joints whose tracks glitch_scale() pools: the map's hands and feet (those it has), so that
// the repair of one effector does not depend on which others are asked for (subset_speed());
// `fallback` when the map has none of them.
std::vector<int> scale_joints(const Motion& motion, const BodyMap& map,
                              std::span<const int> fallback) {
  std::vector<int> out;
  for (BodyPart part :
       {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const int j = map.joint(part);
    if (j >= 0 && j < motion.joint_count()) out.push_back(j);
  }
  if (out.empty()) out.assign(fallback.begin(), fallback.end());
  return out;
}

// The tracks of `wanted` among `tracks` (of the joints `joints`, which hold every wanted one).
std::vector<std::vector<Vec3>> pooled_tracks(const std::vector<std::vector<Vec3>>& tracks,
                                             std::span<const int> joints,
                                             std::span<const int> wanted) {
  std::vector<std::vector<Vec3>> out;
  for (int j : wanted)
    out.push_back(
        tracks[static_cast<size_t>(std::find(joints.begin(), joints.end(), j) - joints.begin())]);
  return out;
}

// The union of `intervals`: sorted, overlapping or adjacent intervals merged.
std::vector<FrameInterval> merge_intervals(std::vector<FrameInterval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const FrameInterval& a, const FrameInterval& b) { return a.first < b.first; });
  std::vector<FrameInterval> out;
  for (const FrameInterval& i : intervals) {
    if (!out.empty() && i.first <= out.back().last + 1)
      out.back().last = std::max(out.back().last, i.last);
    else
      out.push_back(i);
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
  else if (!(o.glitch_factor >= 0.0) || !std::isfinite(o.glitch_factor))
    problem = "the glitch factor must be finite and >= 0 (0: no repair)";
  return problem.empty();
}

// The normalisation scale of a raw summed speed: its percentile, or 1 when that is 0.
double speed_scale(const std::vector<double>& raw, const VelocityOptions& o) {
  const double p = quantile(raw, o.percentile / 100.0);
  return p > 0.0 ? p : 1.0;
}

}  // namespace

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

namespace {

// Step f of a track at rest outside its frames: p(f) - p(f-1) for 1 <= f < n, else zero.
Vec3 rest_step(std::span<const Vec3> track, int f) {
  const int n = static_cast<int>(track.size());
  return f >= 1 && f < n ? Vec3(track[f] - track[f - 1]) : Vec3(Vec3::Zero());
}

// The velocity jump at frame f (0 <= f < n): |d(f+1) - d(f)| with rest outside the track.
double jump_at(std::span<const Vec3> track, int f) {
  return (rest_step(track, f + 1) - rest_step(track, f)).norm();
}

// find_glitches(): runs are of steps longer than kFastShare K S, and a glitch jumps by at least
// kJumpShare of its run's longest step (reasons in the header).
constexpr double kFastShare = 0.5;
constexpr double kJumpShare = 0.75;

// Whether the run of fast steps first..last (1 <= first <= last < n) is a glitch: conditions
// (1) and (2) of find_glitches() on the frames first - 1..last it joins; limit = K S.
bool is_glitch_run(std::span<const Vec3> track, int first, int last, double limit) {
  double jump = 0.0, step = 0.0;
  for (int f = first - 1; f <= last; ++f) jump = std::max(jump, jump_at(track, f));
  for (int f = first; f <= last; ++f) step = std::max(step, rest_step(track, f).norm());
  return jump > limit && jump >= kJumpShare * step;
}

// The steps replacing steps first..last of a glitch run not at the start (2 <= first <= last <
// n), in order: zero for a run at the end (held), else the linear interpolation between the
// steps around the run.
std::vector<Vec3> repaired_steps(std::span<const Vec3> track, int first, int last) {
  std::vector<Vec3> out(static_cast<size_t>(last - first + 1), Vec3::Zero());
  if (last == static_cast<int>(track.size()) - 1) return out;
  const Vec3 before = rest_step(track, first - 1), after = rest_step(track, last + 1);
  for (int f = first; f <= last; ++f) {
    const double w = static_cast<double>(f - first + 1) / (last - first + 2);
    out[static_cast<size_t>(f - first)] = (1.0 - w) * before + w * after;
  }
  return out;
}

}  // namespace

std::vector<FrameInterval> find_glitches(std::span<const Vec3> track, double scale, double factor) {
  const int n = static_cast<int>(track.size());
  std::vector<FrameInterval> out;
  if (n < 3 || !(factor > 0.0) || !(scale > 0.0)) return out;
  const double limit = factor * scale;
  for (int f = 1; f < n;) {
    if (!(rest_step(track, f).norm() > kFastShare * limit)) {
      ++f;
      continue;
    }
    int last = f;
    while (last + 1 < n && rest_step(track, last + 1).norm() > kFastShare * limit) ++last;
    if (is_glitch_run(track, f, last, limit)) out.push_back({f - 1, last});
    f = last + 1;
  }
  return out;
}

std::vector<FrameInterval> repair_glitches(std::vector<Vec3>& track, double scale, double factor) {
  const int n = static_cast<int>(track.size());
  std::vector<FrameInterval> glitches = find_glitches(track, scale, factor);
  if (glitches.empty() || (glitches.front().first == 0 && glitches.front().last == n - 1))
    return {};
  // The frames before each run keep their positions plus the displacement removed so far; a run
  // at the start is anchored at its last frame, an interior one rebuilt from its repaired steps.
  const std::vector<Vec3> original = track;
  Vec3 offset = Vec3::Zero();
  int next = 0;  // the first frame not yet rewritten
  for (const FrameInterval& g : glitches) {
    for (; next <= g.first; ++next) track[next] = original[next] + offset;
    if (g.first == 0) {
      std::fill(track.begin(), track.begin() + g.last + 1, original[g.last]);
    } else {
      const std::vector<Vec3> steps = repaired_steps(original, g.first + 1, g.last);
      for (int f = g.first + 1; f <= g.last; ++f)
        track[f] = track[f - 1] + steps[static_cast<size_t>(f - g.first - 1)];
    }
    offset = track[g.last] - original[g.last];
    next = g.last + 1;
  }
  for (; next < n; ++next) track[next] = original[next] + offset;
  return glitches;
}

double glitch_scale(std::span<const std::vector<Vec3>> tracks) {
  std::vector<double> steps;
  for (const std::vector<Vec3>& t : tracks)
    for (size_t f = 1; f < t.size(); ++f) steps.push_back((t[f] - t[f - 1]).norm());
  return quantile(steps, 0.75);
}

int interval_frame_count(std::span<const FrameInterval> intervals) {
  int count = 0;
  for (const FrameInterval& i : intervals) count += i.last - i.first + 1;
  return count;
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

namespace {

// out.velocities, out.repaired and out.repaired_frames of the effectors `joints`: each one's
// body-frame track repaired (the scale from scale_joints()) and differentiated.
void fill_velocities(const Motion& motion, const BodyMap& map, std::span<const int> joints,
                     const VelocityOptions& options, EffectorVelocities& out) {
  // One pass of forward kinematics for the effectors and the tracks of the scale.
  const std::vector<int> pooled = scale_joints(motion, map, joints);
  std::vector<int> tracked(joints.begin(), joints.end());
  for (int j : pooled)
    if (std::find(tracked.begin(), tracked.end(), j) == tracked.end()) tracked.push_back(j);
  std::vector<std::vector<Vec3>> tracks = body_frame_tracks(motion, map, tracked);
  const double scale = glitch_scale(pooled_tracks(tracks, tracked, pooled));
  const size_t frames = static_cast<size_t>(motion.frame_count), n = joints.size();
  out.velocities.resize(frames * n);
  std::vector<FrameInterval> repaired;
  for (size_t e = 0; e < n; ++e) {
    const std::vector<FrameInterval> r = repair_glitches(tracks[e], scale, options.glitch_factor);
    repaired.insert(repaired.end(), r.begin(), r.end());
    const std::vector<Vec3> v =
        differentiate_positions(tracks[e], motion.frame_time, options.smoothing_s);
    for (size_t f = 0; f < frames; ++f) out.velocities[f * n + e] = v[f];
  }
  out.repaired = merge_intervals(std::move(repaired));
  out.repaired_frames = interval_frame_count(out.repaired);
}

// out.scale, out.features, out.speed and out.clamped_frames from out.velocities.
void normalise(const VelocityOptions& options, EffectorVelocities& out) {
  const int frames = out.frames, n = out.effectors;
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
}

}  // namespace

EffectorVelocities effector_velocities(const Motion& motion, const BodyMap& map,
                                       std::span<const BodyPart> effectors,
                                       const VelocityOptions& options) {
  EffectorVelocities out;
  if (!validate_effectors(motion, map, effectors, options)) return out;
  out.frames = motion.frame_count;
  out.effectors = static_cast<int>(effectors.size());
  out.parts.assign(effectors.begin(), effectors.end());
  std::vector<int> joints;
  for (BodyPart part : effectors) joints.push_back(map.joint(part));
  fill_velocities(motion, map, joints, options, out);
  normalise(options, out);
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
