// Where the viewer finds its installed data (assets/: the window icon, the UI theme; see
// assets/README.md). The demo's choreography is not looked up: it is embedded into the core
// (core/demo/choreography.h), and so is a copy of the theme (app/ui/theme.h), so that a viewer
// whose assets cannot be found still runs and looks the same, only without its window icon.
//
// Lookup order, first folder that holds ui/theme.json wins:
//   1. $KOSEI_ASSETS, when set and non-empty (an override for tests, packagers and trying out a
//      changed theme; a folder without ui/theme.json is reported and skipped);
//   2. ../share/kosei next to the executable's folder (the installed layout, `cmake --install`:
//      PREFIX/bin/kosei and PREFIX/share/kosei), found from /proc/self/exe, so that an installed
//      viewer works from any working directory and after the prefix is moved;
//   3. the source tree's assets/ as compiled in (a viewer run from its build folder).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "app/ui/theme.h"

namespace kosei {

struct AssetLookup {
  std::string dir;                    // the folder found; "" when none was
  std::vector<std::string> warnings;  // candidates skipped and why ("kosei: warning: ...")
};

// The lookup above with its inputs given: `env_override` ($KOSEI_ASSETS, "" when unset),
// `executable` (the running program's path, "" when unknown) and `compiled_in` (the source
// tree's assets folder). Pure but for checking which folders exist.
AssetLookup find_assets(const std::string& env_override, const std::string& executable,
                        const std::string& compiled_in);

// The lookup for this process: $KOSEI_ASSETS, /proc/self/exe and KOSEI_SOURCE_ASSETS_DIR.
AssetLookup find_viewer_assets();

// What the viewer takes from its assets folder.
struct ViewerAssets {
  std::string dir;                    // "" when none was found
  UiTheme theme;                      // dir/ui/theme.json, else the embedded copy
  std::string icon;                   // dir/icons/kosei.png, "" without a folder
  std::vector<std::string> warnings;  // the lookup's, and a theme that did not parse (FILE:LINE)
};

// Reads the theme of the folder `lookup` found; a missing or malformed theme is a warning and the
// embedded copy is used instead.
ViewerAssets load_viewer_assets(AssetLookup lookup);

// `kosei --print-assets`: writes the folder found, the theme file and the icon with their state
// to `out` and the warnings to `err`. Returns 0 when the folder, the theme and the icon are all
// usable, 1 otherwise.
int print_viewer_assets(std::ostream& out, std::ostream& err);

}  // namespace kosei
