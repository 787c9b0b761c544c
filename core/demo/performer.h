// The two demo performers as specifications: proportions, key poses on their own clocks, per-part
// timing offsets, style inside segments and placement on the floor. Performer A dances the
// reference choreography; performer B is derived from it the way the paper says dancers differ
// (proportions, stop times, stop poses, style).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/math.h"
#include "core/demo/choreography.h"
#include "core/demo/skeleton.h"
#include "core/model/body_map.h"

namespace kosei {

// How a performer moves inside a segment (nothing here changes a key pose or a stop time).
struct DemoStyle {
  // Upper-arm twist at mid-movement, in degrees per degree the arm rises, up to max_arm_twist:
  // the arm rotates outward from the upper arm as it rises and returns by the end of the segment.
  double arm_twist_per_raise = 0.0;
  double max_arm_twist = 0.0;
  // Exponents of the delayed clocks of the forearm, the wrist and the head (1 = in step with the
  // upper arm or the chest; larger = overlapping, following movement).
  double forearm_delay = 1.0;
  double wrist_delay = 1.0;
  double head_delay = 1.0;
  double sway = 0.0;              // degrees of side-to-side torso sway per movement
  double breath_amplitude = 0.0;  // degrees of breathing-like spine pitch
  double breath_hz = 0.25;
};

struct DemoPerformerSpec {
  std::string name;
  DemoProportions proportions;
  // Key poses in this performer's seconds and metres; the last key's time is the duration, a
  // whole number of frames.
  std::vector<DemoKeyPose> keys;
  // Per body part (index by BodyPart), the offset of each key's stop from the key time (seconds).
  std::array<std::vector<double>, kBodyPartCount> part_offsets;
  DemoStyle style;
  Vec3 start_position = Vec3::Zero();  // on the floor (y = 0)
  double start_yaw = 0.0;              // degrees about +Y
  double duration() const { return keys.back().time; }
};

// Performer A: the reference choreography with A's own style; `seed` jitters the small per-part
// timing offsets; `fps` (> 0) snaps the duration to whole frames.
DemoPerformerSpec demo_performer_a(const std::vector<DemoKeyPose>& choreography, std::uint64_t seed,
                                   double fps);

// Performer B: about 9% taller with longer arms, key times warped non-linearly from A's (plus
// per-key jitter, 3.5% longer overall), key poses 5-15 degrees apart on several joints, a
// twisting arm style and stronger secondary motion, starting 1.5 m to A's left turned 30 degrees.
DemoPerformerSpec demo_performer_b(const std::vector<DemoKeyPose>& choreography, std::uint64_t seed,
                                   double fps);

}  // namespace kosei
