// The viewer's ImGui windows: the scene panel (performers, view options, errors), the transport
// bar (play/pause, step, loop, speed, time scrubber, frame and time), the performers' name
// labels, and the keyboard shortcuts. Each edits AppState; nothing here computes the scene.
#pragma once

#include <vector>

#include "app/editor/app_state.h"
#include "app/editor/playback.h"
#include "app/scene/frame.h"
#include "render/camera.h"

namespace kosei {

// The part of a `width` x `height` viewport that the panels leave free for the 3D view, in
// normalised device coordinates (the camera frames the performers inside it).
ScreenRegion free_view_region(const ViewOptions& view, int width, int height);

// Draws every panel for this frame (call between UiContext begin and end).
void draw_ui(AppState& state, const PlaybackTimeline& timeline, const std::vector<Label>& labels,
             const CameraView& view);

}  // namespace kosei
