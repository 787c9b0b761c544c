// `kosei --headless`: renders the viewer, UI included, into an offscreen framebuffer of an EGL
// surfaceless context (no window, no X server), advancing playback by one frame time per
// rendered frame, and writes the last frame as a PNG. After the first (warm-up) frame it waits for
// the analysis of the loaded performers, so every measured frame and the screenshot show its
// graphs. Used by the tests and for figures.
#pragma once

#include "app/app_state.h"
#include "app/options.h"

namespace kosei {

// Renders options.frames frames of options.width x options.height and writes
// options.screenshot. `state` must already hold the loaded scene. Returns the process exit code:
// 0 on success; 1 when EGL, GL or writing the PNG fails, or when state.errors is not empty (a file
// failed to load: the screenshot is still written, showing the error in the UI). Every failure
// is reported on stderr; a failed analysis too, though it does not change the exit code (the
// screenshot shows its error). A finished analysis is reported on stdout as
// "kosei: analysis in S s: N segments".
int run_headless(const Options& options, AppState& state);

}  // namespace kosei
