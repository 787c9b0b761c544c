// The blend the user edits (the paper's section 4.4, interactively): the Synthesiser of the latest
// analysis kept up to date under ratio changes, the blend's ghost (its basic motion: the same
// ratios with style gain 0, the paper's figure 9), the alignment that lets the originals follow
// the blend, the undo/redo history of ratio edits, and the ground contacts: the performers'
// (core/contacts/ground_contact.h), the blend's (core/contacts/blend_contacts.h) and the blend with
// its feet pinned during them (core/contacts/foot_cleanup.h, "the clean-up", on by default). No GL,
// no ImGui: the UI, the headless script and the tests call the same functions.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/base/result.h"
#include "core/contacts/ground_contact.h"
#include "core/synthesis/blend_ratios.h"
#include "core/synthesis/synthesis.h"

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

  // The blend as the user sees and exports it: the cleaned blend when the clean-up is on and
  // succeeded, else the synthesiser's output (raw_motion()). The clean-up fades out towards a
  // single performer as clean_blend() does (core/contacts/blend_cleanup.h: every ratio on performer
  // k shows k's prepared motion, and nothing jumps when a slider leaves it), so this is what
  // kosei-cli blend exports for the same ratios. Preconditions: ready().
  const Motion& motion() const { return cleaned_valid_ ? cleaned_ : synth_->motion(); }
  // The synthesiser's output, before the clean-up. Preconditions: ready().
  const Motion& raw_motion() const { return synth_->motion(); }
  // The blend's basic motion (never cleaned). Preconditions: ready().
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

  // --- Ground contacts ------------------------------------------------------------------------
  // Every performer's contacts on its prepared motion (frames at the analysis frame rate), found
  // when an analysis is adopted; empty when not ready or when detection failed.
  const std::vector<GroundContacts>& performer_contacts() const { return performer_contacts_; }
  // The contacts of the current blend (blend frames), kept up to date under every change; null
  // when not ready or when detection failed.
  const GroundContacts* contacts() const { return contacts_ ? &*contacts_ : nullptr; }
  // The last contact detection or clean-up error ("" = none), e.g. a skeleton without feet. The
  // blend then stays usable, uncleaned.
  const std::string& contact_error() const { return contact_error_; }
  // Whether the clean-up is wanted (default on; kept across analyses).
  bool contact_cleanup() const { return cleanup_; }
  // True when motion() is the cleaned blend.
  bool cleaned() const { return cleaned_valid_; }
  // Turns the clean-up on or off; bumps revision() when that changes motion().
  void set_contact_cleanup(bool on);
  // Milliseconds the last adopt(), set_ratios() or set_contact_cleanup() spent on contacts: the
  // blend's contacts and clean-up, and for adopt() the performers' detection too (included in
  // last_update_ms() for adopt() and set_ratios()); and the frames it re-cleaned (set_ratios()
  // cleans only the frames an edit can change, see app/editor/incremental_cleanup.h).
  double last_contact_ms() const { return last_contact_ms_; }
  int last_cleaned_frames() const { return last_cleaned_frames_; }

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
  // The blend's contacts and clean-up after the synthesiser changed. `before` is the state before
  // an update (null: after adopt, recompute everything).
  struct Previous;
  void refresh_contacts(const Previous* before);
  // Cleans every frame of the blend into cleaned_.
  void clean_all();
  // Cleans frames [lo, hi] of cleaned_ again (cleaned_ clean elsewhere).
  void clean_range(int lo, int hi);
  void drop_cleaned() { cleaned_valid_ = false; }

  std::shared_ptr<const Analysis> analysis_;
  std::optional<Synthesiser> synth_;
  std::optional<Synthesiser> ghost_;
  BlendRatios ratios_;
  RatioShape shape_;
  std::vector<BlendRatios> undo_, redo_;
  double last_update_ms_ = 0.0;
  long revision_ = 0;
  std::vector<GroundContacts> performer_contacts_;
  std::optional<GroundContacts> contacts_;
  std::string contact_error_;
  bool cleanup_ = true;
  bool cleaned_valid_ = false;
  Motion cleaned_;
  Motion scratch_;  // frames of cleaned_ kept aside during clean_range()
  double last_contact_ms_ = 0.0;
  int last_cleaned_frames_ = 0;
};

}  // namespace kosei
