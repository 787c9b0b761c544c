#include "app/ui/ui.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <filesystem>

#include "app/ui/palette.h"

namespace kosei {

namespace {

ImVec4 rgba(float r, float g, float b, float a = 1.0f) {
  return ImVec4(r, g, b, a);
}

// A calm dark theme: near-black panels, soft borders, one warm accent for active controls.
void apply_theme() {
  ImGuiStyle& style = ImGui::GetStyle();
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 8.0f;
  style.ChildRounding = 6.0f;
  style.FrameRounding = 5.0f;
  style.GrabRounding = 5.0f;
  style.PopupRounding = 6.0f;
  style.ScrollbarRounding = 6.0f;
  style.TabRounding = 5.0f;
  style.WindowBorderSize = 1.0f;
  style.FrameBorderSize = 0.0f;
  style.WindowPadding = ImVec2(14.0f, 12.0f);
  style.FramePadding = ImVec2(8.0f, 4.0f);
  style.ItemSpacing = ImVec2(8.0f, 6.0f);
  style.ItemInnerSpacing = ImVec2(6.0f, 5.0f);
  style.GrabMinSize = 10.0f;
  style.WindowTitleAlign = ImVec2(0.0f, 0.5f);

  ImVec4* c = style.Colors;
  const ImVec4 accent = palette::kAccent;
  c[ImGuiCol_Text] = palette::kText;
  c[ImGuiCol_TextDisabled] = palette::kDimText;
  c[ImGuiCol_WindowBg] = rgba(0.075f, 0.080f, 0.095f, 0.90f);
  c[ImGuiCol_PopupBg] = rgba(0.09f, 0.095f, 0.11f, 0.97f);
  c[ImGuiCol_Border] = rgba(1.0f, 1.0f, 1.0f, 0.07f);
  c[ImGuiCol_FrameBg] = rgba(0.16f, 0.17f, 0.20f);
  c[ImGuiCol_FrameBgHovered] = rgba(0.21f, 0.22f, 0.26f);
  c[ImGuiCol_FrameBgActive] = rgba(0.25f, 0.26f, 0.31f);
  c[ImGuiCol_TitleBg] = rgba(0.075f, 0.080f, 0.095f, 0.95f);
  c[ImGuiCol_TitleBgActive] = rgba(0.10f, 0.105f, 0.125f, 0.95f);
  c[ImGuiCol_CheckMark] = accent;
  c[ImGuiCol_SliderGrab] = rgba(0.96f, 0.62f, 0.28f, 0.85f);
  c[ImGuiCol_SliderGrabActive] = accent;
  c[ImGuiCol_Button] = rgba(0.18f, 0.19f, 0.22f);
  c[ImGuiCol_ButtonHovered] = rgba(0.25f, 0.26f, 0.30f);
  c[ImGuiCol_ButtonActive] = rgba(0.96f, 0.62f, 0.28f, 0.55f);
  c[ImGuiCol_Header] = rgba(0.18f, 0.19f, 0.22f);
  c[ImGuiCol_HeaderHovered] = rgba(0.23f, 0.24f, 0.28f);
  c[ImGuiCol_HeaderActive] = rgba(0.27f, 0.28f, 0.33f);
  c[ImGuiCol_Separator] = rgba(1.0f, 1.0f, 1.0f, 0.08f);
  c[ImGuiCol_PlotLines] = accent;
  c[ImGuiCol_PlotHistogram] = accent;
}

// The theme's font when its file exists (assets/ui/theme.json names Debian's fonts-dejavu-core
// DejaVu Sans), otherwise ImGui's built-in font: the viewer never depends on a file being present.
void load_font(const UiFont& font) {
  ImGuiIO& io = ImGui::GetIO();
  std::error_code ec;
  if (!font.file.empty() && std::filesystem::is_regular_file(font.file, ec) &&
      io.Fonts->AddFontFromFileTTF(font.file.c_str(), font.size) != nullptr)
    return;
  io.Fonts->AddFontDefault();
}

}  // namespace

UiContext::~UiContext() {
  if (!created_) return;
  ImGui_ImplOpenGL3_Shutdown();
  if (glfw_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

Status UiContext::init(GLFWwindow* window, const UiFont& font) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  created_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini next to wherever the viewer was started
  apply_theme();
  load_font(font);
  if (window != nullptr) {
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true))
      return Error{"", 0, "kosei: cannot initialise the ImGui GLFW backend"};
    glfw_ = true;
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    return Error{"", 0, "kosei: cannot initialise the ImGui OpenGL3 backend"};
  return Ok{};
}

void UiContext::begin_window_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void UiContext::begin_headless_frame(int width, int height, float seconds) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = seconds > 0.0f ? seconds : 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void UiContext::end_frame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

ViewInput UiContext::view_input() const {
  const ImGuiIO& io = ImGui::GetIO();
  ViewInput input;
  if (io.WantCaptureMouse) return input;
  input.left = io.MouseDown[ImGuiMouseButton_Left];
  input.middle = io.MouseDown[ImGuiMouseButton_Middle];
  input.shift = io.KeyShift;
  if (input.left || input.middle) input.drag = {io.MouseDelta.x, io.MouseDelta.y};
  input.wheel = io.MouseWheel;
  return input;
}

}  // namespace kosei
