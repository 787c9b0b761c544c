#include "app/headless.h"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/egl_context.h"
#include "app/playback.h"
#include "app/ui.h"
#include "app/viewer_frame.h"
#include "core/analysis.h"
#include "render/image_png.h"
#include "render/offscreen.h"

namespace kosei {

namespace {

constexpr int kSamples = 4;  // MSAA; clamped to what the driver offers

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

// One line about the analysis shown in the screenshot (its error on stderr).
void report_analysis(const AnalysisView& analysis) {
  if (!analysis.status.error.empty()) {
    std::cerr << "kosei: analysis failed: " << analysis.status.error << "\n";
    return;
  }
  if (!analysis.result) return;
  std::printf("kosei: analysis in %.2f s: %d segments\n", analysis.status.elapsed_s,
              analysis.result->body.boundaries.segment_count());
}

// Renders the frames; returns the mean milliseconds per frame (CPU + GPU, glFinish each frame).
double render_frames(const Options& options, AppState& state, ViewerResources& resources,
                     UiContext& ui, Offscreen& target) {
  using Clock = std::chrono::steady_clock;
  double total_ms = 0.0;
  // Frame -1 is a warm-up that is drawn over: ImGui sizes auto-fitting windows on their first
  // frame and shows them from the second, and a one-frame screenshot should show the UI too.
  for (int i = -1; i < options.frames; ++i) {
    const PlaybackTimeline timeline = make_timeline(state.performers);
    if (i > 0) advance_playback(state.playback, timeline, timeline.frame_time);
    const auto frame_start = Clock::now();
    target.bind();
    ui.begin_headless_frame(target.width(), target.height(),
                            static_cast<float>(timeline.frame_time));
    render_viewer_frame(state, resources, target.width(), target.height(), ViewInput{});
    ui.end_frame();
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
    // After the warm-up frame (which started the analysis) wait for it, so that every measured
    // frame and the screenshot show the finished analysis, whatever the machine's speed.
    if (i < 0) {
      resources.analysis.wait(state);
      continue;
    }
    total_ms += ms;
    state.stats.frame_ms = state.stats.rendered == 0 ? ms : 0.9 * state.stats.frame_ms + 0.1 * ms;
    ++state.stats.rendered;
  }
  return total_ms / options.frames;
}

}  // namespace

int run_headless(const Options& options, AppState& state) {
  EglContext egl;
  if (Status s = egl.create(); !s)
    return fail("kosei: cannot create a headless GL context: " + s.error().what());
  Offscreen target;
  if (Status s = target.create(options.width, options.height, kSamples); !s)
    return fail("kosei: " + s.error().what());
  ViewerResources resources;
  if (Status s = resources.scene.init(); !s) return fail("kosei: " + s.error().what());
  UiContext ui;
  if (Status s = ui.init(nullptr); !s) return fail(s.error().what());

  const double ms_per_frame = render_frames(options, state, resources, ui, target);
  if (std::string error = gl::check_error("headless rendering"); !error.empty())
    return fail("kosei: " + error);
  const std::vector<std::uint8_t> pixels = target.read_rgba();
  if (Status s = write_png(options.screenshot, target.width(), target.height(), pixels); !s)
    return fail("kosei: " + s.error().what());
  std::printf("kosei: %d frames %dx%d (%dx MSAA, %s): %.2f ms per frame; wrote %s\n",
              options.frames, target.width(), target.height(), target.samples(),
              gl::context_description().c_str(), ms_per_frame, options.screenshot.c_str());
  report_analysis(state.analysis);
  for (const std::string& e : state.errors) std::cerr << "kosei: error: " << e << "\n";
  return state.errors.empty() ? 0 : 1;
}

}  // namespace kosei
