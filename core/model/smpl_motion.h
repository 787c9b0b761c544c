// A Motion from SMPL parameters (AIST++, AMASS, SMPL fits): per frame 24 axis-angle rotations
// (the pose, 72 numbers) and a root translation, on the built-in skeleton (smpl_skeleton.h).
#pragma once

#include <span>

#include "core/base/math.h"
#include "core/base/result.h"
#include "core/model/motion.h"

namespace kosei {

// The rotation of one SMPL axis-angle triple (axis times angle in radians; the zero vector is
// the identity): quat_exp(), which is exact at every angle and tiny ones included.
inline Quat smpl_rotation(const Vec3& axis_angle) {
  return quat_exp(axis_angle);
}

// The motion of `poses` (frames x 24 x 3 axis-angle rotations, frame-major, in kSmplJoints'
// order; local to the parent, in the rest frame of the table) and `trans` (frames x 3, metres:
// AIST++'s smpl_trans divided by its smpl_scaling) at `fps` frames per second, on
// smpl_skeleton(). The root (pelvis) position of frame f is trans[f] (plus the pelvis offset,
// 0 in the table). Errors name the argument: poses not a multiple of 72 numbers or empty, trans
// not 3 numbers for each of the poses' frames, a number that is not finite (with its frame and
// joint), fps not a finite number > 0.
Result<Motion> smpl_motion(std::span<const double> poses, std::span<const double> trans,
                           double fps);

}  // namespace kosei
