#include "app/platform/captures.h"

#include "app/editor/app_commands.h"
#include "app/ui/graph_panel.h"
#include "app/ui/window_rect.h"
#include "core/formats/motion_io.h"
#include "render/image_png.h"

namespace kosei {

namespace {

bool graphs_png_requested(const AppState& state) {
  return file_extension(state.requests.save_graphs) == ".png";
}

// The rows and columns of `rect` out of a `width`-pixel-wide RGBA image.
std::vector<std::uint8_t> crop(const std::vector<std::uint8_t>& rgba, int width,
                               const PixelRect& rect) {
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<size_t>(rect.width) * static_cast<size_t>(rect.height) * 4);
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const auto row = rgba.begin() + (static_cast<std::ptrdiff_t>(y) * width + rect.x) * 4;
    out.insert(out.end(), row, row + static_cast<std::ptrdiff_t>(rect.width) * 4);
  }
  return out;
}

void write(AppState& state, const std::string& path, int width, int height,
           const std::vector<std::uint8_t>& rgba) {
  if (Status s = write_png(path, width, height, rgba); !s)
    notify(state, s.error().what(), true);
  else
    notify(state, "wrote " + path, false);
}

}  // namespace

bool capture_requested(const AppState& state) {
  return !state.requests.screenshot.empty() || graphs_png_requested(state);
}

void take_captures(AppState& state, int width, int height, const std::vector<std::uint8_t>& rgba) {
  Requests& r = state.requests;
  if (!r.screenshot.empty()) write(state, std::exchange(r.screenshot, {}), width, height, rgba);
  if (!graphs_png_requested(state)) return;
  const std::string path = std::exchange(r.save_graphs, {});
  PixelRect rect;
  if (!ui_window_rect(kGraphWindowTitle, width, height, rect))
    return notify(state, path + ": the analysis graphs are not shown (graphs off)", true);
  write(state, path, rect.width, rect.height, crop(rgba, width, rect));
}

}  // namespace kosei
