// kosei: the viewer. main() only wires things together: options, scene, window or headless.
#include <iostream>
#include <string>
#include <vector>

#include "app/editor/app_state.h"
#include "app/editor/file_window.h"
#include "app/editor/options.h"
#include "app/editor/performers.h"
#include "app/platform/assets.h"
#include "app/platform/headless.h"
#include "app/platform/viewer_app.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const kosei::Result<kosei::Options> options = kosei::parse_options(args);
  if (!options) {
    std::cerr << options.error().what() << "\nkosei: run 'kosei --help' for usage\n";
    return 2;
  }
  if (options->help) {
    std::cout << kosei::usage_text();
    return 0;
  }
  if (options->print_assets) return kosei::print_viewer_assets(std::cout, std::cerr);
  kosei::AppState state;
  kosei::load_scene(state, *options);
  // Files opened from the command line join the recent list (not in headless runs: those are
  // tests and scripts, not the user's history).
  if (!options->headless)
    for (const kosei::Performer& p : state.performers)
      if (p.source != "built-in demo") kosei::note_opened(state.files, p.source);
  return options->headless ? kosei::run_headless(*options, state)
                           : kosei::run_viewer(*options, state);
}
