// The help window (F1 or ?): every keyboard shortcut and mouse action of the viewer, grouped by
// what they act on. The list is data (help_entries()) so that it can be checked without ImGui.
#pragma once

#include <vector>

namespace kosei {

// One line of the help window: the keys or mouse action, and what it does.
struct HelpEntry {
  const char* section;  // "Playback", "View", "Camera", "Blend", "Files"
  const char* keys;     // "Space", "Ctrl+Z", "left drag"
  const char* action;   // "play / pause"
};

// Every shortcut and mouse action, grouped by section (entries of one section are adjacent).
const std::vector<HelpEntry>& help_entries();

// Draws the help window while `open` (its close button clears it). Call between UiContext begin
// and end.
void draw_help_window(bool& open);

}  // namespace kosei
