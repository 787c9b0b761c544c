// The viewer's colours in one place (issue 13: one home for each idea): the accent and text
// colours the theme (ui.cpp) and the panels share, the plots' colours, and the conversion of a
// performer's colour. Every panel takes its colours from here.
#pragma once

#include <imgui.h>

#include <glm/glm.hpp>

namespace kosei::palette {

// Orange: sliders, checks, active buttons, the hovered segment (faint).
inline const ImVec4 kAccent(0.96f, 0.62f, 0.28f, 1.0f);
inline constexpr ImU32 kAccentFaint = IM_COL32(245, 158, 71, 46);
inline const ImVec4 kText(0.90f, 0.91f, 0.93f, 1.0f);
inline const ImVec4 kDimText(0.52f, 0.55f, 0.60f, 1.0f);  // secondary text (TextDisabled)
inline const ImVec4 kErrorText(1.0f, 0.58f, 0.54f, 1.0f);
inline const ImVec4 kSessionText(0.62f, 0.80f, 1.0f, 1.0f);  // session files in the browser

// Plots (plot_axes.cpp, graph_panel.cpp).
inline constexpr ImU32 kPlotBackground = IM_COL32(14, 15, 19, 235);
inline constexpr ImU32 kPlotGrid = IM_COL32(255, 255, 255, 18);
inline constexpr ImU32 kPlotFrame = IM_COL32(255, 255, 255, 40);
inline constexpr ImU32 kPlotHover = IM_COL32(255, 255, 255, 26);
inline constexpr ImU32 kSumColour = IM_COL32(235, 236, 240, 255);
inline constexpr ImU32 kCurveColour = IM_COL32(150, 156, 170, 255);
inline constexpr ImU32 kGaussianColour = IM_COL32(176, 132, 255, 255);
inline constexpr ImU32 kSegmentColour = IM_COL32(255, 255, 255, 200);
inline constexpr ImU32 kBaselineColour = IM_COL32(120, 220, 150, 230);
inline constexpr ImU32 kCursorColour = IM_COL32(255, 92, 92, 230);

// The theme's secondary text colour (kDimText once the theme is applied).
inline ImVec4 dim_text() {
  return ImGui::GetStyle().Colors[ImGuiCol_TextDisabled];
}

// A performer's colour (linear 0..1 RGB) as an ImGui colour.
inline ImU32 colour_u32(const glm::vec3& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

}  // namespace kosei::palette
