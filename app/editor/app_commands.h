// Carrying out what the UI or a script asked for in AppState::requests that is more than a
// flag: opening and adding motion files, loading and saving sessions, exporting the blend and
// saving the graphs. Every outcome becomes a Notice (an error names the file; the app keeps
// running, nothing is overwritten that should not be: core's writers refuse to write over inputs
// and write atomically). Screenshots are taken by the render loops (viewer_app.cpp,
// headless.cpp) right after the frame is drawn, because they read the framebuffer.
#pragma once

#include <string>

#include "app/editor/app_state.h"
#include "core/session/session.h"

namespace kosei {

// Carries out and clears requests.open_files, add_files, load_session, save_session,
// export_blend and save_graphs (.svg; a .png of the graphs is taken by the render loop like a
// screenshot and left in save_graphs). Call once per frame before the UI pass.
void carry_out_file_requests(AppState& state);

// Writes the blend (state.blend must be ready) to `path`: .gltf/.glb/.bvh by extension.
Status export_blend(const AppState& state, const std::string& path);

// The session of the current state: inputs (performer sources), analysis settings, mirroring,
// the blend's ratios when ready and whether the foot clean-up is on. Errors: a performer without
// a file (the built-in demo).
Result<Session> current_session(const AppState& state);

// Adds a notice (and prints it to stderr when `error`, stdout otherwise, for headless runs).
void notify(AppState& state, std::string text, bool error);

}  // namespace kosei
