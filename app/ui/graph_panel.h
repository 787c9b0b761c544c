// The analysis window along the bottom of the viewer: the analysis options with the runner's
// status, and the graphs of the latest analysis (ImGui draw lists):
//  (a) the chosen effector's normalised speed of every performer over its own frames, in its
//      colour, with its segment boundaries (the paper's figure 7 top);
//  (b) the summed speed along the common timeline with every fitted Gaussian (thin), their sum
//      (thick), the segment boundaries and the speed-minima baseline's boundaries as ticks
//      (figure 8);
//  (c) the DTW paths, reference frame against performer frame, in a square plot.
// The playback time is a cursor in every graph: it selects the reference frame, the timeline step
// where the reference reaches it, and through that step every performer's aligned frame. Hovering
// a segment in any graph shades it in all of them.
#pragma once

#include <vector>

#include "app/editor/app_state.h"
#include "core/analysis/analysis.h"

namespace kosei {

// The ImGui title of the analysis window (captures crop it out of a frame for "save graphs").
inline constexpr const char* kGraphWindowTitle = "Analysis";

// Height in pixels of the analysis window for a display `display_height` pixels high.
float graph_panel_height(float display_height);

// Draws the window at (x, y) of `width` x `height` pixels; edits state.analysis.settings (the
// runner re-analyses when they change) and state.analysis.hovered_segment.
void draw_graph_panel(AppState& state, float x, float y, float width, float height);

// The index i of the segment [bounds[i], bounds[i+1]) holding `x` (the last segment includes
// its end); -1 when x lies outside or there is no segment.
int segment_of(const std::vector<int>& bounds, double x);

}  // namespace kosei
