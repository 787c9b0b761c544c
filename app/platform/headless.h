// `kosei --headless`: renders the viewer, UI included, into an offscreen framebuffer of an EGL
// surfaceless context (no window, no X server), advancing playback by one frame time per
// rendered frame, and writes the last frame as a PNG. After the first (warm-up) frame it waits for
// the analysis of the loaded performers, so every measured frame and the screenshot show its
// graphs; then it runs the --script (app/script/script.h), then renders the --frames frames. Used
// by the tests, for paper figures and for frame-time measurements.
#pragma once

#include "app/editor/app_state.h"
#include "app/editor/options.h"

namespace kosei {

// Renders the warm-up frame, runs options.script, renders options.frames frames of
// options.width x options.height and writes options.screenshot. `state` must already hold the
// loaded scene. A script command that fails is reported on stderr as "FILE:LINE: message" and
// ends the script (the frames and the screenshot follow). Returns the process exit code: 0 on
// success; 1 when EGL, GL or writing the PNG fails, when a script command failed, or when
// state.errors is not empty (a file failed to load: the screenshot is still written, showing the
// error in the UI). Every failure is reported on stderr; a failed analysis too, though it does not
// change the exit code unless a script command depended on it (the screenshot shows its error).
// Stdout gets "kosei: N frames WxH (...): mean A ms, median M ms, p99 P ms per frame; wrote F"
// (CPU + GPU time of each of the N frames, glFinish each frame) and a finished analysis as
// "kosei: analysis in S s: N segments". Requested screenshots and .png graphs (AppState::requests)
// are read back after the frame that was drawn and written as PNG, each with a Notice.
int run_headless(const Options& options, AppState& state);

}  // namespace kosei
