// The standard 24-joint SMPL skeleton (the skeleton of AIST++, AMASS and most dance-generation
// work) with the mean-shape rest offsets, built into the product so that SMPL poses need no data
// file at run time.
#pragma once

#include <array>

#include "core/model/skeleton.h"

namespace kosei {

inline constexpr int kSmplJointCount = 24;

// One joint of the table: its SMPL name, its parent's index (-1 for the pelvis; parents come
// before children) and its rest offset from the parent in metres, Y up, +X the body's left,
// +Z its front.
struct SmplJoint {
  const char* name;
  int parent;
  std::array<double, 3> offset;
};

// The table in SMPL's joint order (the order of the 24 axis-angle triples of an SMPL pose).
extern const std::array<SmplJoint, kSmplJointCount> kSmplJoints;

// The table as a Skeleton: the pelvis with 6 channels (Xposition Yposition Zposition Zrotation
// Xrotation Yrotation), every other joint with 3 (Zrotation Xrotation Yrotation), no End Sites.
Skeleton smpl_skeleton();

}  // namespace kosei
