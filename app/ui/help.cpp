#include "app/ui/help.h"

#include <imgui.h>

#include <string_view>

namespace kosei {

const std::vector<HelpEntry>& help_entries() {
  static const std::vector<HelpEntry> entries = {
      {"Playback", "Space", "play / pause"},
      {"Playback", "Left / Right", "step one frame back / forward (hold to repeat)"},
      {"Playback", "Home", "back to the start (paused)"},
      {"Playback", "drag the time bar",
       "scrub; ticks mark each dancer's segments, bars its planted feet (upper left, lower "
       "right)"},
      {"View", "Tab", "show / hide the scene panel"},
      {"View", "G", "show / hide the analysis graphs"},
      {"View", "B", "show / hide the blend panel"},
      {"View", "F1 or ?", "show / hide this help"},
      {"Camera", "left drag", "orbit"},
      {"Camera", "Shift + left drag, middle drag", "pan"},
      {"Camera", "mouse wheel", "zoom"},
      {"Blend", "drag a slider", "edit a ratio; the blend follows live, one drag = one undo step"},
      {"Blend", "Ctrl + click a slider", "type a value (Enter to apply)"},
      {"Blend", "right-click a row", "reset the row to even ratios"},
      {"Blend", "hover a row or a graph", "shade the segment in the graphs and the table"},
      {"Blend", "Ctrl+Z", "undo a ratio edit"},
      {"Blend", "Ctrl+Shift+Z, Ctrl+Y", "redo"},
      {"Files", "Ctrl+O", "the file window: open, add, sessions, export"},
      {"Files", "drop files on the window", "add motion files, or load a session (.json)"},
      {"Files", "F12", "screenshot of the window: kosei-YYYYMMDD-HHMMSS.png"},
  };
  return entries;
}

void draw_help_window(bool& open) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, 0.4f * display.y), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f),
                                      ImVec2(display.x - 40.0f, display.y - 40.0f));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse;
  if (!ImGui::Begin("Help", &open, flags)) {
    ImGui::End();
    return;
  }
  const ImGuiTableFlags table_flags = ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg;
  if (ImGui::BeginTable("shortcuts", 2, table_flags)) {
    ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthFixed);
    std::string_view section;
    for (const HelpEntry& e : help_entries()) {
      if (section != e.section) {
        section = e.section;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", e.section);
      }
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(e.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(e.action);
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("F1, ? or the close button hides this window");
  ImGui::End();
}

}  // namespace kosei
