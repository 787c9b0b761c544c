// The analysis options row of the analysis window: effector, reference, DTW alpha and beta,
// number of Gaussians (automatic or N), velocity smoothing, and the runner's status (spinner with
// elapsed time while analysing, the time taken, or the error, with details in a tooltip).
#pragma once

#include "app/editor/app_state.h"

namespace kosei {

// Draws the row into the current ImGui window, editing state.analysis.settings. While a slider
// is dragged it sets state.analysis.editing, which holds the runner back until the release, so
// that dragging does not start an analysis per frame.
void draw_analysis_options(AppState& state);

}  // namespace kosei
