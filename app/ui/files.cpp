#include "app/ui/files.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <filesystem>

#include "app/editor/app_state.h"
#include "app/ui/palette.h"
#include "core/formats/motion_io.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;

constexpr int kRecentRowsShown = 4;  // rows of the recent list before it scrolls

struct FormatChoice {
  ExportFormat format;
  const char* label;
};
constexpr std::array<FormatChoice, 3> kFormats{{
    {ExportFormat::Glb, "glTF binary (.glb)"},
    {ExportFormat::Gltf, "glTF (.gltf)"},
    {ExportFormat::Bvh, "BVH (.bvh)"},
}};

using palette::dim_text;
using palette::kErrorText;
using palette::kSessionText;

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// "812 B", "12.3 KB", "4.5 MB" (powers of 1024).
std::string format_size(std::uintmax_t bytes) {
  char text[32];
  if (bytes < 1024) {
    std::snprintf(text, sizeof text, "%" PRIuMAX " B", bytes);
    return text;
  }
  const char* units[] = {"KB", "MB", "GB", "TB"};
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 3) {
    value /= 1024.0;
    ++unit;
  }
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

const char* kind_name(EntryKind kind) {
  switch (kind) {
    case EntryKind::Parent:
    case EntryKind::Folder:
      return "folder";
    case EntryKind::Motion:
      return "motion";
    case EntryKind::Session:
      return "session";
  }
  return "";
}

void tooltip(const char* text) {
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", text);
}

// Asks to open `path` (a motion file replaces the performers, a session is loaded) and closes
// the window.
void request_open(AppState& state, const std::string& path) {
  if (is_session_file(path)) {
    state.requests.load_session = path;
  } else {
    state.requests.open_files = {path};
  }
  state.view.show_files = false;
}

void folder_row(FileWindowState& files) {
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputText("##folder", &files.folder_input, ImGuiInputTextFlags_EnterReturnsTrue))
    enter_folder(files, files.folder_input);
  tooltip("the folder shown: edit and press Enter (~ is your home folder)");
  if (!files.listing_error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorText, "%s", files.listing_error.c_str());
    ImGui::PopTextWrapPos();
  }
}

// One row of the listing. Returns the folder to enter when the row is a folder that was clicked.
std::string listing_row(AppState& state, FileWindowState& files, const BrowserEntry& entry) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  const bool selected = !entry.is_dir() && contains(files.selected, entry.path);
  const std::string label = entry.is_dir() ? entry.name + "/" : entry.name;
  if (entry.kind == EntryKind::Session) ImGui::PushStyleColor(ImGuiCol_Text, kSessionText);
  const bool clicked = ImGui::Selectable(
      label.c_str(), selected,
      ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick);
  if (entry.kind == EntryKind::Session) ImGui::PopStyleColor();
  std::string enter;
  const bool twice = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
  // The second click of a double-click whose first click entered a folder (so the rows moved
  // under the mouse) does nothing.
  if (clicked && !(twice && files.last_clicked != entry.path)) {
    files.last_clicked = entry.path;
    if (entry.is_dir()) {
      enter = entry.path;
    } else if (twice) {
      request_open(state, entry.path);
    } else {
      click_file(files, entry, ImGui::GetIO().KeyCtrl);
    }
  }
  ImGui::TableSetColumnIndex(1);
  ImGui::TextColored(dim_text(), "%s",
                     entry.kind == EntryKind::Parent ? "up" : kind_name(entry.kind));
  ImGui::TableSetColumnIndex(2);
  if (!entry.is_dir()) {
    const std::string size = format_size(entry.size);
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + ImGui::GetContentRegionAvail().x -
                         ImGui::CalcTextSize(size.c_str()).x);
    ImGui::TextColored(dim_text(), "%s", size.c_str());
  }
  return enter;
}

void listing_table(AppState& state, FileWindowState& files, float height) {
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersOuter | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("##listing", 3, flags, ImVec2(0.0f, height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed, 56.0f);
  ImGui::TableSetupColumn("size", ImGuiTableColumnFlags_WidthFixed, 72.0f);
  ImGui::TableHeadersRow();
  std::string enter;
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(files.listing.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      ImGui::PushID(i);
      const std::string e = listing_row(state, files, files.listing[static_cast<size_t>(i)]);
      if (!e.empty()) enter = e;
      ImGui::PopID();
    }
  }
  ImGui::EndTable();
  if (files.listing.empty() && files.listing_error.empty())
    ImGui::TextColored(dim_text(), "no motion files (.bvh .gltf .glb) or sessions (.json) here");
  if (!enter.empty()) enter_folder(files, enter);
}

void selection_buttons(AppState& state, FileWindowState& files) {
  const std::vector<std::string> motions = selected_motions(files);
  const std::vector<std::string> sessions = selected_sessions(files);
  ImGui::BeginDisabled(motions.empty());
  if (ImGui::Button("Open selected")) {
    state.requests.open_files = motions;
    state.view.show_files = false;
  }
  tooltip("replace the performers with the selected motion files");
  ImGui::SameLine();
  if (ImGui::Button("Add selected")) state.requests.add_files = motions;
  tooltip("add the selected motion files as performers");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(sessions.size() != 1);
  if (ImGui::Button("Load session")) request_open(state, sessions.front());
  tooltip("load the selected session (.json): its performers, options and ratios");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextColored(dim_text(), "%zu selected  (ctrl-click for several)", files.selected.size());
}

void recent_row(AppState& state, FileWindowState& files, const std::string& path, int index) {
  ImGui::PushID(index);
  const bool exists = recent_file_exists(path);
  const fs::path p(path);
  if (!exists) ImGui::PushStyleColor(ImGuiCol_Text, dim_text());
  if (ImGui::Selectable(p.filename().string().c_str(), false) && exists) request_open(state, path);
  if (!exists) ImGui::PopStyleColor();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s%s", path.c_str(), exists ? "" : "\n(no longer exists)");
  if (ImGui::BeginPopupContextItem("##recent_menu")) {
    if (ImGui::MenuItem("Remove from the list")) {
      files.recent.remove(path);
      const Status s = save_recent_files(files.recent, recent_files_path());
      files.recent_error = s ? "" : s.error().what();
    }
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  ImGui::TextColored(dim_text(), "%s", p.parent_path().string().c_str());
  ImGui::PopID();
}

void recent_section(AppState& state, FileWindowState& files) {
  ImGui::TextColored(dim_text(), "RECENT");
  if (!files.recent_error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorText, "%s", files.recent_error.c_str());
    ImGui::PopTextWrapPos();
  }
  const std::vector<std::string> paths = files.recent.paths();  // a row may remove itself
  if (paths.empty()) {
    ImGui::TextColored(dim_text(), "nothing opened yet");
    return;
  }
  const int rows = std::min(static_cast<int>(paths.size()), kRecentRowsShown);
  const float height = static_cast<float>(rows) * ImGui::GetTextLineHeightWithSpacing() +
                       ImGui::GetStyle().WindowPadding.y;
  ImGui::BeginChild("##recent", ImVec2(0.0f, height), false);
  for (size_t i = 0; i < paths.size(); ++i) recent_row(state, files, paths[i], static_cast<int>(i));
  ImGui::EndChild();
}

void output_name_row(FileWindowState& files) {
  ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 190.0f));
  ImGui::InputText("##output", &files.output_name);
  tooltip("the output's name, in the folder shown (or an absolute path)");
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    // A typed export extension picks the format; anything else gets the format's extension.
    const std::string ext = file_extension(files.output_name);
    for (const FormatChoice& choice : kFormats)
      if (ext == export_extension(choice.format)) files.format = choice.format;
    files.output_name = with_extension(files.output_name, export_extension(files.format));
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  const FormatChoice& current = kFormats[static_cast<size_t>(files.format)];
  if (ImGui::BeginCombo("##format", current.label)) {
    for (const FormatChoice& choice : kFormats) {
      if (ImGui::Selectable(choice.label, choice.format == files.format)) {
        files.format = choice.format;
        files.output_name = with_extension(files.output_name, export_extension(choice.format));
      }
    }
    ImGui::EndCombo();
  }
}

// A button that asks to write `path`; its tooltip names the path. Returns true when clicked.
bool save_button(const char* label, const std::string& path, bool enabled, const char* why_not) {
  ImGui::BeginDisabled(!enabled);
  const bool clicked = ImGui::Button(label);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    if (!enabled) {
      ImGui::SetTooltip("%s", why_not);
    } else {
      ImGui::SetTooltip("write %s%s", path.c_str(),
                        recent_file_exists(path) ? "\n(replaces the existing file)" : "");
    }
  }
  return clicked;
}

void export_section(AppState& state, FileWindowState& files) {
  ImGui::TextColored(dim_text(), "EXPORT / SAVE");
  output_name_row(files);
  const std::string blend_path =
      output_path(files.folder, with_extension(files.output_name, export_extension(files.format)));
  const std::string session_path =
      output_path(files.folder, with_extension(files.output_name, ".json"));
  const std::string graphs_path = output_path(
      files.folder, with_extension(files.output_name, files.graphs_png ? ".png" : ".svg"));
  if (save_button("Export blend", blend_path, state.blend.ready(),
                  "the blend appears once the analysis has finished")) {
    state.requests.export_blend = blend_path;
    files.listed = false;  // list the new file
  }
  ImGui::SameLine();
  if (save_button("Save session", session_path, !state.performers.empty(),
                  "nothing loaded to save")) {
    state.requests.save_session = session_path;
    files.listed = false;
  }
  ImGui::SameLine();
  if (save_button("Save graphs", graphs_path, state.analysis.result != nullptr,
                  "the graphs appear once the analysis has finished")) {
    state.requests.save_graphs = graphs_path;
    files.listed = false;
  }
  ImGui::SameLine();
  int graphs = files.graphs_png ? 1 : 0;
  ImGui::RadioButton("svg", &graphs, 0);
  ImGui::SameLine();
  ImGui::RadioButton("png", &graphs, 1);
  files.graphs_png = graphs == 1;
  ImGui::PushStyleColor(ImGuiCol_Text, dim_text());
  ImGui::PushTextWrapPos(0.0f);
  ImGui::Text("to %s", blend_path.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

void file_window_contents(AppState& state, FileWindowState& files) {
  if (ImGui::IsWindowAppearing() || !files.listed) enter_folder(files, files.folder);
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) &&
      !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    state.view.show_files = false;
  folder_row(files);
  // The listing takes what the sections below it left free last frame (measured below).
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  const float listing_height =
      std::max(4.0f * ImGui::GetFrameHeightWithSpacing(),
               ImGui::GetContentRegionAvail().y - files.below_listing_height - spacing);
  listing_table(state, files, listing_height);
  const float top = ImGui::GetCursorPosY();
  selection_buttons(state, files);
  ImGui::Separator();
  recent_section(state, files);
  ImGui::Separator();
  export_section(state, files);
  files.below_listing_height = ImGui::GetCursorPosY() - top;
}

}  // namespace

void draw_file_window(AppState& state, FileWindowState& files) {
  if (!state.view.show_files) return;
  ensure_recent_loaded(files);
  // Centred above the transport bar, which it leaves uncovered when the display is tall enough.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const PanelLayout& l = state.view.layout;
  const float transport_reserve = l.transport_height + 2.0f * l.margin;  // the transport bar
  const float free_height = display.y - transport_reserve - l.margin;
  const ImVec2 most(std::max(360.0f, display.x - 2.0f * l.margin), std::max(320.0f, free_height));
  ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, l.margin + 0.5f * std::max(320.0f, free_height)),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(660.0f, most.x), std::min(620.0f, most.y)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowSizeConstraints(ImVec2(360.0f, 320.0f), most);
  // Nearly opaque: the graphs behind would make the listing hard to read.
  ImVec4 background = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  background.w = std::max(background.w, 0.97f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, background);
  if (ImGui::Begin("Files", &state.view.show_files, ImGuiWindowFlags_NoCollapse))
    file_window_contents(state, files);
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace kosei
