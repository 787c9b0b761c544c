#include "app/ui/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <string_view>

#include "app/editor/actors.h"
#include "app/scene/actor_contacts.h"
#include "app/ui/blend.h"
#include "app/ui/files.h"
#include "app/ui/graph_panel.h"
#include "app/ui/help.h"
#include "app/ui/notices.h"
#include "app/ui/palette.h"
#include "core/analysis/analysis.h"

namespace kosei {

namespace {

using palette::colour_u32;
using palette::dim_text;

// Ctrl+Z undoes a blend edit, Ctrl+Shift+Z and Ctrl+Y redo; B shows or hides the blend panel,
// F1 or ? the help window.
void blend_shortcuts(AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  constexpr int kKeyF1 = 290;  // GLFW_KEY_F1: ImGui 1.86 indexes keys by the backend's codes
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) {
    if (io.KeyShift)
      redo_blend_edit(state);
    else
      undo_blend_edit(state);
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) redo_blend_edit(state);
  if (!io.KeyCtrl && ImGui::IsKeyPressed('B', false))
    state.view.show_blend_panel = !state.view.show_blend_panel;
  bool help = ImGui::IsKeyPressed(kKeyF1, false);
  for (ImWchar c : io.InputQueueCharacters) help = help || c == '?';
  if (help) state.view.show_help = !state.view.show_help;
}

// A new screenshot's file name in the working folder: kosei-YYYYMMDD-HHMMSS.png.
std::string screenshot_name() {
  const std::time_t now = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "kosei-%Y%m%d-%H%M%S.png", std::localtime(&now));
  return name;
}

// Space toggles playback, Left/Right step one frame, Home jumps to the start, Tab shows or
// hides the scene panel, G the analysis graphs, Ctrl+O the file window, F12 takes a screenshot.
void handle_shortcuts(AppState& state, const PlaybackTimeline& timeline) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  Playback& playback = state.playback;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false))
    playback.playing = !playback.playing;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)))
    step_playback(playback, timeline, -1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
    step_playback(playback, timeline, 1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Tab), false))
    state.view.show_panel = !state.view.show_panel;
  // ImGui 1.86 indexes keys by the backend's codes; GLFW's letter keys are their ASCII capitals.
  if (ImGui::IsKeyPressed('G', false)) state.view.show_graphs = !state.view.show_graphs;
  blend_shortcuts(state);
  if (io.KeyCtrl && ImGui::IsKeyPressed('O', false)) state.view.show_files = !state.view.show_files;
  constexpr int kKeyF12 = 301;  // GLFW_KEY_F12
  if (ImGui::IsKeyPressed(kKeyF12, false)) state.requests.screenshot = screenshot_name();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) {
    playback.time = 0.0;
    playback.playing = false;
  }
}

// The end of `text` that fits `width` pixels on one line, with a leading "..." when cut (file
// paths: the file name is the part that matters).
std::string fitted_tail(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  for (size_t start = 1; start < text.size(); ++start) {
    const std::string tail = "..." + text.substr(start);
    if (ImGui::CalcTextSize(tail.c_str()).x <= width) return tail;
  }
  return "...";
}

void performer_details(Performer& p, int index, Requests& requests) {
  ImGui::PushID(index);
  ImGui::ColorButton("##colour", ImVec4(p.colour.r, p.colour.g, p.colour.b, 1.0f),
                     ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                     ImVec2(14, 14));
  ImGui::SameLine();
  ImGui::Checkbox("##visible", &p.visible);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("show or hide this performer");
  ImGui::SameLine();
  ImGui::TextUnformatted(p.name.c_str());
  ImGui::Indent(26.0f);
  ImGui::PushStyleColor(ImGuiCol_Text, dim_text());
  ImGui::TextUnformatted(fitted_tail(p.source, ImGui::GetContentRegionAvail().x).c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.source.c_str());
  const Motion& m = p.motion;
  ImGui::Text("%d joints  %d fr  %.0f fps  %.1f s  %.2f m", m.joint_count(), m.frame_count, m.fps(),
              m.duration(), p.stature * p.unit.metres_per_unit);
  ImGui::PopStyleColor();
  if (ImGui::Checkbox("mirror", &p.mirrored)) requests.remirror = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("swap left and right (partner dances)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(64.0f);
  if (ImGui::BeginCombo("file unit", p.unit.name)) {
    for (const LengthUnit& unit : length_units()) {
      if (ImGui::Selectable(unit.name, std::string_view(unit.name) == p.unit.name)) {
        p.unit = unit;
        requests.relayout = requests.frame_camera = true;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::Unindent(26.0f);
  ImGui::PopID();
}

void view_section(AppState& state) {
  ViewOptions& view = state.view;
  if (ImGui::Checkbox("side by side", &view.side_by_side))
    state.requests.relayout = state.requests.frame_camera = true;
  ImGui::SameLine(150.0f);
  ImGui::Checkbox("names", &view.show_labels);
  ImGui::Checkbox("floor", &view.show_floor);
  ImGui::SameLine(150.0f);
  ImGui::Checkbox("shadows", &view.show_shadows);
  ImGui::Checkbox("follow", &view.follow);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the camera moves with the performers");
  ImGui::SameLine(150.0f);
  ImGui::Checkbox("trails", &view.show_trails);
  ImGui::Checkbox("graphs", &view.show_graphs);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the analysis graphs along the bottom (G)");
  ImGui::SameLine(150.0f);
  if (ImGui::Checkbox("blend", &view.show_blend)) state.requests.relayout = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the blend as a dancer of its own");
  ImGui::Checkbox("ghost", &view.show_ghost);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the blend's basic motion (no style), translucent over the blend");
  ImGui::SameLine(150.0f);
  ImGui::Checkbox("aligned", &view.aligned);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the performers follow the blend segment by segment (else own clocks)");
  ImGui::Checkbox("contacts", &view.show_contacts);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "planted feet: a ring on the floor, and bars on the timeline (upper left foot, lower "
        "right)");
  // The two sliders share a row, so that the panel fits a 720-pixel window.
  const float half = 0.5f * (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x);
  ImGui::SetNextItemWidth(half);
  ImGui::SliderFloat("##trail", &view.trail_seconds, 0.1f, 3.0f, "trail %.1f s");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::SliderFloat("##thickness", &view.bone_thickness, 0.3f, 2.5f, "bones %.2f");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("bone thickness");
  if (ImGui::Button("Frame all", ImVec2(-1.0f, 0.0f))) state.requests.frame_camera = true;
  ImGui::Checkbox("Blend panel (B)", &view.show_blend_panel);
  ImGui::SameLine(150.0f);
  if (ImGui::Button("Help (F1)", ImVec2(-1.0f, 0.0f))) view.show_help = !view.show_help;
}

void scene_panel(AppState& state) {
  const PanelLayout& l = state.view.layout;
  ImGui::SetNextWindowPos(ImVec2(l.margin, l.margin), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(l.panel_width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(l.panel_width, 0.0f),
      ImVec2(l.panel_width, ImGui::GetIO().DisplaySize.y - l.transport_height - 3.0f * l.margin));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_AlwaysAutoResize;
  if (!ImGui::Begin("Scene", nullptr, flags)) {
    ImGui::End();
    return;
  }
  ImGui::Text("kosei");
  ImGui::SameLine();
  ImGui::TextColored(dim_text(), "dance style viewer");
  ImGui::Separator();
  ImGui::TextColored(dim_text(), "PERFORMERS");
  const char* files_label = "Files... (Ctrl+O)";
  ImGui::SameLine(ImGui::GetContentRegionMax().x - ImGui::CalcTextSize(files_label).x -
                  2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::SmallButton(files_label)) state.view.show_files = !state.view.show_files;
  if (state.performers.empty()) ImGui::TextColored(dim_text(), "nothing loaded");
  for (size_t i = 0; i < state.performers.size(); ++i)
    performer_details(state.performers[i], static_cast<int>(i), state.requests);
  ImGui::Separator();
  ImGui::TextColored(dim_text(), "VIEW");
  view_section(state);
  if (!state.errors.empty()) {
    ImGui::Separator();
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.42f, 1.0f), "ERRORS");
    ImGui::PushTextWrapPos(0.0f);
    for (const std::string& e : state.errors)
      ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.58f, 1.0f), "%s", e.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  ImGui::TextColored(dim_text(), "drag orbit, shift/middle pan, wheel zoom");
  ImGui::TextColored(dim_text(), "space play, arrows step, tab panel  %5.1f ms",
                     state.stats.frame_ms);
  ImGui::End();
}

void transport_buttons(AppState& state, const PlaybackTimeline& timeline) {
  Playback& playback = state.playback;
  const ImVec2 button(34.0f, 0.0f);
  if (ImGui::Button("|<", button)) {
    playback.time = 0.0;
    playback.playing = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("<", button)) step_playback(playback, timeline, -1);
  ImGui::SameLine();
  if (ImGui::Button(playback.playing ? "Pause" : "Play", ImVec2(64.0f, 0.0f)))
    playback.playing = !playback.playing;
  ImGui::SameLine();
  if (ImGui::Button(">", button)) step_playback(playback, timeline, 1);
  ImGui::SameLine();
  if (ImGui::Button(">|", button)) {
    playback.time = timeline.duration;
    playback.playing = false;
  }
  ImGui::SameLine();
  ImGui::Checkbox("loop", &playback.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f);
  ImGui::SliderFloat("##speed", &playback.speed, 0.1f, 2.0f, "speed %.2fx");
  playback.speed = std::clamp(playback.speed, 0.05f, 4.0f);
}

// Every actor's segment boundaries (actors.h boundary_times) as small ticks in its colour on
// the time slider whose frame is lo..hi (actor i in the i-th horizontal band), placed where the
// slider's grab centre sits at that time (ImGui's slider keeps the grab 2 px plus half its width
// inside).
void segment_ticks(const AppState& state, ImVec2 lo, ImVec2 hi, double duration) {
  if (!state.analysis.result || duration <= 0.0) return;
  const float inset = 2.0f + 0.5f * ImGui::GetStyle().GrabMinSize;
  const float x0 = lo.x + inset, x1 = hi.x - inset;
  const std::vector<const Performer*> shown = actors(state);
  const int count = static_cast<int>(shown.size());
  const float band = (hi.y - lo.y) / static_cast<float>(std::max(count, 1));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int i = 0; i < count; ++i) {
    const ImU32 colour = colour_u32(shown[static_cast<size_t>(i)]->colour);
    const float top = lo.y + band * static_cast<float>(i) + 0.2f * band;
    const float bottom = lo.y + band * static_cast<float>(i + 1) - 0.2f * band;
    for (double t : boundary_times(state, *shown[static_cast<size_t>(i)])) {
      const double u = std::clamp(t / duration, 0.0, 1.0);
      const float x = std::round(x0 + static_cast<float>(u) * (x1 - x0)) + 0.5f;
      draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), colour, 1.5f);
    }
  }
}

// Every actor's ground contacts (actor_contacts.h contact_spans) as two thin translucent bars
// in its band of the time slider (lo..hi, bands as segment_ticks): the left foot's in the upper
// half, the right foot's in the lower, over the playback times where that foot is planted. At
// least a pixel wide; translucent so the slider's grab stays visible.
void contact_bars(const AppState& state, ImVec2 lo, ImVec2 hi, double duration) {
  if (!state.view.show_contacts || !state.blend.ready() || duration <= 0.0) return;
  const float inset = 2.0f + 0.5f * ImGui::GetStyle().GrabMinSize;
  const float x0 = lo.x + inset, x1 = hi.x - inset;
  const std::vector<const Performer*> shown = actors(state);
  const int count = static_cast<int>(shown.size());
  const float band = (hi.y - lo.y) / static_cast<float>(std::max(count, 1));
  auto x_at = [&](double t) {
    return x0 + static_cast<float>(std::clamp(t / duration, 0.0, 1.0)) * (x1 - x0);
  };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int i = 0; i < count; ++i) {
    const Performer& actor = *shown[static_cast<size_t>(i)];
    const ImU32 colour = colour_u32(actor.colour, 0.6f);
    const float top = lo.y + band * static_cast<float>(i) + 0.1f * band;
    const float bottom = lo.y + band * static_cast<float>(i + 1) - 0.1f * band;
    const float middle = 0.5f * (top + bottom);
    const auto feet = contact_spans(state, actor);
    for (size_t side = 0; side < 2; ++side) {
      const float y0 = side == 0 ? top : middle + 0.5f;
      const float y1 = side == 0 ? middle - 0.5f : bottom;
      for (const ContactSpan& span : feet[side]) {
        const float a = std::floor(x_at(span.start));
        const float b = std::max(a + 1.0f, std::ceil(x_at(span.end)));
        draw->AddRectFilled(ImVec2(a, y0), ImVec2(b, y1), colour);
      }
    }
  }
}

void transport_bar(AppState& state, const PlaybackTimeline& timeline) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const PanelLayout& l = state.view.layout;
  ImGui::SetNextWindowPos(ImVec2(l.margin, display.y - l.transport_height - l.margin),
                          ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display.x - 2.0f * l.margin, l.transport_height),
                           ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoScrollbar;
  if (!ImGui::Begin("Transport", nullptr, flags)) {
    ImGui::End();
    return;
  }
  ImGui::SetCursorPosY(0.5f * (l.transport_height - ImGui::GetFrameHeight()));
  transport_buttons(state, timeline);
  ImGui::SameLine();
  Playback& playback = state.playback;
  const int frame = timeline_frame(timeline, playback.time);
  char info[96];
  std::snprintf(info, sizeof info, "frame %d / %d   %.3f / %.3f s", frame + 1, timeline.frame_count,
                playback.time, timeline.duration);
  const float info_width = ImGui::CalcTextSize(info).x;
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - info_width - 16.0f));
  float t = static_cast<float>(playback.time);
  if (ImGui::SliderFloat("##time", &t, 0.0f, static_cast<float>(timeline.duration), "")) {
    playback.time = std::clamp(static_cast<double>(t), 0.0, timeline.duration);
    playback.playing = false;
  }
  contact_bars(state, ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), timeline.duration);
  segment_ticks(state, ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), timeline.duration);
  ImGui::SameLine();
  ImGui::TextUnformatted(info);
  ImGui::End();
}

// Names above the heads, in pills of the performer's colour, behind every window.
void draw_labels(const std::vector<Label>& labels, const CameraView& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (const Label& label : labels) {
    glm::vec2 at;
    if (!project_to_screen(view, label.anchor, at)) continue;
    const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    const ImVec2 lo(std::round(at.x - 0.5f * size.x - 8.0f), std::round(at.y - size.y - 6.0f));
    const ImVec2 hi(lo.x + size.x + 16.0f, lo.y + size.y + 6.0f);
    draw->AddRectFilled(lo, hi, colour_u32(glm::vec3(0.06f, 0.065f, 0.08f), 0.78f), 7.0f);
    draw->AddRect(lo, hi, colour_u32(label.colour, 0.9f), 7.0f, 0, 1.5f);
    draw->AddText(ImVec2(lo.x + 8.0f, lo.y + 3.0f), colour_u32(label.colour), label.text.c_str());
  }
}

// The analysis window between the scene panel (when shown) and the right edge, above the
// transport bar.
void graph_window(AppState& state) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const PanelLayout& l = state.view.layout;
  const float left = state.view.show_panel ? l.panel_width + 2.0f * l.margin : l.margin;
  const float height = graph_panel_height(display.y);
  const float top = display.y - l.transport_height - 2.0f * l.margin - height;
  draw_graph_panel(state, left, top, std::max(200.0f, display.x - left - l.margin), height);
}

// The blend panel along the right edge, from the top to above the graphs (or the transport bar).
void blend_window(AppState& state) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float width = blend_panel_width(display.x);
  const PanelLayout& l = state.view.layout;
  float bottom = display.y - l.transport_height - 2.0f * l.margin;
  if (state.view.show_graphs) bottom -= graph_panel_height(display.y) + l.margin;
  draw_blend_panel(state, display.x - width - l.margin, l.margin, width,
                   std::max(120.0f, bottom - l.margin));
}

}  // namespace

ScreenRegion free_view_region(const ViewOptions& view, int width, int height) {
  const float w = static_cast<float>(std::max(width, 1));
  const float h = static_cast<float>(std::max(height, 1));
  const PanelLayout& l = view.layout;
  const float left = view.show_panel ? std::min(l.panel_width + 2.0f * l.margin, 0.5f * w) : 0.0f;
  float bottom = std::min(l.transport_height + 2.0f * l.margin, 0.4f * h);
  if (view.show_graphs) bottom = std::min(bottom + graph_panel_height(h) + l.margin, 0.75f * h);
  ScreenRegion region;
  region.lo = {2.0f * left / w - 1.0f, 2.0f * bottom / h - 1.0f};
  region.hi = {1.0f, 1.0f};
  if (view.show_blend_panel)  // on a narrow window the view keeps half of what is left
    region.hi.x = std::max(0.5f * (region.lo.x + 1.0f),
                           1.0f - 2.0f * (blend_panel_width(w) + 2.0f * l.margin) / w);
  return region;
}

void draw_ui(AppState& state, const PlaybackTimeline& timeline, const std::vector<Label>& labels,
             const CameraView& view) {
  handle_shortcuts(state, timeline);
  if (state.view.show_labels) draw_labels(labels, view);
  if (state.view.show_panel) scene_panel(state);
  transport_bar(state, timeline);
  if (state.view.show_graphs) graph_window(state);
  if (state.view.show_blend_panel) blend_window(state);
  if (state.view.show_help) draw_help_window(state.view.show_help);
  draw_file_window(state, state.files);
  draw_notices(state);  // last: in front of the other windows
}

}  // namespace kosei
