// The window icon: assets/icons/kosei.png (drawn by scripts/make_icon.py), decoded with
// stb_image. A missing or unreadable icon is a warning, never a failure: the window opens
// without one.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"

namespace kosei {

struct IconImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // width * height * 4 bytes, rows top first
};

// Decodes the PNG at `path` as 8-bit RGBA. Errors: "PATH: cannot read the icon: <stb reason>",
// "PATH: the icon must be between 16 and 1024 pixels wide and high".
Result<IconImage> load_icon_png(const std::string& path);

// The icon's path inside an assets folder (app/platform/assets.h).
std::string window_icon_path(const std::string& assets_dir);

}  // namespace kosei
