#include "app/editor/blend_editor.h"

#include <algorithm>
#include <chrono>

#include "app/editor/incremental_cleanup.h"
#include "core/contacts/blend_cleanup.h"
#include "core/contacts/blend_contacts.h"
#include "core/contacts/foot_cleanup.h"
#include "core/synthesis/ratio_edit.h"

namespace kosei {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

BlendRatios without_style(BlendRatios ratios) {
  ratios.style_gain = 0.0;
  return ratios;
}

}  // namespace

// What refresh_contacts() compares against after an update.
struct BlendEditor::Previous {
  std::vector<std::vector<double>> boundary_frames;  // per list
  BlendRatios ratios;
  int frame_count = 0;
  std::optional<GroundContacts> contacts;
};

Status BlendEditor::adopt(std::shared_ptr<const Analysis> analysis,
                          const std::optional<BlendRatios>& wanted) {
  const auto start = Clock::now();
  Result<RatioShape> shape = ratio_shape(*analysis);
  if (!shape) {
    clear();
    return shape.error();
  }
  BlendRatios ratios = even_ratios(*shape);
  const bool same_shape = ready() && shape_ == *shape;
  if (wanted && validate_ratios(*wanted, *shape).ok())
    ratios = *wanted;
  else if (same_shape)
    ratios = ratios_;
  Result<Synthesiser> synth = Synthesiser::create(*analysis, ratios);
  Result<Synthesiser> ghost =
      synth ? Synthesiser::create(*analysis, without_style(ratios)) : synth.error();
  if (!synth || !ghost) {
    clear();
    return !synth ? synth.error() : ghost.error();
  }
  if (!same_shape) {
    undo_.clear();
    redo_.clear();
  }
  analysis_ = std::move(analysis);
  synth_.emplace(std::move(synth).value());
  ghost_.emplace(std::move(ghost).value());
  ratios_ = std::move(ratios);
  shape_ = std::move(shape).value();
  const auto contacts_start = Clock::now();
  Result<std::vector<GroundContacts>> contacts = kosei::performer_contacts(*analysis_);
  performer_contacts_ = contacts ? std::move(contacts).value() : std::vector<GroundContacts>{};
  contact_error_ = contacts ? "" : "ground contacts: " + contacts.error().what();
  refresh_contacts(nullptr);
  last_contact_ms_ = ms_since(contacts_start);  // the performers' detection included
  last_update_ms_ = ms_since(start);
  ++revision_;
  return Ok{};
}

void BlendEditor::clear() {
  synth_.reset();
  ghost_.reset();
  analysis_.reset();
  ratios_ = {};
  shape_ = {};
  undo_.clear();
  redo_.clear();
  performer_contacts_.clear();
  contacts_.reset();
  contact_error_.clear();
  drop_cleaned();
  ++revision_;
}

Status BlendEditor::set_ratios(const BlendRatios& ratios) {
  if (!ready()) return Error{"", 0, "no blend: the analysis has not finished"};
  if (ratios == ratios_) return Ok{};
  const auto start = Clock::now();
  Previous before{{}, ratios_, synth_->motion().frame_count, std::move(contacts_)};
  for (size_t l = 0; l < synth_->setup().lists.size(); ++l)
    before.boundary_frames.push_back(synth_->boundary_frames(static_cast<int>(l)));
  contacts_.reset();
  if (Status s = synth_->update(ratios); !s) {
    contacts_ = std::move(before.contacts);
    return s;
  }
  // The ghost takes the same stop times and poses; validated above, so it cannot fail.
  if (Status s = ghost_->update(without_style(ratios)); !s) return s;
  ratios_ = ratios;
  refresh_contacts(&before);
  last_update_ms_ = ms_since(start);
  ++revision_;
  return Ok{};
}

void BlendEditor::set_contact_cleanup(bool on) {
  if (on == cleanup_) return;
  cleanup_ = on;
  if (!ready() || !contacts_) return;
  const auto start = Clock::now();
  if (on)
    clean_all();
  else
    drop_cleaned();
  last_contact_ms_ = ms_since(start);
  if (!on || cleaned_valid_) ++revision_;
}

void BlendEditor::refresh_contacts(const Previous* before) {
  const auto start = Clock::now();
  last_cleaned_frames_ = 0;
  last_contact_ms_ = 0.0;
  if (performer_contacts_.empty()) {
    contacts_.reset();
    drop_cleaned();
    return;
  }
  Result<GroundContacts> contacts = blend_contacts(*analysis_, *synth_, performer_contacts_);
  if (!contacts) {
    contact_error_ = "ground contacts of the blend: " + contacts.error().what();
    contacts_.reset();
    drop_cleaned();
    return;
  }
  contact_error_.clear();
  contacts_.emplace(std::move(contacts).value());
  const int n = synth_->motion().frame_count;
  // The clean-up's strength fades near a performer (blend_cleanup.h) and changes every cleaned
  // frame when it changes: then the whole blend is cleaned again.
  const bool incremental =
      cleanup_ && cleaned_valid_ && before != nullptr && before->contacts &&
      before->frame_count == n && same_contact_levels(*before->contacts, *contacts_) &&
      blend_cleanup_strength(before->ratios) == blend_cleanup_strength(ratios_);
  if (!cleanup_) {
    drop_cleaned();
  } else if (!incremental) {
    clean_all();
  } else {
    FrameRange dirty = changed_blend_frames(before->boundary_frames, before->ratios, *synth_);
    const FrameRange flags = changed_contact_frames(*before->contacts, *contacts_);
    if (!flags.empty()) dirty.add(flags.first, flags.last);
    const int window = cleanup_window_frames({}, synth_->motion().fps());
    const FrameRange range =
        affected_cleaned_frames(dirty, *before->contacts, *contacts_, window, n);
    if (!range.empty()) clean_range(range.first, range.last);
  }
  last_contact_ms_ = ms_since(start);
}

void BlendEditor::clean_all() {
  cleaned_ = synth_->motion();
  const BodyMap& map = analysis_->performers[static_cast<size_t>(analysis_->reference)].map;
  CleanupOptions options;
  options.strength = blend_cleanup_strength(ratios_);
  Result<CleanupStats> stats = clean_foot_contacts(cleaned_, map, *contacts_, options);
  cleaned_valid_ = stats.ok();
  if (!stats) contact_error_ = "foot clean-up: " + stats.error().what();
  last_cleaned_frames_ = cleaned_.frame_count;
}

void BlendEditor::clean_range(int lo, int hi) {
  const Motion& raw = synth_->motion();
  const int n = raw.frame_count;
  const int window = cleanup_window_frames({}, raw.fps());
  const FrameRange range{lo, hi};
  const FrameRange reads = cleanup_reads(range, *contacts_, window, n);
  // The clean-up reads raw frames: put them into cleaned_ where it reads, keeping the cleaned
  // frames outside the range aside and back afterwards.
  if (scratch_.frame_count != n || scratch_.joint_count() != raw.joint_count()) scratch_ = raw;
  const FrameRange below{reads.first, lo - 1}, above{hi + 1, reads.last};
  copy_frames(cleaned_, scratch_, below);
  copy_frames(cleaned_, scratch_, above);
  copy_frames(raw, cleaned_, reads);
  CleanupOptions options;
  options.strength = blend_cleanup_strength(ratios_);
  options.first_frame = lo;
  options.last_frame = hi;
  const BodyMap& map = analysis_->performers[static_cast<size_t>(analysis_->reference)].map;
  Result<CleanupStats> stats = clean_foot_contacts(cleaned_, map, *contacts_, options);
  copy_frames(scratch_, cleaned_, below);
  copy_frames(scratch_, cleaned_, above);
  cleaned_valid_ = stats.ok();
  if (!stats) contact_error_ = "foot clean-up: " + stats.error().what();
  last_cleaned_frames_ = hi - lo + 1;
}

double BlendEditor::performer_frame(int k, double blend_frame) const {
  const std::vector<double>& e = synth_->boundary_frames(0);
  const CorrespondingBoundaries& list = synth_->setup().lists[0];
  const int K = list.performers;
  const double t = std::clamp(blend_frame, e.front(), e.back());
  // The last boundary at or before t (segments of zero length are skipped over).
  const auto it = std::upper_bound(e.begin(), e.end(), t);
  const int s = std::clamp(static_cast<int>(it - e.begin()) - 1, 0, static_cast<int>(e.size()) - 2);
  const double f0 = list.frames[static_cast<size_t>(s * K + k)];
  const double f1 = list.frames[static_cast<size_t>((s + 1) * K + k)];
  const double length = e[static_cast<size_t>(s) + 1] - e[static_cast<size_t>(s)];
  const double u = length > 0.0 ? (t - e[static_cast<size_t>(s)]) / length : 1.0;
  return f0 + u * (f1 - f0);
}

void BlendEditor::checkpoint() {
  if (!ready()) return;
  if (undo_.empty() || !(undo_.back() == ratios_)) undo_.push_back(ratios_);
  if (undo_.size() > kHistoryLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

void BlendEditor::discard_unchanged_checkpoint() {
  if (!undo_.empty() && undo_.back() == ratios_) undo_.pop_back();
}

bool BlendEditor::undo() {
  if (!ready() || undo_.empty()) return false;
  BlendRatios target = undo_.back();
  const BlendRatios current = ratios_;
  if (!set_ratios(target)) return false;
  undo_.pop_back();
  redo_.push_back(current);
  return true;
}

bool BlendEditor::redo() {
  if (!ready() || redo_.empty()) return false;
  BlendRatios target = redo_.back();
  const BlendRatios current = ratios_;
  if (!set_ratios(target)) return false;
  redo_.pop_back();
  undo_.push_back(current);
  return true;
}

}  // namespace kosei
