#include "app/blend_editor.h"

#include <algorithm>
#include <chrono>

#include "app/ratio_edit.h"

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
  if (wanted && validate_ratios(*wanted, *shape).empty())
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
  ++revision_;
}

Status BlendEditor::set_ratios(const BlendRatios& ratios) {
  if (!ready()) return Error{"", 0, "no blend: the analysis has not finished"};
  if (ratios == ratios_) return Ok{};
  const auto start = Clock::now();
  if (Status s = synth_->update(ratios); !s) return s;
  // The ghost takes the same stop times and poses; validated above, so it cannot fail.
  if (Status s = ghost_->update(without_style(ratios)); !s) return s;
  ratios_ = ratios;
  last_update_ms_ = ms_since(start);
  ++revision_;
  return Ok{};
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
