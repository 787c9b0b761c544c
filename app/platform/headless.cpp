#include "app/platform/headless.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "app/editor/app_commands.h"
#include "app/editor/playback.h"
#include "app/editor/script_runner.h"
#include "app/editor/time_stats.h"
#include "app/platform/assets.h"
#include "app/platform/captures.h"
#include "app/platform/egl_context.h"
#include "app/platform/viewer_frame.h"
#include "app/ui/ui.h"
#include "core/analysis/analysis.h"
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

// The headless render loop: one frame at a time into the offscreen target, with the captures
// the UI or a script requested.
class HeadlessHost final : public ScriptHost {
 public:
  HeadlessHost(ViewerResources& resources, UiContext& ui, Offscreen& target)
      : resources_(resources), ui_(ui), target_(target) {}

  // Polls the runner rather than AnalysisRunner::wait(), which joins the finished worker twice
  // (std::system_error "Invalid argument").
  void wait_for_analysis(AppState& state) override {
    resources_.analysis.update(state);
    while (state.analysis.status.running) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      resources_.analysis.update(state);
    }
  }

  double render_frame(AppState& state, bool advance) override {
    using Clock = std::chrono::steady_clock;
    const PlaybackTimeline timeline = make_timeline(state);
    if (advance) advance_playback(state.playback, timeline, timeline.frame_time);
    carry_out_file_requests(state);  // before the clock starts: file input/output is no frame time
    const auto start = Clock::now();
    target_.bind();
    ui_.begin_headless_frame(target_.width(), target_.height(),
                             static_cast<float>(timeline.frame_time));
    render_viewer_frame(state, resources_, target_.width(), target_.height(), ViewInput{});
    ui_.end_frame();
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    FrameStats& stats = state.stats;
    stats.frame_ms = stats.rendered == 0 ? ms : 0.9 * stats.frame_ms + 0.1 * ms;
    ++stats.rendered;
    take_requested_captures(state);
    return ms;
  }

 private:
  // requests.screenshot (the whole frame) and a .png requests.save_graphs (the graph window).
  void take_requested_captures(AppState& state) {
    if (!capture_requested(state)) return;
    take_captures(state, target_.width(), target_.height(), target_.read_rgba());
  }

  ViewerResources& resources_;
  UiContext& ui_;
  Offscreen& target_;
};

// Renders the warm-up frame, waits for the analysis, runs the script (reporting its failure)
// and renders options.frames frames; returns their milliseconds (CPU + GPU, glFinish each
// frame) and sets `script_ok`.
std::vector<double> render_frames(const Options& options, AppState& state, HeadlessHost& host,
                                  bool& script_ok) {
  // The warm-up frame is drawn over: ImGui sizes auto-fitting windows on their first frame and
  // shows them from the second, and a one-frame screenshot should show the UI too. It starts the
  // analysis; waiting for it means every measured frame and the screenshot show the finished
  // analysis, whatever the machine's speed.
  host.render_frame(state, false);
  host.wait_for_analysis(state);
  script_ok = true;
  if (Status s = run_script(options.script, state, host, std::cout); !s) {
    std::cerr << s.error().what() << "\n";
    script_ok = false;
  }
  std::vector<double> times;
  for (int i = 0; i < options.frames; ++i) times.push_back(host.render_frame(state, i > 0));
  return times;
}

}  // namespace

int run_headless(const Options& options, AppState& state) {
  EglContext egl;
  if (Status s = egl.create(); !s)
    return fail("kosei: cannot create a headless GL context: " + s.error().what());
  Offscreen target;
  if (Status s = target.create(options.width, options.height, kSamples); !s)
    return fail("kosei: " + s.error().what());
  const ViewerAssets assets = load_viewer_assets(find_viewer_assets());
  for (const std::string& warning : assets.warnings) std::cerr << warning << "\n";
  state.view.layout = assets.theme.layout;
  ViewerResources resources;
  if (Status s = resources.scene.init(); !s) return fail("kosei: " + s.error().what());
  UiContext ui;
  if (Status s = ui.init(nullptr, assets.theme.font); !s) return fail(s.error().what());

  HeadlessHost host(resources, ui, target);
  bool script_ok = true;
  const TimeSummary times = summarise_times(render_frames(options, state, host, script_ok));
  if (std::string error = gl::check_error("headless rendering"); !error.empty())
    return fail("kosei: " + error);
  const std::vector<std::uint8_t> pixels = target.read_rgba();
  if (Status s = write_png(options.screenshot, target.width(), target.height(), pixels); !s)
    return fail("kosei: " + s.error().what());
  std::printf(
      "kosei: %d frames %dx%d (%dx MSAA, %s): mean %.2f ms, median %.2f ms, p99 %.2f ms per "
      "frame; wrote %s\n",
      options.frames, target.width(), target.height(), target.samples(),
      gl::context_description().c_str(), times.mean, times.median, times.p99,
      options.screenshot.c_str());
  report_analysis(state.analysis);
  for (const std::string& e : state.errors) std::cerr << "kosei: error: " << e << "\n";
  return state.errors.empty() && script_ok ? 0 : 1;
}

}  // namespace kosei
