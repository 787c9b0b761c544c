// Command-line options of the viewer, parsed with clear error messages.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"

namespace kosei {

struct Options {
  std::vector<std::string> files;  // motion files to show; empty = the built-in demo pair
  std::vector<int> mirror;         // 0-based indices of performers to mirror left/right
  bool headless = false;           // render offscreen with EGL, no window (needs --screenshot)
  int frames = 0;                  // frames to render before exiting; 0 = run until closed
  std::string screenshot;          // PNG written after the last frame ("" = none)
  int width = 1280;                // window or offscreen size in pixels
  int height = 720;
  bool paused = false;  // start with playback paused
  bool help = false;
};

// The usage text printed by --help and after an option error.
const char* usage_text();

// Parses argv without the program name. Errors read "kosei: <problem>", e.g.
// "kosei: --frames needs a positive integer, got 'abc'", "kosei: unknown option '--foo'",
// "kosei: --mirror 2 names no loaded performer (2 files given)", "kosei: --headless needs
// --screenshot and --frames".
Result<Options> parse_options(const std::vector<std::string>& args);

}  // namespace kosei
