// The Dear ImGui context: creation with kosei's dark theme, the backends (GLFW + OpenGL3 in a
// window, OpenGL3 alone headless), frame begin/end, and the mouse state for the 3D view.
// Together with panels.cpp and the analysis window (graph_panel.cpp, plot_axes.h/.cpp), the
// only place that includes ImGui.
#pragma once

#include "app/scene/camera_control.h"
#include "app/ui/theme.h"
#include "core/base/result.h"

struct GLFWwindow;

namespace kosei {

class UiContext {
 public:
  UiContext() = default;
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;
  ~UiContext();

  // Creates the context and initialises the backends; a GL 3.3 core context must be current.
  // `window` == nullptr selects headless mode (no platform backend, no input). `font` is the
  // theme's (theme.h); a font file that cannot be loaded gives ImGui's built-in font.
  Status init(GLFWwindow* window, const UiFont& font);
  // Starts a frame in a window (sizes, time and input from GLFW).
  void begin_window_frame();
  // Starts a headless frame of `width` x `height` pixels lasting `seconds`.
  void begin_headless_frame(int width, int height, float seconds);
  // Renders the frame's UI into the bound framebuffer.
  void end_frame();
  // The mouse over the 3D view this frame; all zero while the UI uses the mouse.
  ViewInput view_input() const;

 private:
  bool created_ = false;
  bool glfw_ = false;
};

}  // namespace kosei
