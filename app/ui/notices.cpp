#include "app/ui/notices.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace kosei {

namespace {

constexpr double kInfoSeconds = 6.0;
constexpr float kWidth = 520.0f;

}  // namespace

namespace {

// "kosei was not closed properly ..." with Restore and Discard.
void restore_offer(AppState& state) {
  ImGui::TextWrapped("kosei was not closed properly. Restore the session it autosaved?");
  ImGui::TextDisabled("%s", state.restore_offer.c_str());
  if (ImGui::Button("Restore")) {
    state.requests.load_session = state.restore_offer;
    state.restoring = std::exchange(state.restore_offer, {});
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    std::error_code ec;
    std::filesystem::remove(state.restore_offer, ec);
    state.restore_offer.clear();
  }
}

}  // namespace

void draw_notices(AppState& state) {
  const double now = ImGui::GetTime();
  std::erase_if(state.notices, [now](const Notice& n) {
    return !n.error && n.shown_at >= 0.0 && now - n.shown_at > kInfoSeconds;
  });
  if (state.notices.empty() && state.restore_offer.empty()) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, 12.0f), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(std::min(kWidth, display.x - 24.0f), 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.92f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("##notices", nullptr, flags)) {
    if (!state.restore_offer.empty()) restore_offer(state);
    int dismiss = -1;
    for (int i = 0; i < static_cast<int>(state.notices.size()); ++i) {
      Notice& n = state.notices[static_cast<size_t>(i)];
      if (n.shown_at < 0.0) n.shown_at = now;
      ImGui::PushID(i);
      if (ImGui::SmallButton("x")) dismiss = i;
      ImGui::SameLine();
      ImGui::PushTextWrapPos(ImGui::GetWindowContentRegionMax().x);
      if (n.error)
        ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.46f, 1.0f), "%s", n.text.c_str());
      else
        ImGui::TextDisabled("%s", n.text.c_str());
      ImGui::PopTextWrapPos();
      ImGui::PopID();
    }
    if (dismiss >= 0) state.notices.erase(state.notices.begin() + dismiss);
  }
  ImGui::End();
}

}  // namespace kosei
