// The viewer's theme as data: the UI font and the panels' placement, read from
// assets/ui/theme.json (the copy found by app/platform/assets.h, else the copy embedded into
// kosei_app_ui at build time, so that a viewer without its assets looks exactly the same).
//
// Format: {"format": "kosei-ui-theme", "version": 1, "about": "...", "font": {"file": PATH,
// "size": PIXELS}, "layout": {"margin": PX, "panel_width": PX, "transport_height": PX}}
// ("about" optional; every other key required, unknown keys refused). A relative font path is
// relative to the theme file's folder; "" asks for ImGui's built-in font.
#pragma once

#include <string>
#include <string_view>

#include "app/editor/app_state.h"
#include "core/base/result.h"

namespace kosei {

struct UiFont {
  std::string file;    // a TrueType file; "" or a file that does not exist = ImGui's own font
  float size = 15.0f;  // pixels
};

struct UiTheme {
  UiFont font;
  PanelLayout layout;
};

// Parses a theme (format above); `file` names the text in errors ("FILE:LINE: message") and is
// the base of a relative font path. Refused besides the format: a font size outside [6, 72], a
// margin outside [0, 200], a panel width outside [120, 2000], a transport height outside
// [32, 400].
Result<UiTheme> parse_ui_theme(std::string_view text, const std::string& file);

// Reads and parses the theme file at `path`.
Result<UiTheme> read_ui_theme(const std::string& path);

// The theme embedded at build time (assets/ui/theme.json as the source tree had it).
std::string_view embedded_ui_theme_json();

// The embedded theme, parsed (its font path is absolute, so no base folder is needed).
UiTheme embedded_ui_theme();

}  // namespace kosei
