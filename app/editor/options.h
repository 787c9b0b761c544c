// Command-line options of the viewer, parsed with clear error messages.
#pragma once

#include <string>
#include <vector>

#include "app/script/script.h"
#include "core/base/result.h"

namespace kosei {

struct Options {
  std::vector<std::string> files;  // motion files to show; empty = the built-in demo pair
  std::vector<int> mirror;         // 0-based indices of performers to mirror left/right
  bool headless = false;           // render offscreen with EGL, no window (needs --screenshot)
  int frames = 0;                  // frames to render before exiting; 0 = run until closed
                                   // (with a script: frames rendered after it, default 1)
  std::string screenshot;          // PNG written after the last frame ("" = none)
  int width = 1280;                // window or offscreen size in pixels
  int height = 720;
  bool paused = false;      // start with playback paused
  std::string script_file;  // --script: run by the headless viewer after its warm-up frame
  Script script;            // script_file parsed (app/script/script.h)
  bool help = false;
  bool print_assets = false;  // --print-assets: report the assets folder found and exit
};

// The usage text printed by --help and after an option error.
const char* usage_text();

// Parses argv without the program name. Errors read "kosei: <problem>", e.g.
// "kosei: --frames needs a positive integer, got 'abc'", "kosei: unknown option '--foo'",
// "kosei: --mirror 2 names no loaded performer (2 files given)", "kosei: --headless needs
// --screenshot and --frames". The --script file is read and parsed here, so that a bad script
// fails before anything is rendered; its errors are load_script()'s "FILE:LINE: message".
Result<Options> parse_options(const std::vector<std::string>& args);

}  // namespace kosei
