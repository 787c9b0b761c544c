// How much style each segment of a decomposed performance carries, as one number per segment for
// corpus tables (kosei-cli batch-summary): the root mean square of the style rotations' angles
// (decomposition.h) over the segment's frames and every joint, in radians. 0 where the motion is
// its basic motion; comparable between performers of one skeleton (joints that never rotate
// count, with angle 0).
#pragma once

#include <vector>

#include "core/analysis/decomposition.h"

namespace kosei {

// One value per segment of `segment_frames` (stop frames, non-decreasing, within the frames of
// `d`: PerformerAnalysis::segment_frames, or a performer's TimelineSegmentation::stop_frames):
// segment s covers frames segment_frames[s] up to segment_frames[s + 1], the stop frame itself
// belonging to the segment it starts, and the last segment also its end frame; a segment between
// two equal stop frames has no frames and gives 0 (the last one too). Empty when `segment_frames`
// has fewer than two entries, goes outside the frames of `d` or decreases.
std::vector<double> segment_style_rms(const Decomposition& d,
                                      const std::vector<int>& segment_frames);

}  // namespace kosei
