// Mirroring a motion left/right: swap each left joint's data with its right counterpart and
// reflect everything across the body's sagittal plane. Partner dances need it (the follower
// mirrors the leader).
#pragma once

#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// The unit normal of the sagittal plane (the body's left-right axis) in the rest pose, in world
// coordinates, from the hips or shoulders of `map`; snapped to a coordinate axis when within 10
// degrees of one. Falls back to +X.
Vec3 sagittal_normal(const Motion& motion, const BodyMap& map);

// Returns the mirror image of `motion`: joint j receives the reflected data of
// map.mirror_partner[j] (offsets, End Sites, rotations, translations) and the root trajectory is
// reflected across the plane through the origin with normal `normal`. The skeleton's names and
// channel layout are kept. Mirroring twice gives back the input (to rounding). The motion is
// mirrored in its own arrays: pass it with std::move when it is not needed any more (no copy).
Motion mirror_motion(Motion motion, const BodyMap& map, const Vec3& normal);
// Convenience: mirror across sagittal_normal(motion, map).
Motion mirror_motion(Motion motion, const BodyMap& map);

}  // namespace kosei
