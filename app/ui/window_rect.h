// Where an ImGui window was drawn, for cropping a panel out of a screenshot (headless
// `save_graphs FILE.png`).
#pragma once

namespace kosei {

// A rectangle in framebuffer pixels, top-left origin (the order screenshots use).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// The rectangle of the ImGui window titled `name` in the last finished UI frame, rounded out to
// whole pixels and clipped to `framebuffer_width` x `framebuffer_height`. Returns false when no
// such window was shown in that frame or nothing of it is inside the framebuffer. Precondition:
// a UiContext exists and its frame has ended.
bool ui_window_rect(const char* name, int framebuffer_width, int framebuffer_height,
                    PixelRect& out);

}  // namespace kosei
