// Mouse gestures on the 3D view, independent of the UI library that reports them.
#pragma once

#include <glm/glm.hpp>

#include "app/editor/app_state.h"

namespace kosei {

// The mouse over the 3D view for one frame (only when the UI does not want the mouse).
struct ViewInput {
  glm::vec2 drag{0.0f};  // cursor movement in pixels while a button is held
  bool left = false;     // left button held
  bool middle = false;   // middle button held
  bool shift = false;    // shift held
  float wheel = 0.0f;    // scroll steps, positive away from the user
};

// Left drag orbits, middle drag or shift + left drag pans, the wheel zooms.
void apply_view_input(OrbitCamera& camera, const ViewInput& input, float viewport_height);

// Frames the visible performers from the default viewing direction (slightly from the
// front-right and above), inside `region` of a viewport of aspect width / height. When their
// whole motion stays within a few metres it frames all of it; when they travel further (a long
// walk) it frames the current poses and turns on view.follow.
void frame_all(AppState& state, float aspect, const ScreenRegion& region);

// With view.follow, moves the camera target horizontally by as much as the performers' centre
// moved since the last call (so the user's own panning is kept); always updates the anchor.
void follow_performers(AppState& state);

}  // namespace kosei
