// Captures the UI or a script asked for (AppState::requests): `screenshot` (the whole frame as a
// PNG) and a `save_graphs` ending in .png (the analysis graphs' window cropped out of the frame).
// Taken by the render loops right after a frame is drawn, from its pixels; the outcome becomes a
// Notice. The window and the headless loop share this.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "app/editor/app_state.h"

namespace kosei {

// True when a capture is requested (the caller then reads the framebuffer).
bool capture_requested(const AppState& state);

// Writes the requested captures from `rgba` (`width` x `height`, top row first) and clears the
// requests. The graphs are cropped to the analysis window of the UI frame just ended (an error
// notice when the graphs are hidden).
void take_captures(AppState& state, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace kosei
