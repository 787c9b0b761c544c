// Time: frame rates and resampling.
#pragma once

#include "core/model/motion.h"

namespace kosei {

// Frame times in files are often truncated (0.008333 for 1/120 s, 0.0333333 for 1/30 s). When
// 1/frame_time lies within 0.05% of an integer rate, returns exactly 1/that rate; otherwise
// returns frame_time unchanged. Precondition: frame_time > 0.
double normalise_frame_time(double frame_time);

// Resamples `motion` to `fps` frames per second over the same duration: rotations by slerp
// (shorter arc), translations by linear interpolation. Frame 0 is kept; the last output frame is
// the last one at or before the input's duration. Resampling at the input's own rate returns the
// input unchanged. Precondition: fps > 0 and motion.frame_count >= 1.
Motion resample(const Motion& motion, double fps);

// Samples the motion at continuous time `t` seconds (clamped to the motion's range) into `pose`
// (joint_count rotations) and `root` (root position); `translations` (joint_count entries) is
// filled only when the motion animates joint translations.
void sample_pose(const Motion& motion, double t, std::vector<Quat>& pose, Vec3& root,
                 std::vector<Vec3>* translations = nullptr);

}  // namespace kosei
