// The notices (AppState::notices: a failed export, a bad file, "exported blend.glb") as a stack
// of messages at the top centre of the viewport, above everything. Errors (red) stay until
// dismissed; information (grey) disappears after a few seconds. Above them, the offer to restore
// a crashed session's autosave (AppState::restore_offer: Restore loads it, Discard deletes it).
#pragma once

#include "app/editor/app_state.h"

namespace kosei {

// Draws the notices and removes dismissed and expired ones (call between UiContext begin/end).
void draw_notices(AppState& state);

}  // namespace kosei
