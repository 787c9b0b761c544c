// Mocap-like noise for the demo performers: smooth-ish jitter of the joint positions, realised as
// small rotation noise on every joint (and a small wobble of the root position), so the motion
// keeps its bone lengths as real capture converted to a skeleton does.
#pragma once

#include <cstdint>

#include "core/model/motion.h"

namespace kosei {

// Adds noise whose root-mean-square displacement of the joint positions (over all joints and
// frames, against the motion without noise) is `noise_mm` millimetres. Each joint's rotation noise
// is scaled by the inverse of how far its descendants reach, so proximal and distal joints jitter
// alike; every channel is white noise low-passed twice (about 5 Hz at 120 Hz), normalised to unit
// RMS. Deterministic from `seed`. noise_mm <= 0 leaves the motion unchanged.
void add_demo_noise(Motion& motion, double noise_mm, std::uint64_t seed);

// RMS distance (metres) between the joint positions of two motions with the same skeleton and
// frame count, over all joints and frames.
double rms_joint_distance(const Motion& a, const Motion& b);

}  // namespace kosei
