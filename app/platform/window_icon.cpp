#include "app/platform/window_icon.h"

#include <filesystem>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace kosei {

Result<IconImage> load_icon_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (pixels == nullptr)
    return Error{path, 0, std::string("cannot read the icon: ") + stbi_failure_reason()};
  IconImage icon;
  icon.width = width;
  icon.height = height;
  icon.rgba.assign(pixels, pixels + static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  stbi_image_free(pixels);
  if (width < 16 || height < 16 || width > 1024 || height > 1024)
    return Error{path, 0, "the icon must be between 16 and 1024 pixels wide and high"};
  return icon;
}

std::string window_icon_path(const std::string& assets_dir) {
  return (std::filesystem::path(assets_dir) / "icons" / "kosei.png").string();
}

}  // namespace kosei
