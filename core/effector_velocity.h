// Body-centred end-effector velocities, the features the performances are aligned on (NOTES
// "Analysis" 2-3, and "Start-up transients" under real data).
//
// Body frame: origin at the waist, rotated by the body's heading only (floor_alignment.h: yaw
// about +Y from the hips, unwrapped), Y up. In it +Z is forward and +X the body's left, whatever
// the pelvis's roll and pitch, so those do not leak into the hands' velocities.
//
// Velocities are derivatives of the body-frame positions (units per second): each coordinate is
// smoothed by a Gaussian of `smoothing_s` seconds, then differentiated by central differences
// (one-sided at the two ends).
//
// Normalisation: all effectors of one performance share one scale, the `percentile`-th percentile
// of the summed speed sum_e |v_e(f)| over the frames. A high percentile and not the maximum, so
// that a few wild frames (the salsa files start with hands jumping about 18 cm per frame) do not
// set the range. Outliers: a frame whose summed speed exceeds outlier_factor times the scale has
// all its velocities scaled down (directions kept) until the summed speed is outlier_factor
// times the scale, so no frame dominates the DTW distances. One scale for all effectors keeps
// their relative magnitudes: a resting hand stays quiet instead of having its jitter amplified.
#pragma once

#include <span>
#include <vector>

#include "core/body_map.h"
#include "core/motion.h"
#include "core/result.h"

namespace kosei {

// Parameters of the velocity features.
struct VelocityOptions {
  double smoothing_s = 1.0 / 60.0;  // Gaussian sigma in seconds, >= 0 (0: no smoothing)
  double percentile = 95.0;         // of the summed speed, in percent, in (0, 100]
  double outlier_factor = 4.0;      // clamp above this many times the scale, >= 1
  // Capture glitches: a frame-to-frame step of an effector larger than glitch_factor times the
  // 95th percentile of its steps (and than 2% of the distance to the waist... see
  // repair_glitches()) marks the frames around it as glitched; 0 disables the repair.
  double glitch_factor = 6.0;
};

// Repairs capture glitches in a body-frame track in place: every step |p(f) - p(f-1)| above
// `factor` times the 95th percentile of all steps marks frames f-1 and f as glitched (a run of
// large steps, such as the salsa files' start-up frames, marks the whole run); glitched positions
// are replaced by linear interpolation between the nearest good frames (held constant before the
// first and after the last good frame). Returns the number of repaired frames. A track with fewer
// than 3 positions, factor <= 0, or no motion at all is left unchanged.
int repair_glitches(std::vector<Vec3>& track, double factor);

// The `p`-th percentile (0 <= p <= 100) of `values` with linear interpolation between the closest
// ranks (rank p/100 * (n-1) of the sorted values). 0 for no values.
double percentile(std::span<const double> values, double p);

// Checks that every effector is a joint of the map (map.joint(part) in range), that the map has
// both hips for the heading (hip_joints() of floor_alignment.h) and a waist, that there is at
// least one effector, and the options above. Ok or a message naming the first problem.
Status validate_effectors(const Motion& motion, const BodyMap& map,
                          std::span<const BodyPart> effectors, const VelocityOptions& options);

// Positions of joint `effector_joint` (0 <= effector_joint < joint_count) in the body frame, one
// per frame. Without a waist in the map the root is the origin; without hips the heading is 0.
std::vector<Vec3> body_frame_positions(const Motion& motion, const BodyMap& map,
                                       int effector_joint);

// Derivative (units per second) of a sequence of positions sampled every `frame_time` seconds,
// after Gaussian smoothing of sigma `smoothing_s` seconds (smooth_gaussian, edge-clamped): central
// differences inside, one-sided differences at the ends; a single position gives zero velocity.
// Preconditions: frame_time > 0, smoothing_s >= 0.
std::vector<Vec3> differentiate_positions(std::span<const Vec3> positions, double frame_time,
                                          double smoothing_s);

// One effector followed in the body frame.
struct EffectorTrack {
  int joint = -1;
  std::vector<Vec3> positions;   // body frame, one per frame
  std::vector<Vec3> velocities;  // units per second, one per frame (not normalised)
};

// The body-frame positions and velocities of `joint` (0 <= joint < joint_count). For figure 7.
EffectorTrack effector_track(const Motion& motion, const BodyMap& map, int joint,
                             const VelocityOptions& options = {});

// All features of one performance at once.
struct EffectorVelocities {
  int frames = 0;
  int effectors = 0;
  std::vector<BodyPart> parts;  // the effectors, in order
  // Raw body-frame velocities, units per second, frames x effectors (frame-major).
  std::vector<Vec3> velocities;
  // Normalised, outlier-clamped velocities, row-major frames x (3 * effectors): frame f holds
  // effector e's x, y, z at [3 (f E + e), 3 (f E + e) + 3). For FeatureView (core/dtw.h).
  std::vector<double> features;
  // Per frame, sum over effectors of the norm of the normalised clamped velocity: at most
  // outlier_factor, and its `percentile`-th percentile is 1 (unless the motion never moves).
  std::vector<double> speed;
  // The normalisation scale: the percentile of the raw summed speed, units per second
  // (1 when the raw speed is zero everywhere, which leaves zero features).
  double scale = 1.0;
  int clamped_frames = 0;   // frames whose summed speed was clamped
  int repaired_frames = 0;  // glitched frames repaired (summed over effectors)
};

// The velocities of `effectors` (e.g. {LeftHand, RightHand, LeftFoot, RightFoot}) and their
// normalisation. Returns an empty result (frames = 0) when validate_effectors() fails.
EffectorVelocities effector_velocities(const Motion& motion, const BodyMap& map,
                                       std::span<const BodyPart> effectors,
                                       const VelocityOptions& options = {});

// The normalised speed of the effectors `subset` (indices into v.parts, each once) of `v`,
// bit for bit effector_velocities(...) of those effectors alone with the same options: the raw
// velocities of every effector are computed independently of the others.
std::vector<double> subset_speed(const EffectorVelocities& v, std::span<const int> subset,
                                 const VelocityOptions& options = {});

// effector_velocities().features: frames x (3 * effectors), empty when invalid.
std::vector<double> effector_features(const Motion& motion, const BodyMap& map,
                                      std::span<const BodyPart> effectors,
                                      const VelocityOptions& options = {});

// effector_velocities().speed: the normalised speed per frame (the speed curve), empty when
// invalid.
std::vector<double> normalised_effector_speed(const Motion& motion, const BodyMap& map,
                                              std::span<const BodyPart> effectors,
                                              const VelocityOptions& options = {});

}  // namespace kosei
