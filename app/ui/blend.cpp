#include "app/ui/blend.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/ui/palette.h"
#include "core/analysis/analysis.h"
#include "core/contacts/blend_cleanup.h"

namespace kosei {

float blend_panel_width(float display_width) {
  return std::clamp(0.26f * display_width, 330.0f, 360.0f);
}

WeightRange weight_range(bool extrapolate) {
  if (extrapolate) return {kMinBlendWeight, kMaxBlendWeight};
  return {0.0, 1.0};
}

int blend_row_count(const BlendRatios& ratios, int list) {
  return entry_count(ratios, list, Aspect::Style) + 1;
}

int row_segment(int row) {
  return row - 1;
}

int segment_row(const BlendRatios& ratios, int list, int segment) {
  if (segment < 0 || segment >= entry_count(ratios, list, Aspect::Style)) return -1;
  return segment + 1;
}

int row_entry(const BlendRatios& ratios, int list, int row, Aspect aspect) {
  if (aspect == Aspect::Style) return row_segment(row);
  return entry_has_effect(ratios, list, aspect, row) ? row : -1;
}

void reset_row(BlendRatios& ratios, int list, int row) {
  for (Aspect aspect : kAspects) {
    const int entry = row_entry(ratios, list, row, aspect);
    if (entry >= 0) set_ratio_value(ratios, list, aspect, entry, 0.5);
  }
}

WeightCaption weight_caption(const std::vector<std::string>& names) {
  WeightCaption caption;
  if (names.size() < 2) return caption;
  caption.high = names[0];
  caption.low = names.size() == 2 ? names[1] : "the others";
  return caption;
}

std::string blend_not_ready_reason(const AppState& state) {
  if (state.blend.ready()) return "";
  if (state.performers.size() < 2) return "the blend needs at least two performers";
  const AnalysisView& a = state.analysis;
  if (a.status.running) return "analysing... the sliders appear when the analysis finishes";
  if (!a.status.error.empty()) return "the analysis failed: " + a.status.error;
  if (!state.blend_view.error.empty()) return "the blend failed: " + state.blend_view.error;
  if (a.result) return "the blend is being prepared";
  return "waiting for the analysis";
}

bool apply_blend_ratios(AppState& state, const BlendRatios& ratios) {
  const Status status = state.blend.set_ratios(ratios);
  if (!status) {
    state.blend_view.error = status.error().message;
    return false;
  }
  state.blend_view.error.clear();
  return true;
}

bool apply_blend_edit(AppState& state, const BlendRatios& ratios) {
  state.blend.checkpoint();
  const bool applied = apply_blend_ratios(state, ratios);
  state.blend.discard_unchanged_checkpoint();
  return applied;
}

bool undo_blend_edit(AppState& state) {
  if (!state.blend.undo()) return false;
  state.blend_view.error.clear();
  return true;
}

bool redo_blend_edit(AppState& state) {
  if (!state.blend.redo()) return false;
  state.blend_view.error.clear();
  return true;
}

namespace {

using palette::dim_text;
using palette::kErrorText;
constexpr float kLabelColumn = 70.0f;

// What the sliders edit: the list shown, the bounds, the names at either end.
struct PanelContext {
  int list = 0;
  WeightRange range;
  WeightCaption caption;
};

// A slider that edits the blend: the undo step is recorded at the first change of a drag (so a
// click without change leaves the history alone), the blend follows every change (live
// re-synthesis), and a release without net change drops the step. Ctrl+click types a value, which
// takes the same path. `apply` writes value v into a copy of the ratios. NaN shows as `mixed`.
template <typename Apply>
void edit_slider(AppState& state, const char* id, double current, WeightRange range,
                 const char* format, const char* mixed, Apply apply) {
  const bool is_mixed = std::isnan(current);
  const ImGuiID key = ImGui::GetID(id);  // the slider's id: the drag's state
  float v =
      is_mixed ? static_cast<float>(0.5 * (range.lo + range.hi)) : static_cast<float>(current);
  const bool changed =
      ImGui::SliderFloat(id, &v, static_cast<float>(range.lo), static_cast<float>(range.hi),
                         is_mixed ? mixed : format, ImGuiSliderFlags_AlwaysClamp);
  ImGuiStorage* storage = ImGui::GetStateStorage();
  if (ImGui::IsItemActivated()) storage->SetBool(key, false);  // a drag that starts now
  if (changed && state.blend.ready()) {
    if (!storage->GetBool(key)) {
      state.blend.checkpoint();
      storage->SetBool(key, true);
    }
    BlendRatios ratios = state.blend.ratios();
    apply(ratios, static_cast<double>(v));
    apply_blend_ratios(state, ratios);
  }
  if (ImGui::IsItemDeactivated() && storage->GetBool(key)) {
    state.blend.discard_unchanged_checkpoint();
    storage->SetBool(key, false);
  }
}

// Right-click on the last item: reset its row.
void row_menu(AppState& state, const PanelContext& ctx, int row) {
  if (!ImGui::BeginPopupContextItem()) return;
  if (ImGui::MenuItem(row == 0 ? "reset start" : "reset segment to even")) {
    BlendRatios ratios = state.blend.ratios();
    reset_row(ratios, ctx.list, row);
    apply_blend_edit(state, ratios);
  }
  ImGui::EndPopup();
}

constexpr const char* kHelp =
    "Each slider is the first performer's weight (0 = the other performer, 1 = the first; "
    "outside 0..1 with extrapolate). Drag to edit: the blend follows live and one drag is one "
    "undo step (Ctrl+Z, Ctrl+Shift+Z). Ctrl+click a slider to type a value. Right-click a row to "
    "reset it. The 'all' row sets a whole column (in every list; blank = mixed). Hover a row to "
    "shade its segment in the graphs, and the other way round.";

void help_marker(const char* text) {
  ImGui::TextDisabled("(?)");
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 22.0f);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// "0 = B" on the left, "A = 1" on the right (what the weights mean), the help marker between.
void caption_line(const PanelContext& ctx) {
  char low[96], high[96];
  std::snprintf(low, sizeof low, "0 = %s", ctx.caption.low.c_str());
  std::snprintf(high, sizeof high, "%s = 1", ctx.caption.high.c_str());
  ImGui::TextColored(dim_text(), "%s", low);
  ImGui::SameLine();
  help_marker(kHelp);
  const float right = ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(high).x;
  ImGui::SameLine(std::max(right, ImGui::GetCursorPosX() + 8.0f));
  ImGui::TextColored(dim_text(), "%s", high);
}

void history_buttons(AppState& state) {
  if (ImGui::Button("Reset")) apply_blend_edit(state, even_ratios(state.blend.shape()));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("every ratio even, style gain 1 (undoable)");
  ImGui::SameLine();
  ImGui::BeginDisabled(!state.blend.can_undo());
  if (ImGui::Button("Undo")) undo_blend_edit(state);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Z");
  ImGui::SameLine();
  ImGui::BeginDisabled(!state.blend.can_redo());
  if (ImGui::Button("Redo")) redo_blend_edit(state);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Ctrl+Shift+Z or Ctrl+Y");
}

void list_combo(AppState& state, PanelContext& ctx) {
  const int count = list_count(state.blend.ratios());
  if (count <= 1) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##list", list_label(ctx.list).c_str())) {
    for (int list = 0; list < count; ++list)
      if (ImGui::Selectable(list_label(list).c_str(), list == ctx.list))
        state.blend_view.list = ctx.list = list;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the boundary list shown in the table");
}

void gain_line(AppState& state) {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 110.0f);
  edit_slider(state, "##gain", state.blend.ratios().style_gain, {kMinStyleGain, kMaxStyleGain},
              "style gain %.2f", "", [](BlendRatios& r, double v) { r.style_gain = v; });
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("0 = basic motion only, 1 = as blended, above 1 exaggerated");
  ImGui::SameLine();
  ImGui::Checkbox("extrapolate", &state.blend_view.extrapolate);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("sliders reach %.0f .. %.0f (beyond either performer)", kMinBlendWeight,
                      kMaxBlendWeight);
}

// The clean-up toggle (BlendEditor::set_contact_cleanup), and why it cannot clean when it cannot.
void cleanup_line(AppState& state) {
  bool on = state.blend.contact_cleanup();
  if (ImGui::Checkbox("Foot clean-up", &on)) state.blend.set_contact_cleanup(on);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "pin each foot during its ground contacts (no sliding, no floor penetration); the "
        "exported blend is what you see");
  const double strength = blend_cleanup_strength(state.blend.ratios());
  if (on && strength < 1.0) {
    ImGui::SameLine();
    ImGui::TextColored(dim_text(), "faded to %.0f%%", 100.0 * strength);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "the clean-up fades out near a single performer (whole from %.2f away), so every "
          "ratio on one performer is that performer as captured and nothing jumps when a "
          "slider leaves it",
          kCleanupFadeDistance);
  }
  const std::string& error = state.blend.contact_error();
  if (error.empty()) return;
  ImGui::SameLine();
  ImGui::TextColored(kErrorText, "unavailable");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", error.c_str());
}

// The row label (segment number and duration; the frame range in its tooltip), as a selectable
// so that it takes the row's context menu.
void row_label(const AppState& state, int row) {
  const std::vector<double>& bounds =
      state.blend.synthesiser().boundary_frames(state.blend_view.list);
  const double fps = state.blend.motion().fps();
  char label[48];
  if (row == 0) {
    std::snprintf(label, sizeof label, "start");
  } else {
    const double duration =
        (bounds[static_cast<size_t>(row)] - bounds[static_cast<size_t>(row) - 1]);
    std::snprintf(label, sizeof label, "%d  %.2fs", row, fps > 0.0 ? duration / fps : 0.0);
  }
  ImGui::Selectable(label, false, ImGuiSelectableFlags_AllowItemOverlap);
  if (!ImGui::IsItemHovered()) return;
  if (row == 0) {
    ImGui::SetTooltip("the first pose (boundary 0)");
    return;
  }
  const double a = bounds[static_cast<size_t>(row) - 1], b = bounds[static_cast<size_t>(row)];
  ImGui::SetTooltip(
      "segment %d: blend frames %.1f - %.1f\n%.2f - %.2f s (%.2f s)\n"
      "right-click: reset the row",
      row, a, b, a / fps, b / fps, (b - a) / fps);
}

// One slider cell of the table (empty when the row has no such entry).
void entry_cell(AppState& state, const PanelContext& ctx, int row, Aspect aspect) {
  const int entry = row_entry(state.blend.ratios(), ctx.list, row, aspect);
  if (entry < 0) return;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::PushID(static_cast<int>(aspect));
  edit_slider(state, "##v", ratio_value(state.blend.ratios(), ctx.list, aspect, entry), ctx.range,
              "%.2f", "", [&ctx, aspect, entry](BlendRatios& r, double v) {
                set_ratio_value(r, ctx.list, aspect, entry, v);
              });
  ImGui::PopID();
  row_menu(state, ctx, row);
}

// The master row: every entry of an aspect (in every list) at once.
void master_row(AppState& state, const PanelContext& ctx) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("all");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("sets every entry of the column, in every list\n(blank = mixed values)");
  for (Aspect aspect : {Aspect::Style, Aspect::StopTime, Aspect::StopPose}) {
    ImGui::TableNextColumn();
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::PushID(static_cast<int>(aspect));
    edit_slider(state, "##all", aspect_value(state.blend.ratios(), aspect), ctx.range, "%.2f",
                "mixed", [aspect](BlendRatios& r, double v) { set_aspect_value(r, aspect, v); });
    ImGui::PopID();
  }
}

// Whether the mouse is over the table row that starts at screen height `top`.
bool mouse_over_row(float top) {
  const float pad = ImGui::GetStyle().CellPadding.y;
  const float mouse = ImGui::GetIO().MousePos.y;
  return ImGui::IsWindowHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem) &&
         mouse >= top - pad && mouse < top + ImGui::GetFrameHeight() + pad;
}

// Row `row` of the table, highlighted when `shared` (the graphs' hovered segment) or under the
// mouse; returns whether the mouse is over it or one of its sliders is held.
bool segment_row_cells(AppState& state, const PanelContext& ctx, int row, bool shared) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  const bool over = mouse_over_row(ImGui::GetCursorScreenPos().y);
  if (shared || over) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, palette::kAccentFaint);
  ImGui::PushID(row);
  ImGui::AlignTextToFramePadding();
  row_label(state, row);
  if (shared && !ImGui::IsWindowHovered() && !ImGui::IsItemVisible()) ImGui::SetScrollHereY();
  row_menu(state, ctx, row);
  bool active = false;
  for (Aspect aspect : {Aspect::Style, Aspect::StopTime, Aspect::StopPose}) {
    ImGui::TableNextColumn();
    entry_cell(state, ctx, row, aspect);
    active = active || ImGui::IsItemActive();
  }
  ImGui::PopID();
  return over || active;
}

void column_header(const char* label, const char* tooltip) {
  ImGui::TableNextColumn();
  ImGui::TableHeader(label);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
}

void ratio_table(AppState& state, const PanelContext& ctx, float height) {
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_PadOuterX;
  if (!ImGui::BeginTable("ratios", 4, flags, ImVec2(0.0f, height))) return;
  ImGui::TableSetupScrollFreeze(0, 2);
  ImGui::TableSetupColumn("segment", ImGuiTableColumnFlags_WidthFixed, kLabelColumn);
  ImGui::TableSetupColumn("style", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("stop time", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("stop pose", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  column_header("segment", "segment number and duration; hover for its frames");
  column_header("style", "whose style the segment has");
  column_header("stop time", "when the segment ends (its end boundary)");
  column_header("stop pose", "the pose where the segment ends (its end boundary)");
  master_row(state, ctx);
  const BlendRatios& ratios = state.blend.ratios();
  const int hovered_row =
      ctx.list == 0 ? segment_row(ratios, 0, state.analysis.hovered_segment) : -1;
  int hovered = -1;
  for (int row = 0; row < blend_row_count(state.blend.ratios(), ctx.list); ++row)
    if (segment_row_cells(state, ctx, row, row == hovered_row && row > 0)) hovered = row;
  ImGui::EndTable();
  // The graphs show the body's segments: only its rows shade them.
  if (ctx.list == 0 && hovered > 0)
    state.analysis.hovered_segment = row_segment(hovered);
  else if (!state.view.show_graphs && ImGui::IsWindowHovered())
    state.analysis.hovered_segment = -1;
}

void footer(const AppState& state) {
  const Motion& m = state.blend.motion();
  ImGui::TextColored(dim_text(), "synthesis %.1f ms (contacts %.1f)   blend %d fr",
                     state.blend.last_update_ms(), state.blend.last_contact_ms(), m.frame_count);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the last edit's re-synthesis, of which the ground contacts and foot "
        "clean-up; the blend lasts %.2f s",
        m.duration());
}

std::vector<std::string> performer_names(const AppState& state) {
  std::vector<std::string> names;
  for (const PerformerAnalysis& p : state.blend.analysis()->performers) names.push_back(p.name);
  return names;
}

void panel_contents(AppState& state, float height) {
  PanelContext ctx;
  ctx.list = std::clamp(state.blend_view.list, 0, list_count(state.blend.ratios()) - 1);
  state.blend_view.list = ctx.list;
  ctx.range = weight_range(state.blend_view.extrapolate);
  ctx.caption = weight_caption(performer_names(state));
  caption_line(ctx);
  gain_line(state);
  cleanup_line(state);
  history_buttons(state);
  list_combo(state, ctx);
  if (!state.blend_view.error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorText, "%s", state.blend_view.error.c_str());
    ImGui::PopTextWrapPos();
  }
  const float footer_height = ImGui::GetTextLineHeightWithSpacing();
  const float table_height = std::max(
      ImGui::GetFrameHeight() * 3.0f,
      height - (ImGui::GetCursorPosY() + footer_height + ImGui::GetStyle().WindowPadding.y));
  ratio_table(state, ctx, table_height);
  footer(state);
}

}  // namespace

void draw_blend_panel(AppState& state, float x, float y, float width, float height) {
  const std::string reason = blend_not_ready_reason(state);
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
  // Not ready: only as high as the line that says why.
  ImGui::SetNextWindowSize(ImVec2(width, reason.empty() ? height : 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f), ImVec2(width, height));
  ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                           ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                           ImGuiWindowFlags_NoScrollbar;
  if (!reason.empty()) flags |= ImGuiWindowFlags_AlwaysAutoResize;
  if (!ImGui::Begin("Blend", nullptr, flags)) {
    ImGui::End();
    return;
  }
  ImGui::PushStyleVar(ImGuiStyleVar_GrabMinSize, 4.0f);  // thin grabs: the values stay legible
  if (!reason.empty()) {
    ImGui::TextUnformatted("blend");
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    const bool failed = !state.analysis.status.error.empty() || !state.blend_view.error.empty();
    ImGui::TextColored(failed ? kErrorText : dim_text(), "%s", reason.c_str());
    ImGui::PopTextWrapPos();
  } else {
    panel_contents(state, height);
  }
  ImGui::PopStyleVar();
  ImGui::End();
}

}  // namespace kosei
