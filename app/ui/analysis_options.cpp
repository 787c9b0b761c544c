#include "app/ui/analysis_options.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/analysis/analysis.h"

namespace kosei {

namespace {

const char* spinner() {
  static constexpr const char* kFrames[] = {"|", "/", "-", "\\"};
  return kFrames[static_cast<int>(ImGui::GetTime() * 8.0) % 4];
}

void status_line(const AppState& state) {
  const AnalysisView& v = state.analysis;
  if (v.status.running) {
    char text[64];
    std::snprintf(text, sizeof text, "%s analysing %.1f s", spinner(), v.status.elapsed_s);
    ImGui::ProgressBar(static_cast<float>(v.status.progress), ImVec2(180.0f, 0.0f), text);
  } else if (!v.status.error.empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.46f, 1.0f), "analysis failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.status.error.c_str());
  } else if (v.result) {
    ImGui::TextDisabled("analysed in %.2f s%s", v.status.elapsed_s,
                        v.status.warnings.empty() ? "" : " (warnings)");
    if (!v.status.warnings.empty() && ImGui::IsItemHovered()) {
      std::string all;
      for (const std::string& w : v.status.warnings) all += w + "\n";
      ImGui::SetTooltip("%s", all.c_str());
    }
  } else if (state.performers.size() < 2) {
    ImGui::TextDisabled("the analysis needs two performers");
  }
}

// One effector (the paper: left hand), or per part: every limb segmented from its own.
void effector_combo(AnalysisSettings& s) {
  constexpr const char* kPerPart = "per part";
  ImGui::SetNextItemWidth(120.0f);
  const char* current = s.per_part ? kPerPart : body_part_name(static_cast<BodyPart>(s.effector));
  if (!ImGui::BeginCombo("effector", current)) return;
  for (BodyPart part : kLimbParts) {
    const int index = static_cast<int>(part);
    if (ImGui::Selectable(body_part_name(part), !s.per_part && index == s.effector)) {
      s.effector = index;
      s.per_part = false;
    }
  }
  if (ImGui::Selectable(kPerPart, s.per_part)) s.per_part = true;
  ImGui::EndCombo();
}

void reference_combo(const AppState& state, AnalysisSettings& s) {
  const int count = static_cast<int>(state.performers.size());
  if (count < 1) return;
  const int current = std::clamp(s.reference, 0, count - 1);
  ImGui::SetNextItemWidth(140.0f);
  if (!ImGui::BeginCombo("reference", state.performers[static_cast<size_t>(current)].name.c_str()))
    return;
  for (int k = 0; k < count; ++k)
    if (ImGui::Selectable(state.performers[static_cast<size_t>(k)].name.c_str(), k == current))
      s.reference = k;
  ImGui::EndCombo();
}

// Continues on the same line when an item `width` pixels wide still fits, else on the next.
void same_line_if_fits(float width) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float right = ImGui::GetItemRectMax().x + spacing + width;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

}  // namespace

void draw_analysis_options(AppState& state) {
  AnalysisSettings& s = state.analysis.settings;
  bool editing = false;
  effector_combo(s);
  ImGui::SameLine();
  reference_combo(state, s);
  ImGui::SameLine();
  float alpha = static_cast<float>(s.alpha);
  ImGui::SetNextItemWidth(110.0f);
  if (ImGui::SliderFloat("##alpha", &alpha, 0.0f, 0.99f, "alpha %.2f")) s.alpha = alpha;
  editing = editing || ImGui::IsItemActive();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("DTW discount near the diagonal");
  ImGui::SameLine();
  float beta = static_cast<float>(s.beta);
  ImGui::SetNextItemWidth(110.0f);
  if (ImGui::SliderFloat("##beta", &beta, 0.0f, 200.0f, "beta %.0f")) s.beta = beta;
  editing = editing || ImGui::IsItemActive();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("DTW sharpness of the discount");
  ImGui::SameLine();
  bool automatic = s.gaussians == 0;
  if (ImGui::Checkbox("auto K", &automatic)) s.gaussians = automatic ? 0 : 12;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("number of Gaussians chosen by the BIC");
  if (!automatic) {
    same_line_if_fits(90.0f);
    ImGui::SetNextItemWidth(90.0f);
    ImGui::SliderInt("##k", &s.gaussians, 1, 60, "K %d");
    editing = editing || ImGui::IsItemActive();
  }
  same_line_if_fits(130.0f);
  float smoothing_ms = static_cast<float>(s.smoothing_s * 1000.0);
  ImGui::SetNextItemWidth(130.0f);
  if (ImGui::SliderFloat("##smooth", &smoothing_ms, 0.0f, 100.0f, "smoothing %.0f ms"))
    s.smoothing_s = smoothing_ms / 1000.0;
  editing = editing || ImGui::IsItemActive();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Gaussian smoothing of the effector positions");
  state.analysis.editing = editing;
  same_line_if_fits(ImGui::CalcTextSize("analysed in 0.00 s (warnings)").x);
  status_line(state);
}

}  // namespace kosei
