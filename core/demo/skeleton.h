// The skeleton of the built-in demo performers: 27 joints with CMU-like names, in metres, Y up,
// facing +Z with the performer's left along +X, in a T-pose whose joint rotations are all
// identity. Bone lengths scale per body region, so two performers can differ in proportions.
#pragma once

#include "core/model/skeleton.h"

namespace kosei {

namespace demo {
// Joint indices of make_demo_skeleton(), depth-first as the Skeleton requires.
enum Joint : int {
  Hips,
  LHipJoint,
  LeftUpLeg,
  LeftLeg,
  LeftFoot,
  LeftToeBase,
  RHipJoint,
  RightUpLeg,
  RightLeg,
  RightFoot,
  RightToeBase,
  LowerBack,
  Spine,
  Spine1,
  Neck,
  Neck1,
  Head,
  LeftShoulder,
  LeftArm,
  LeftForeArm,
  LeftHand,
  LeftHandIndex1,
  RightShoulder,
  RightArm,
  RightForeArm,
  RightHand,
  RightHandIndex1,
  JointCount
};
}  // namespace demo

// Scale factors of the bone lengths of one performer, relative to the reference performer.
struct DemoProportions {
  double leg = 1.0;    // pelvis, thighs, shins and feet (and so the hip height)
  double spine = 1.0;  // lower back to neck, and the clavicles
  double head = 1.0;   // neck and head
  double arm = 1.0;    // upper arms, forearms and hands
};

// Builds the demo skeleton. The root's offset is its rest position: the hips at standing height,
// so that the rest pose stands on the floor (the toe End Sites at y = 0). The thigh and shin point
// straight down (-Y), which the leg solver relies on. Channels follow CMU conversions: the root
// has "Xposition Yposition Zposition Zrotation Xrotation Yrotation", every other joint
// "Zrotation Xrotation Yrotation". End Sites sit on the head, both index fingers and both toes.
Skeleton make_demo_skeleton(const DemoProportions& proportions);

// Height of the ankle above the floor when the foot is flat (identity world rotation).
double demo_ankle_height(const DemoProportions& proportions);

}  // namespace kosei
