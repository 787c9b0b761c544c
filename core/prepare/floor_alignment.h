// Floor-plane alignment: where a performer stands and which way it faces, and moving a whole
// performance rigidly on the floor, so that dancers who started in different places and facings
// can be compared (NOTES "Analysis" 2 and "What real capture data does": different start places).
//
// Heading convention (used by every heading in kosei): the yaw angle h, radians, of a right-handed
// rotation about +Y that turns +Z onto the facing direction, i.e. forward = (sin h, 0, cos h).
// Heading 0 faces +Z; +pi/2 faces +X. The facing of a body is measured from its hips:
// left = left hip - right hip projected on the floor, forward = left x up.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// The heading of a horizontal direction: atan2(x, z), in (-pi, pi]. The y component is ignored;
// returns nullopt when the horizontal part is zero.
std::optional<double> heading_of(const Vec3& direction);

// The heading of a body from the world positions of its left and right hip joints, or nullopt
// when the hip line is (nearly) vertical: its horizontal length is at most 1e-6 of its length.
std::optional<double> heading_from_hips(const Vec3& left_hip, const Vec3& right_hip);

// The hip joints the facing is measured from, {left, right}: the first joints of the two leg
// chains (map.chains of the feet) that are apart in the rest pose (a CMU-style "LHipJoint" with a
// zero offset is skipped in favour of the next joint down). {-1, -1} when the map lacks a foot
// chain or the legs never separate.
std::array<int, 2> hip_joints(const Skeleton& skeleton, const BodyMap& map);

// The heading of every frame (frame_count entries), unwrapped: consecutive values never differ by
// more than pi, so a dancer turning twice ends near 4 pi. A frame whose hip line is vertical keeps
// the previous frame's heading (leading such frames take the first defined heading). All zeros
// when hip_joints() finds no hips.
std::vector<double> body_headings(const Motion& motion, const BodyMap& map);

// Where a body stands on the floor and which way it faces.
struct FloorPlacement {
  double heading = 0.0;          // radians, the convention above
  Vec3 position = Vec3::Zero();  // waist projected on the floor (y = 0)
};

// The placement over frames [first_frame, first_frame + frame_count) clipped to the motion:
// heading = circular mean of the per-frame headings (immune to the +-pi wrap; each frame has the
// weight of a unit vector, so one wild frame moves it by at most pi / n); position = geometric
// median of the waist's (without a waist in the map: the root's) floor positions (robust to glitch
// frames, breakdown point 50%). Both estimators commute with rigid motions of the floor, so the
// placement of an aligned motion is the aligned placement. An empty window (or an empty motion)
// gives the default placement; frames without a defined heading are skipped by the mean (all
// undefined: heading 0).
FloorPlacement floor_placement(const Motion& motion, const BodyMap& map, int first_frame,
                               int frame_count);

// floor_placement() over the first `window_s` seconds (at least one frame); default 0.5 s.
FloorPlacement start_placement(const Motion& motion, const BodyMap& map, double window_s = 0.5);

// The motion moved rigidly on the floor: rotated about the vertical axis through from.position
// by (to.heading - from.heading), then translated horizontally so that from.position lands on
// to.position. The root's rotation is premultiplied by the yaw and the root position transformed;
// every vertical coordinate is unchanged, and every joint moves by the same rigid motion.
// align_on_floor(align_on_floor(m, a, b), b, a) gives back m (to rounding). Note: a root without
// rotation channels receives a rotation (export writes none for it). The motion is moved in its
// own arrays (only the root's entries change): pass it with std::move when it is not needed any
// more (no copy).
Motion align_on_floor(Motion motion, const FloorPlacement& from, const FloorPlacement& to);

// The default use: aligns the motion's start_placement(motion, map, window_s) onto `reference`
// (normally the reference performer's start_placement()).
Motion align_start_on(Motion motion, const BodyMap& map, const FloorPlacement& reference,
                      double window_s = 0.5);

}  // namespace kosei
