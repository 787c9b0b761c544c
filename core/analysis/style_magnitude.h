// How much style each segment of a decomposed performance carries, as one number per segment for
// corpus tables (kosei-cli batch-summary): the root mean square of the style rotations' angles
// (decomposition.h) over the segment's frames and every joint, in radians. 0 where the motion is
// its basic motion; comparable between performers of one skeleton (joints that never rotate
// count, with angle 0).
#pragma once

#include <vector>

#include "core/analysis/decomposition.h"

namespace kosei {

// One value per segment of `segment_frames` (stop frames, strictly increasing, 0 first and
// d.frame_count - 1 last, as PerformerAnalysis::segment_frames): segment s covers frames
// segment_frames[s] up to segment_frames[s + 1], the stop frame itself belonging to the segment it
// starts and the last frame to the last segment. Empty when `segment_frames` has fewer than two
// entries, goes outside the frames of `d` or decreases.
std::vector<double> segment_style_rms(const Decomposition& d,
                                      const std::vector<int>& segment_frames);

}  // namespace kosei
