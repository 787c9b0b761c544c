// One frame of the viewer, the same in a window and headless: carry out the UI's requests, move
// the camera, pose the performers, lay out the UI and draw the scene. The caller starts and ends
// the UI frame around it and advances playback afterwards.
#pragma once

#include <vector>

#include "app/editor/analysis_runner.h"
#include "app/editor/app_state.h"
#include "app/scene/camera_control.h"
#include "app/scene/frame.h"
#include "app/scene/view.h"

namespace kosei {

// GPU resources and per-frame scratch of the viewer.
struct ViewerResources {
  SceneView scene;
  SceneFrame frame;
  std::vector<Transform> scratch;
  AnalysisRunner analysis;
};

// Brings the blend actors up to date (actors.h), then applies pending Requests' flags:
// re-mirrors, re-lays out and frames the camera as asked (for a viewport of `width` x `height`
// pixels), then clears them.
void apply_requests(AppState& state, int width, int height);

// Draws one frame into the bound framebuffer of `width` x `height` pixels and lays out the UI
// (between UiContext begin and end). First the file requests are carried out (app_commands.h)
// and the analysis runner is updated (started on changed inputs, finished results published and
// adopted into the blend), then `input` moves the camera, then the UI.
void render_viewer_frame(AppState& state, ViewerResources& resources, int width, int height,
                         const ViewInput& input);

}  // namespace kosei
