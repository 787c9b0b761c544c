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

#include "core/base/result.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// Parameters of the velocity features.
struct VelocityOptions {
  double smoothing_s = 1.0 / 60.0;  // Gaussian sigma in seconds, >= 0 (0: no smoothing)
  double percentile = 95.0;         // of the summed speed, in percent, in (0, 100]
  double outlier_factor = 4.0;      // clamp above this many times the scale, >= 1
  // Capture glitches: K of find_glitches(), with the scale glitch_scale() of the body-frame
  // tracks of the map's hands and feet; every effector's track is repaired (repair_glitches())
  // before it is differentiated. Finite, >= 0; 0 disables the repair.
  double glitch_factor = 6.0;
};

// Frames first..last of a motion, both included.
struct FrameInterval {
  int first = 0;
  int last = 0;
  bool operator==(const FrameInterval&) const = default;
};

// Capture glitches (NOTES "Start-up transients" and "Glitches"; issue 12 item 6).
//
// A glitch is a velocity discontinuity: the track leaves its trajectory within a frame (and comes
// back, or the frame it is measured in snaps). With steps d(f) = p(f) - p(f-1), the track taken
// at rest before its first and after its last frame (a start-up transient is a jump from rest),
// the jump at frame f is |d(f+1) - d(f)|. With S the scale (glitch_scale()) and K the factor, a
// maximal run of consecutive steps longer than K S / 2 is a glitch when, over the frames it joins
// (from the one before its first step to the one after its last),
//   (1) the largest jump exceeds K S, and
//   (2) the largest jump is at least 3/4 of the run's longest step.
// Reasons and measurements (K = 6, S the 75th percentile of the four limbs' steps):
// - The whole body's typical movement, not the track's own: a limb still 95% of the time has its
//   own percentiles at its jitter. The earlier criterion (a step above 6 times the track's own
//   95th percentile step) flattened a Bandai wave stroke of a left arm frozen outside it (its
//   longest step 8.4 times the frozen hand's 95th percentile); S is the other limbs' movement.
//   Pooled, S hardly moves with the glitches: 1.17 cm per frame on the salsa lead, 1.16 after the
//   repair of 3% of its frames.
// - A jump, not a large step: a fast real movement has large steps, but its velocity changes
//   little from one frame to the next. Real movement jumps by at most 1.2 S on the Bandai walks
//   (30 fps), 0.8 S on the waves, 0.6 S on the demo pair, 3.5 S at the salsa follower's 99.9th
//   percentile; the salsa lead's glitch runs jump by 10-54 S, the start-up transients of both
//   salsa files (hands up to 19 cm per frame in frames 1-3) by 10-16 S from rest. Smaller spikes
//   of the lead (its right foot's frames 1-2, its feet at frames 190-291, single steps between
//   its glitches at 352-373) jump by 2-6 S and are left alone.
// - Steps longer than K S / 2 around the jump: every jump above K S has one next to it (a jump
//   is at most the sum of its two steps), and the run spreads the repair over the fast steps of
//   the same glitch: the salsa lead's left hand jumps 14 cm at frame 317 among 3.6-4.9 cm steps
//   of the root's glitch (the root turns by 14-20 degrees per frame at 314-316, 57 at 317).
// - (2) protects real movement where S is small (a nearly still body, a low frame rate): a
//   minimum-jerk movement lasting N frames jumps by at most 3.1 / N of its peak step, under 3/4
//   from 5 frames on; a glitch reaches its step within one frame (the salsa lead's glitch runs:
//   0.98-1.65; the demo's fast runs: at most 0.14; a Bandai wave stroke on the hand's own scale,
//   where its jump reaches 1.0 K S: 0.43).
// - Tempo: a copy slowed k times (time_warp.h) has its steps and jumps divided by k, and S with
//   them, so (1) and (2) select the same stretches in time (the salsa lead slowed 2 and 3 times:
//   0-4, 304-320 and 351-366 again, within a frame of the copy); a window in frames or a limit in
//   units per second would not.
// - The body-frame tracks, not the heading: the body frame turns with the hips' heading
//   (floor_alignment.h), which jumps by -24, -15, -35 degrees at the salsa lead's frames 315-317,
//   but there the whole root rotation glitches and moves every joint relative to the waist: with
//   the heading interpolated over 299-318 the left hand still steps 15.1 cm at frame 317 (14.3
//   with the measured heading), the left foot 30.2 (31.5). The tracks carry both, and one
//   criterion repairs them.
// The glitches of `track` for scale `scale` and factor `factor`: the frames each glitch run
// joins, as intervals (both ends included, sorted, disjoint). Empty for fewer than 3 positions,
// factor <= 0 or scale <= 0.
std::vector<FrameInterval> find_glitches(std::span<const Vec3> track, double scale, double factor);

// Repairs the glitches of find_glitches(track, scale, factor) in place and returns them. The
// steps of an interior run are replaced by the linear interpolation between the steps just
// before and just after it (the velocity across the glitch continues the trajectory's); the
// frames of a run from the first frame are held at the frame its last step reaches, those of a
// run to the last frame at the frame its first step leaves. Outside the runs, the frames up to
// the first interior run keep their positions, later ones move by the displacement the repair
// removed (constant between runs: only the track's velocities are meaningful after a glitch that
// does not come back). A track that is one run from end to end is left unchanged (nothing good to
// repair from), and so is a track without glitches (bit for bit).
std::vector<FrameInterval> repair_glitches(std::vector<Vec3>& track, double scale, double factor);

// The scale of find_glitches(): the 75th percentile of the lengths of all steps p(f) - p(f-1) of
// all `tracks` pooled, 0 when there are none. The 75th percentile of the pooled steps: on the
// Bandai waves the feet are still and the hands move, and it is the hands' typical step (2.1-2.9
// cm per frame at 30 fps).
double glitch_scale(std::span<const std::vector<Vec3>> tracks);

// The number of frames in `intervals` (disjoint).
int interval_frame_count(std::span<const FrameInterval> intervals);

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
  // effector e's x, y, z at [3 (f E + e), 3 (f E + e) + 3). For FeatureView (core/analysis/dtw.h).
  std::vector<double> features;
  // Per frame, sum over effectors of the norm of the normalised clamped velocity: at most
  // outlier_factor, and its `percentile`-th percentile is 1 (unless the motion never moves).
  std::vector<double> speed;
  // The normalisation scale: the percentile of the raw summed speed, units per second
  // (1 when the raw speed is zero everywhere, which leaves zero features).
  double scale = 1.0;
  int clamped_frames = 0;  // frames whose summed speed was clamped
  // Glitches repaired (repair_glitches() of every effector's track, scale glitch_scale() of the
  // map's limbs): the union over effectors, sorted and disjoint, and its number of frames.
  std::vector<FrameInterval> repaired;
  int repaired_frames = 0;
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
