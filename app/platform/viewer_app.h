// The interactive viewer: a GLFW window with a GL 3.3 core context, Dear ImGui on its GLFW and
// OpenGL3 backends, and the render loop with real-time playback. Files dropped on the window
// become requests (request_dropped_files in file_window.h): motion files (.bvh .gltf .glb) are
// added as performers, a session (.json) is loaded, anything else is reported in a notice.
#pragma once

#include "app/editor/app_state.h"
#include "app/editor/options.h"

namespace kosei {

// Opens the window and runs until it is closed (or for options.frames frames when > 0, then
// writes options.screenshot when set). `state` must already hold the loaded scene. Returns the
// process exit code: 0 on success, 1 when the window, GL or the screenshot fails (reported on
// stderr). Load errors are shown in the UI and do not change the exit code.
int run_viewer(const Options& options, AppState& state);

}  // namespace kosei
