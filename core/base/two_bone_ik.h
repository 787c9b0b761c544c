// An analytic two-bone solver for a leg (or an arm) of any skeleton: it works on world positions
// of the three joints, so the bones' rest axes do not matter (Bandai bones lie along local X,
// DAZ/CMU along various axes).
#pragma once

#include "core/base/math.h"

namespace kosei {

// The chain as it is posed, and where its end should go (all world space).
struct TwoBoneInput {
  Vec3 root = Vec3::Zero();    // the first joint (hip)
  Vec3 middle = Vec3::Zero();  // the hinge joint (knee)
  Vec3 end = Vec3::Zero();     // the end joint (ankle)
  Vec3 target = Vec3::Zero();  // where `end` should be
  // The hinge axis used when the chain is straight (its own bend plane is then undefined); need
  // not be unit. The chain's own axis (root->middle x middle->end) is used otherwise.
  Vec3 hinge_hint = Vec3::UnitX();
  // The chain may stretch to this fraction of its full length (< 1: a fully straight knee has no
  // defined bend direction to come back from).
  double max_reach = 0.999;
};

// The solution as two world-space rotations: `bend`, about the hinge axis through the middle
// joint, applied to the middle joint and everything below it; then `swing`, about the root joint,
// applied to the whole chain. A joint below the middle with world rotation R gets
// swing * bend * R, the root joint's subtree above it swing * R.
struct TwoBoneSolution {
  Quat swing = Quat::Identity();
  Quat bend = Quat::Identity();
  Vec3 hinge = Vec3::UnitX();  // the unit hinge axis used
  double bend_angle = 0.0;     // the new angle between the two bones' directions (radians)
  bool reached = true;         // false when the target was out of reach (then clamped)
};

// Solves the chain: the middle joint keeps its bend plane and bends only within it (so the knee
// never flips), the end lands on the target exactly (to rounding) when the distance from the
// root is within [|a - b|, max_reach (a + b)] for bone lengths a, b, and on the nearest point
// of that range along the root->target direction otherwise. A target at the root keeps the
// chain's direction.
TwoBoneSolution solve_two_bone(const TwoBoneInput& in);

}  // namespace kosei
