#include "app/platform/viewer_app.h"

// render/gl.h provides the GL prototypes; GLFW must not include its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "app/editor/autosave.h"
#include "app/editor/file_window.h"
#include "app/editor/playback.h"
#include "app/platform/assets.h"
#include "app/platform/captures.h"
#include "app/platform/viewer_frame.h"
#include "app/platform/window_icon.h"
#include "app/ui/ui.h"
#include "render/image_png.h"
#include "render/offscreen.h"

namespace kosei {

namespace {

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

void report_glfw_error(int code, const char* description) {
  std::cerr << "kosei: GLFW error " << code << ": " << description << "\n";
}

// Owns GLFW initialisation and the window for the lifetime of the viewer.
struct GlfwWindow {
  GLFWwindow* window = nullptr;
  bool initialised = false;
  ~GlfwWindow() {
    if (window != nullptr) glfwDestroyWindow(window);
    if (initialised) glfwTerminate();
  }
};

Status open_window(GlfwWindow& w, int width, int height) {
  glfwSetErrorCallback(report_glfw_error);
  if (glfwInit() != GLFW_TRUE) return Error{"", 0, "kosei: cannot initialise GLFW (no display?)"};
  w.initialised = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  w.window = glfwCreateWindow(width, height, "kosei", nullptr, nullptr);
  if (w.window == nullptr)
    return Error{"", 0, "kosei: cannot open a window with an OpenGL 3.3 core context"};
  glfwMakeContextCurrent(w.window);
  glfwSwapInterval(1);
  return Ok{};
}

// GLFW's drop callback (called from glfwPollEvents): appends the dropped paths (UTF-8) to the
// list the window's user pointer points at; the loop turns them into requests.
void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* dropped = static_cast<std::vector<std::string>*>(glfwGetWindowUserPointer(window));
  if (dropped == nullptr) return;
  for (int i = 0; i < count; ++i) dropped->emplace_back(paths[i]);
}

// The window icon from the assets folder; without one (or with a bad file) the window keeps the
// desktop's default icon and a warning says why.
void set_window_icon(GLFWwindow* window, const std::string& path) {
  if (path.empty()) return;
  Result<IconImage> icon = load_icon_png(path);
  if (!icon) {
    std::cerr << "kosei: warning: " << icon.error().what() << " (no window icon)\n";
    return;
  }
  GLFWimage image{icon->width, icon->height, icon->rgba.data()};
  glfwSetWindowIcon(window, 1, &image);
}

Status write_screenshot(const std::string& path, int width, int height) {
  const std::vector<std::uint8_t> pixels = read_pixels_rgba(0, width, height);
  return write_png(path, width, height, pixels);
}

}  // namespace

int run_viewer(const Options& options, AppState& state) {
  std::vector<std::string> dropped;  // outlives the window and its drop callback
  const ViewerAssets assets = load_viewer_assets(find_viewer_assets());
  for (const std::string& warning : assets.warnings) std::cerr << warning << "\n";
  state.view.layout = assets.theme.layout;
  GlfwWindow w;
  if (Status s = open_window(w, options.width, options.height); !s) return fail(s.error().what());
  set_window_icon(w.window, assets.icon);
  glfwSetWindowUserPointer(w.window, &dropped);
  glfwSetDropCallback(w.window, on_drop);
  ViewerResources resources;
  if (Status s = resources.scene.init(); !s) return fail("kosei: " + s.error().what());
  UiContext ui;
  if (Status s = ui.init(w.window, assets.theme.font); !s) return fail(s.error().what());
  for (const std::string& e : state.errors) std::cerr << "kosei: error: " << e << "\n";

  // Unsaved work survives a crash: the session is autosaved while the window is open, and a
  // crashed session's autosave is offered for restoring.
  Autosaver autosave(autosave_folder());
  if (const std::vector<std::string> orphans = orphaned_autosaves(autosave_folder());
      !orphans.empty())
    state.restore_offer = orphans.front();

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  for (int frame = 0; !glfwWindowShouldClose(w.window); ++frame) {
    glfwPollEvents();
    autosave.update(state, std::chrono::duration<double>(Clock::now() - start).count());
    // Dropped motion files are added as performers, a dropped session is loaded (file_window.h).
    request_dropped_files(dropped, state.requests, state.notices);
    dropped.clear();
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    // With --frames (tests, scripted screenshots) playback steps one timeline frame per rendered
    // frame, as headless does, so that frame N shows the same pose on any machine.
    const PlaybackTimeline timeline = make_timeline(state);
    const double step =
        options.frames > 0 ? (frame > 0 ? timeline.frame_time : 0.0) : std::min(seconds, 0.1);
    advance_playback(state.playback, timeline, step);

    int width = 0, height = 0;
    glfwGetFramebufferSize(w.window, &width, &height);
    if (width <= 0 || height <= 0) continue;  // minimised
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ui.begin_window_frame();
    render_viewer_frame(state, resources, width, height, ui.view_input());
    ui.end_frame();
    state.stats.frame_ms =
        0.9 * state.stats.frame_ms +
        0.1 * std::chrono::duration<double, std::milli>(Clock::now() - now).count();
    ++state.stats.rendered;
    if (capture_requested(state))
      take_captures(state, width, height, read_pixels_rgba(0, width, height));
    const bool last_frame = options.frames > 0 && frame + 1 >= options.frames;
    if (last_frame && !options.screenshot.empty()) {
      if (Status s = write_screenshot(options.screenshot, width, height); !s)
        return fail("kosei: " + s.error().what());
    }
    glfwSwapBuffers(w.window);
    if (last_frame) break;
  }
  return 0;
}

}  // namespace kosei
