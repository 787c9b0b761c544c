// Analytic two-bone leg solver used by the demo generator to keep supporting feet planted: given
// where the hip socket is and where the ankle must be, it finds the thigh, knee and foot rotations.
#pragma once

#include "core/base/math.h"

namespace kosei {

struct DemoLegInput {
  Quat parent_world = Quat::Identity();  // world rotation of the thigh joint's parent
  Vec3 hip = Vec3::Zero();               // world position of the thigh joint (hip socket)
  double thigh = 0.42, shin = 0.40;      // bone lengths; both bones point along -Y at rest
  Vec3 ankle_target = Vec3::Zero();      // where the ankle should be (world)
  Vec3 knee_forward = Vec3::UnitZ();     // which way the knee points (world, need not be unit)
  Quat foot_world = Quat::Identity();    // wanted world rotation of the foot
};

// Local rotations of the thigh, shin and foot joints.
struct DemoLegPose {
  Quat thigh = Quat::Identity();
  Quat shin = Quat::Identity();
  Quat foot = Quat::Identity();
  bool reached = true;  // false when the target was out of reach (the leg is then nearly straight)
};

// Solves the leg so that the ankle lands on the target (exactly, when reachable), the knee bends
// about its hinge (local X, shin swinging backwards) in the plane containing knee_forward, and the
// foot's world rotation is foot_world. Targets closer than |thigh - shin| or farther than 99.99% of
// thigh + shin are clamped to that range along the same direction.
DemoLegPose solve_demo_leg(const DemoLegInput& in);

}  // namespace kosei
