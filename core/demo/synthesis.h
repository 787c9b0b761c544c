// Turns a demo performer specification into motion: minimum-jerk movements between key poses
// (joint rotations slerped on a minimum-jerk clock), legs solved so supporting feet stay planted,
// the performer's style inside segments, and the ground truth of its stop frames.
#pragma once

#include "core/demo/demo.h"
#include "core/demo/performer.h"

namespace kosei {

// The noise-free motion of `spec` at `fps` (> 0) frames per second: (duration * fps + 1) frames,
// root and joint rotations sign-continuous from frame to frame.
Motion generate_demo_motion(const DemoPerformerSpec& spec, double fps);

// The ground truth of `spec` at `fps`: key times (seconds, the first 0, the last the duration) and
// per body part the stop frames, strictly increasing from 0 to frame_count - 1. Waist, chest,
// head and hands stop at every key; a foot's stops are the keys where it arrives or from which it
// leaves (a foot resting through a key does not stop there).
DemoTruth demo_truth(const DemoPerformerSpec& spec, double fps, int frame_count);

}  // namespace kosei
