// Drawing the file window (Ctrl+O) with ImGui. Its state and the helpers that need no ImGui
// context are in app/editor/file_window.h.
#pragma once

#include "app/editor/file_window.h"

namespace kosei {

// Draws the file window while state.view.show_files (its close button clears it) and fills
// state.requests from what the user does. Call between UiContext begin and end.
void draw_file_window(AppState& state, FileWindowState& files);

}  // namespace kosei
