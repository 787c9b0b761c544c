#include "app/ui/window_rect.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

namespace kosei {

bool ui_window_rect(const char* name, int framebuffer_width, int framebuffer_height,
                    PixelRect& out) {
  const ImGuiWindow* window = ImGui::FindWindowByName(name);
  if (!window || !window->Active) return false;
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const int x0 = std::max(0, static_cast<int>(std::floor(window->Pos.x * scale.x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(window->Pos.y * scale.y)));
  const int x1 = std::min(framebuffer_width,
                          static_cast<int>(std::ceil((window->Pos.x + window->Size.x) * scale.x)));
  const int y1 = std::min(framebuffer_height,
                          static_cast<int>(std::ceil((window->Pos.y + window->Size.y) * scale.y)));
  if (x1 <= x0 || y1 <= y0) return false;
  out = PixelRect{x0, y0, x1 - x0, y1 - y0};
  return true;
}

}  // namespace kosei
