// The blend the user edits (the paper's section 4.4, interactively): the Synthesiser of the latest
// analysis kept up to date under ratio changes, the blend's ghost (its basic motion: the same
// ratios with style gain 0, the paper's figure 9), the alignment that lets the originals follow
// the blend, and the undo/redo history of ratio edits. No GL, no ImGui: the UI, the headless
// script and the tests call the same functions.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/analysis.h"
#include "core/blend_ratios.h"
#include "core/result.h"
#include "core/synthesis.h"

namespace kosei {

class BlendEditor {
 public:
  // Adopts a newly finished analysis and synthesises its blend: `wanted` when given and it fits
  // the analysis's shape (a loaded session), else the current ratios when they fit (the user
  // re-ran the analysis with other options and the segment count did not change), else
  // even_ratios(). The history is kept when the shape did not change, cleared otherwise. Errors:
  // synthesis errors (the editor is then empty).
  Status adopt(std::shared_ptr<const Analysis> analysis,
               const std::optional<BlendRatios>& wanted = std::nullopt);
  // Forgets the analysis and the blend (performers changed).
  void clear();

  bool ready() const { return synth_.has_value(); }
  // The adopted analysis (null when not ready).
  const std::shared_ptr<const Analysis>& analysis() const { return analysis_; }
  // The current ratios (valid when ready()).
  const BlendRatios& ratios() const { return ratios_; }
  const RatioShape& shape() const { return shape_; }

  // Moves the blend and its ghost to `ratios` incrementally (Synthesiser::update) and times it.
  // Does not touch the history (call checkpoint() first for an undoable edit). Errors:
  // not ready, or validate_ratios()'s message; the blend is then unchanged.
  Status set_ratios(const BlendRatios& ratios);

  // The blend and its ghost. Preconditions: ready().
  const Motion& motion() const { return synth_->motion(); }
  const Motion& ghost() const { return ghost_->motion(); }
  const Synthesiser& synthesiser() const { return *synth_; }

  // Performer k's frame (fractional, in its prepared motion at the analysis frame rate, i.e. its
  // seconds are x / analysis()->fps) that corresponds to blend frame `blend_frame`: in the body's
  // segment s holding it, at the same fraction of the segment, x_k = f_k,s + u (f_k,s+1 - f_k,s)
  // (the time warp of the synthesis). Clamped to the blend's ends. Preconditions: ready(),
  // 0 <= k < performer count. With every ratio on performer k it returns blend_frame.
  double performer_frame(int k, double blend_frame) const;

  // Increases whenever the blend's motion changes (adopt, set_ratios, undo, redo, clear), so that
  // views can tell when to refresh.
  long revision() const { return revision_; }

  // Milliseconds the last set_ratios() or adopt() spent synthesising (blend and ghost).
  double last_update_ms() const { return last_update_ms_; }

  // --- History --------------------------------------------------------------------------------
  // Records the current ratios as an undo step (call before an edit starts: a slider grabbed, a
  // script command) and clears the redo steps. Consecutive checkpoints of equal ratios are merged.
  void checkpoint();
  // Drops the last checkpoint when the ratios are still what it recorded (a grabbed slider that
  // was released without change).
  void discard_unchanged_checkpoint();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // Back to the ratios of the last checkpoint (the current ones become a redo step). Returns false
  // when there is nothing to undo.
  bool undo();
  // Forward again. Returns false when there is nothing to redo.
  bool redo();
  static constexpr size_t kHistoryLimit = 256;

 private:
  std::shared_ptr<const Analysis> analysis_;
  std::optional<Synthesiser> synth_;
  std::optional<Synthesiser> ghost_;
  BlendRatios ratios_;
  RatioShape shape_;
  std::vector<BlendRatios> undo_, redo_;
  double last_update_ms_ = 0.0;
  long revision_ = 0;
};

}  // namespace kosei
