// Basic motion and style (NOTES "Analysis" 5, eqs. 6 and 7 corrected, and "Turns").
//
// For a segment [f0, f1] between two boundaries and a joint with local rotation q(t):
//
//     s     = (t - f0) / (f1 - f0)                    in [0, 1]
//     qb(t) = slerp_shortest(q(f0), q(f1), s)         the basic motion (eq. 6, corrected)
//     qs(t) = qb(t)^-1 * q(t)                          the style (eq. 7), so q = qb * qs
//
// The joints from the root down to the waist (link_normalisation.h: root_to_waist) turn the whole
// body, and dancers turn by more than 180 degrees within one segment, which a slerp would take
// the short way round. Their rotation is split into a heading (the twist about +Y, an angle
// unwrapped along the motion) and the remaining tilt, q = yaw(h) * tilt; the basic heading is
// interpolated linearly in angle, the tilt by slerp:  qb = yaw(h0 + s (h1 - h0)) * slerp(t0, t1,
// s). Translations (the root position and any animated joint translation) are lerped, and the style
// is the difference: p = pb + ps.
//
// Every joint may have its own boundary list (per-part stop times, the paper's figure 5).
// The per-segment formulas are exposed as standalone functions so that synthesis can evaluate the
// basic motion of a new segment from blended boundary poses.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// --- Per-segment formulas -----------------------------------------------------------------------

// The position of frame t within the segment [f0, f1] (f0 < f1): (t - f0) / (f1 - f0).
inline double segment_parameter(double t, double f0, double f1) {
  return (t - f0) / (f1 - f0);
}

// The basic rotation at s in [0, 1] between the boundary rotations q0 and q1 (eq. 6): constant
// angular velocity along the shorter arc, so q and -q as boundaries give a constant rotation.
Quat basic_rotation(const Quat& q0, const Quat& q1, double s);

// A rotation split into a heading and a tilt: rotation = yaw(heading) * tilt (up to sign), where
// yaw(h) is the rotation by h about +Y and the tilt's axis is horizontal.
struct HeadingTilt {
  double heading = 0.0;  // radians (any real value: unwrapped)
  Quat tilt = Quat::Identity();
};

// The swing-twist split of q about +Y, with the heading chosen within pi of `near_heading`
// (heading in [near - pi, near + pi)), so that a sequence split frame after frame, each near the
// previous heading, gives an unwrapped heading. When q has no defined twist (a half turn about a
// horizontal axis) the heading is near_heading.
HeadingTilt split_heading(const Quat& q, double near_heading);

// yaw(heading) * tilt.
Quat join_heading(const HeadingTilt& split);

// The basic rotation of a heading joint at s in [0, 1]: yaw(lerp(a.heading, b.heading, s)) *
// slerp_shortest(a.tilt, b.tilt, s). A 270-degree turn between a and b stays a 270-degree turn.
Quat basic_heading_rotation(const HeadingTilt& a, const HeadingTilt& b, double s);

// The basic translation at s: (1 - s) p0 + s p1.
Vec3 basic_translation(const Vec3& p0, const Vec3& p1, double s);

// --- Boundaries ---------------------------------------------------------------------------------

// Which stop times every joint uses. A valid boundary list for a motion of F frames is strictly
// increasing, starts at 0 and ends at F - 1 (just {0} when F == 1).
//
// Design: one list per joint, used for the joint's rotation and its translation alike; the root
// position is the translation of joint 0. (A separate "root list" would not help: in Bandai files
// the trajectory is carried by Hips, not by the root.)
struct JointBoundaries {
  std::vector<std::vector<int>> lists;  // boundary frame lists
  std::vector<int> list_of_joint;       // joint_count entries, each an index into `lists`
};

// 0, spacing, 2 spacing, ... and frame_count - 1 (the last segment may be shorter).
// Preconditions: frame_count >= 1, spacing >= 1.
std::vector<int> uniform_boundaries(int frame_count, int spacing);

// Every joint uses `list`.
JointBoundaries shared_boundaries(std::vector<int> list, int joint_count);

// Per-part stop times (e.g. DemoTruth::stop_frames or one segmentation per end effector): the
// limbs of the hands and feet use their part's list, every other joint (root, spine, neck, head)
// the waist's. A limb is the part of the body map's chain to the hand or foot that is not on the
// way to any other mapped part (from the clavicle or hip joint down), plus everything below it
// (fingers, toes). Parts with an empty list, or not in the map, follow the waist.
JointBoundaries part_boundaries(const Skeleton& skeleton, const BodyMap& map,
                                const std::array<std::vector<int>, kBodyPartCount>& part_frames);

// Ok when `boundaries` is valid for frame_count frames and joint_count joints, otherwise an Error
// naming the first problem (list_of_joint size, an index out of range, a referenced list that is
// not valid).
Status validate_boundaries(const JointBoundaries& boundaries, int frame_count, int joint_count);

// --- Decomposition ------------------------------------------------------------------------------

// The pose of one joint at one boundary (a "stop pose", 止め姿勢).
struct BoundaryKey {
  double frame = 0.0;                // the boundary (an integer frame after analysis)
  Quat rotation = Quat::Identity();  // local rotation at the boundary
  double heading = 0.0;              // heading joints: unwrapped heading; other joints: 0
  Quat tilt = Quat::Identity();      // heading joints: yaw(heading)^-1 rotation; others: rotation
  Vec3 translation = Vec3::Zero();   // root position (joint 0) or local translation
};

// The basic rotation between two keys at s in [0, 1]: basic_heading_rotation of their heading
// and tilt for a heading joint, basic_rotation of their rotations otherwise.
Quat basic_key_rotation(const BoundaryKey& a, const BoundaryKey& b, double s, bool heading_joint);

// A motion split into basic motion and style.
struct Decomposition {
  int frame_count = 0;
  int joint_count = 0;
  // Per joint, 1 when its rotation is split into heading and tilt (the root_to_waist joints).
  std::vector<std::uint8_t> heading_joint;
  // Per joint, its boundary keys in increasing frame order (at least one).
  std::vector<std::vector<BoundaryKey>> keys;
  // Style rotations, frames x joints (frame-major like Motion::rotations), each on the
  // hemisphere of the identity (w >= 0) so that style sequences are sign-continuous.
  std::vector<Quat> style;
  // Root position minus the basic root position, one per frame.
  std::vector<Vec3> root_style;
  // Joint translation minus its basic translation, frames x joints; empty when the motion
  // animates no joint translations (entries of joint 0 are zero: see root_style).
  std::vector<Vec3> translation_style;
};

// The heading joints of a skeleton: 1 for root_to_waist(skeleton, map), 0 elsewhere.
std::vector<std::uint8_t> heading_joints(const Skeleton& skeleton, const BodyMap& map);

// How exactly basic (+) style gives back the input: the largest angle between a joint's input
// rotation and (basic * style).normalized(), and the largest distance between the input root
// position and basic + root style. A consistency check of the decomposition (true for any
// boundaries), not evidence about them.
struct ReconstructionError {
  double max_angle_rad = 0.0;
  double max_root = 0.0;  // file units
};

// Decomposes a valid motion (validate_motion) at `boundaries`; `map` says where the waist is.
// With `check`, also measures the reconstruction error, from the same basic rotations and
// translations that recompose(motion, d) uses (the same bits), while they are at hand: a
// separate pass would compute every slerp twice. Errors: no frames, or validate_boundaries()
// fails.
Result<Decomposition> decompose(const Motion& motion, const BodyMap& map,
                                const JointBoundaries& boundaries,
                                ReconstructionError* check = nullptr);

// Ok when the sizes of `d` agree (style, root_style, translation_style, keys and heading_joint
// against frame_count and joint_count, at least one key per joint, key frames non-decreasing),
// otherwise an Error naming the first problem.
Status validate_decomposition(const Decomposition& d);

// The basic rotation of `joint` at frame t: basic_key_rotation between the keys around t, with
// s = segment_parameter(t, ...); constant before the first and after the last key. A frame on a
// boundary belongs to the segment it starts (the last frame to the last segment).
Quat basic_rotation_at(const Decomposition& d, int joint, double t);
// The basic translation (the root position for joint 0) of `joint` at frame t, likewise.
Vec3 basic_translation_at(const Decomposition& d, int joint, double t);

// The basic motion of one joint at non-decreasing frames: basic_rotation_at() and
// basic_translation_at() bit for bit, with the part of the interpolation that depends only on
// the segment (the slerp's arc: hemisphere, angle and its sine, slerp_arc()) worked out once per
// segment instead of at every frame, and the segment found by searching on from the previous one.
// Refers to `d`, which must outlive the cursor and keep its keys.
class BasicCursor {
 public:
  BasicCursor(const Decomposition& d, int joint);
  // Moves to frame t, which must not be less than the previous call's t.
  void seek(double t);
  Quat rotation() const;     // basic_rotation_at(d, joint, t) for the last seek(t)
  Vec3 translation() const;  // basic_translation_at(d, joint, t) for the last seek(t)

 private:
  void enter(size_t segment);

  const std::vector<BoundaryKey>* keys_;
  bool heading_ = false;
  size_t segment_ = 0;  // index of the segment's first key
  double s_ = 0.0;      // segment parameter, clamped to [0, 1]
  SlerpArc arc_;        // between the segment's rotations, or its tilts for a heading joint
};

// One cursor per joint of `d`, at frame 0.
std::vector<BasicCursor> basic_cursors(const Decomposition& d);

// The motion with `source`'s skeleton and frame time and d.frame_count frames: basic motion
// combined with the style raised to `style_gain` (rotation basic * slerp(identity, style, gain),
// translation basic + gain * style). Gain 1 reproduces the decomposed motion (every rotation to
// rounding, up to the sign of the quaternion); gain 0 is the basic motion alone; gains above 1
// exaggerate the style. Preconditions: validate_decomposition(d) is empty and
// source.joint_count() == d.joint_count.
Motion recompose(const Motion& source, const Decomposition& d, double style_gain = 1.0);

// The basic motion alone (style identity, the paper's figure 9): recompose(source, d, 0).
Motion basic_motion(const Motion& source, const Decomposition& d);

}  // namespace kosei
