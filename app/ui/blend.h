// The blend panel on the right of the viewer: the paper's figure 5 as sliders. Master sliders set
// every stop time, stop pose or style at once; a table has one row per segment of the chosen
// boundary list (its style, and the stop time and stop pose of the boundary that ends it) after
// a "start" row (the stop pose of boundary 0). Every slider shows performer 0's weight
// (ratio_edit.h) and re-synthesises the blend live while it moves; one drag is one undo step. The
// row model and the edit helpers below need no ImGui context.
#pragma once

#include <string>

#include "app/editor/app_state.h"
#include "core/synthesis/ratio_edit.h"

namespace kosei {

// Width in pixels of the blend panel on a display `display_width` pixels wide (330 to 360).
float blend_panel_width(float display_width);

// The slider bounds of one weight: [0, 1], or [kMinBlendWeight, kMaxBlendWeight] when
// `extrapolate`.
struct WeightRange {
  double lo = 0.0;
  double hi = 1.0;
};
WeightRange weight_range(bool extrapolate);

// Rows of the blend table of list `list`: row 0 is "start" (boundary 0), row s + 1 is segment s
// (and its end boundary s + 1), so there are entry_count(Style) + 1 rows.
// Precondition: 0 <= list < list_count(ratios).
int blend_row_count(const BlendRatios& ratios, int list);
// The segment a row stands for: row - 1 (-1 for the start row).
int row_segment(int row);
// The row of segment `segment` (segment + 1); -1 for a segment outside the list.
int segment_row(const BlendRatios& ratios, int list, int segment);
// The entry of `aspect` that row `row` edits, or -1 when the row has no slider of that aspect:
// style needs a segment (not the start row); stop time and stop pose edit boundary `row`, but
// only where the entry has an effect (entry_has_effect: never stop time at boundary 0).
// Precondition: 0 <= row < blend_row_count(ratios, list).
int row_entry(const BlendRatios& ratios, int list, int row, Aspect aspect);
// Every entry of the row (row_entry() >= 0) set back to the even ratio (performer 0's weight 0.5).
void reset_row(BlendRatios& ratios, int list, int row);

// The caption of a weight slider's ends for the analysed performers' `names` (at least two):
// `low` for weight 0 (performer 1, or "the others" when there are more than two) and `high` for
// weight 1 (performer 0).
struct WeightCaption {
  std::string low;
  std::string high;
};
WeightCaption weight_caption(const std::vector<std::string>& names);

// Why the blend cannot be edited, for a panel line ("" when state.blend.ready()): fewer than two
// performers, the analysis running, the analysis failing, or the synthesis failing.
std::string blend_not_ready_reason(const AppState& state);

// Moves the blend to `ratios` (BlendEditor::set_ratios); a failure is kept in
// state.blend_view.error, success clears it. Returns whether it succeeded.
bool apply_blend_ratios(AppState& state, const BlendRatios& ratios);
// One undoable change outside a drag (a reset button, a menu): checkpoint, apply, and drop the
// checkpoint when nothing changed. Returns whether the ratios were applied.
bool apply_blend_edit(AppState& state, const BlendRatios& ratios);
// Undo / redo of the blend's ratio edits (Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y, the panel's buttons);
// clears state.blend_view.error when they move. Return whether there was a step.
bool undo_blend_edit(AppState& state);
bool redo_blend_edit(AppState& state);

// Draws the panel at (x, y) of `width` x `height` pixels while the caller shows it; edits the
// blend through the BlendEditor (checkpoint on grab, live set_ratios, discard an unchanged step on
// release), state.blend_view (list, extrapolate, error) and state.analysis.hovered_segment (a
// hovered row; call after the graphs so that both ways work). Call between UiContext begin and
// end.
void draw_blend_panel(AppState& state, float x, float y, float width, float height);

}  // namespace kosei
