#include "app/editor/script_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/editor/app_commands.h"
#include "app/editor/playback.h"
#include "app/editor/time_stats.h"
#include "core/synthesis/ratio_edit.h"

namespace kosei {

namespace {

Status failure(const ScriptCommand& c, const std::string& message) {
  return Error{c.file, c.line, c.name + ": " + message};
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// --- Files --------------------------------------------------------------------------------------

// Carries out the request `c` has just set (a screenshot or a .png of the graphs needs a frame)
// and fails with the first error that it reported: an error Notice or a new load error. The
// notices are set aside meanwhile, so that the new ones are told apart however notify() trims.
Status carry_out(const ScriptCommand& c, AppState& state, ScriptHost& host) {
  std::vector<Notice> earlier = std::move(state.notices);
  state.notices.clear();
  const std::vector<std::string> earlier_errors = state.errors;
  carry_out_file_requests(state);
  if (!state.requests.screenshot.empty() || !state.requests.save_graphs.empty())
    host.render_frame(state, false);
  Status outcome = Ok{};
  for (const Notice& n : state.notices)
    if (n.error && outcome) outcome = failure(c, n.text);
  for (const std::string& e : state.errors)
    if (outcome &&
        std::find(earlier_errors.begin(), earlier_errors.end(), e) == earlier_errors.end())
      outcome = failure(c, e);
  earlier.insert(earlier.end(), state.notices.begin(), state.notices.end());
  state.notices = std::move(earlier);
  return outcome;
}

Status file_command(const ScriptCommand& c, AppState& state, ScriptHost& host) {
  Requests& r = state.requests;
  const std::string& path = c.paths.front();
  switch (c.op) {
    case ScriptOp::Load:
      r.open_files = c.paths;
      break;
    case ScriptOp::Add:
      r.add_files = c.paths;
      break;
    case ScriptOp::Session:
      r.load_session = path;
      break;
    case ScriptOp::Screenshot:
      r.screenshot = path;
      break;
    case ScriptOp::Export:
      r.export_blend = path;
      break;
    case ScriptOp::SaveSession:
      r.save_session = path;
      break;
    default:
      r.save_graphs = path;
      break;
  }
  return carry_out(c, state, host);
}

// --- Analysis -----------------------------------------------------------------------------------

Status performer_index(const ScriptCommand& c, const AppState& state, int index) {
  const int count = static_cast<int>(state.performers.size());
  if (index < count) return Ok{};
  return failure(c, "performer " + std::to_string(index) + " does not exist (" +
                        std::to_string(count) + " loaded, indices start at 0)");
}

Status analysis_command(const ScriptCommand& c, AppState& state, ScriptHost& host) {
  AnalysisSettings& s = state.analysis.settings;
  switch (c.op) {
    case ScriptOp::Mirror: {
      if (Status st = performer_index(c, state, c.ints[0]); !st) return st;
      state.performers[static_cast<size_t>(c.ints[0])].mirrored = c.flag;
      state.requests.remirror = true;
      return Ok{};
    }
    case ScriptOp::OptionEffector:
      s.per_part = c.ints[0] < 0;
      if (c.ints[0] >= 0) s.effector = c.ints[0];
      return Ok{};
    case ScriptOp::OptionAlpha:
      s.alpha = c.numbers[0];
      return Ok{};
    case ScriptOp::OptionBeta:
      s.beta = c.numbers[0];
      return Ok{};
    case ScriptOp::OptionGaussians:
      s.gaussians = c.ints[0];
      return Ok{};
    case ScriptOp::OptionSmoothing:
      s.smoothing_s = c.numbers[0] / 1000.0;
      return Ok{};
    case ScriptOp::OptionReference:
      if (Status st = performer_index(c, state, c.ints[0]); !st) return st;
      s.reference = c.ints[0];
      return Ok{};
    default:
      host.wait_for_analysis(state);
      if (!state.analysis.status.error.empty())
        return failure(c, "the analysis failed: " + state.analysis.status.error);
      return Ok{};
  }
}

// --- Blend --------------------------------------------------------------------------------------

Status need_blend(const ScriptCommand& c, const AppState& state) {
  if (state.blend.ready()) return Ok{};
  std::string why = state.analysis.status.error.empty()
                        ? "no analysis has been adopted (load two performers and wait)"
                        : "the analysis failed: " + state.analysis.status.error;
  return failure(c, "the blend is not ready: " + why);
}

// Checks LIST and ENTRY of a set or measure_slider command against the blend's ratios.
Status check_entry(const ScriptCommand& c, const BlendRatios& ratios, int entry, int list) {
  const int lists = list_count(ratios);
  if (list >= lists)
    return failure(c, "list " + std::to_string(list) + " does not exist (" + std::to_string(lists) +
                          " lists: 0 = body" +
                          (lists > 1 ? ", 1.. = limbs)" : ", per-part mode adds limbs)"));
  const int entries = entry_count(ratios, list, c.aspect);
  if (entry >= entries)
    return failure(c, std::string(aspect_key(c.aspect)) + " entry " + std::to_string(entry) +
                          " does not exist (" + list_label(list) + " has " +
                          std::to_string(entries) + ", indices start at 0)");
  return Ok{};
}

// An undoable edit, as a slider drag: a checkpoint, then the new ratios.
Status apply_edit(const ScriptCommand& c, AppState& state, const BlendRatios& ratios) {
  state.blend.checkpoint();
  if (Status s = state.blend.set_ratios(ratios); !s) {
    state.blend.discard_unchanged_checkpoint();
    return failure(c, s.error().what());
  }
  return Ok{};
}

Status history_step(const ScriptCommand& c, AppState& state) {
  const bool undo = c.op == ScriptOp::Undo;
  if (undo ? state.blend.undo() : state.blend.redo()) return Ok{};
  return failure(c, undo ? "nothing to undo" : "nothing to redo");
}

// Moves one slider from FROM to TO in STEPS steps (after a first, unmeasured frame at FROM),
// timing each from the ratio change to the finished frame.
Status measure_slider(const ScriptCommand& c, AppState& state, ScriptHost& host,
                      std::ostream& log) {
  using Clock = std::chrono::steady_clock;
  const int entry = c.ints[0], steps = c.ints[1], list = c.ints[2];
  if (Status s = check_entry(c, state.blend.ratios(), entry, list); !s) return s;
  const double from = c.numbers[0], to = c.numbers[1];
  std::vector<double> latency, synthesis;
  state.blend.checkpoint();
  for (int i = 0; i <= steps; ++i) {
    const auto start = Clock::now();
    BlendRatios ratios = state.blend.ratios();
    set_ratio_value(ratios, list, c.aspect, entry, from + (to - from) * i / steps);
    if (Status s = state.blend.set_ratios(ratios); !s) return failure(c, s.error().what());
    host.render_frame(state, false);
    if (i == 0) continue;
    latency.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    synthesis.push_back(state.blend.last_update_ms());
  }
  const TimeSummary l = summarise_times(latency);
  char line[256];
  std::snprintf(line, sizeof line,
                "kosei: measure_slider %s %d (%s): %d steps, slider to frame median %.2f ms, "
                "p99 %.2f ms, max %.2f ms; re-synthesis median %.2f ms\n",
                aspect_key(c.aspect), entry, list_label(list).c_str(), steps, l.median, l.p99,
                l.max, quantile(synthesis, 0.5));
  log << line;
  return Ok{};
}

Status blend_command(const ScriptCommand& c, AppState& state, ScriptHost& host, std::ostream& log) {
  if (Status s = need_blend(c, state); !s) return s;
  BlendRatios ratios = state.blend.ratios();
  switch (c.op) {
    case ScriptOp::Set:
      if (Status s = check_entry(c, ratios, c.ints[0], c.ints[1]); !s) return s;
      set_ratio_value(ratios, c.ints[1], c.aspect, c.ints[0], c.numbers[0]);
      return apply_edit(c, state, ratios);
    case ScriptOp::Master:
      set_aspect_value(ratios, c.aspect, c.numbers[0]);
      return apply_edit(c, state, ratios);
    case ScriptOp::Gain:
      ratios.style_gain = c.numbers[0];
      return apply_edit(c, state, ratios);
    case ScriptOp::Reset:
      return apply_edit(c, state, even_ratios(state.blend.shape()));
    case ScriptOp::Undo:
    case ScriptOp::Redo:
      return history_step(c, state);
    case ScriptOp::MeasureSlider:
      return measure_slider(c, state, host, log);
    default:
      return Ok{};  // ExpectReady: need_blend() passed
  }
}

// --- Playback and view --------------------------------------------------------------------------

Status playback_command(const ScriptCommand& c, AppState& state) {
  Playback& p = state.playback;
  const PlaybackTimeline timeline = make_timeline(state);
  switch (c.op) {
    case ScriptOp::Seek:
      if (c.numbers[0] > timeline.duration + 1e-9)
        return failure(c, format("%g s is past the end of the timeline", c.numbers[0]) +
                              format(" (%.3f s)", timeline.duration));
      p.time = c.numbers[0];
      return Ok{};
    case ScriptOp::Frame:
      if (c.ints[0] >= timeline.frame_count)
        return failure(c, "frame " + std::to_string(c.ints[0]) + " is past the end of the " +
                              "timeline (" + std::to_string(timeline.frame_count) + " frames)");
      p.time = std::min(c.ints[0] * timeline.frame_time, timeline.duration);
      return Ok{};
    case ScriptOp::Play:
      p.playing = true;
      return Ok{};
    case ScriptOp::Pause:
      p.playing = false;
      return Ok{};
    default:
      p.speed = static_cast<float>(c.numbers[0]);
      return Ok{};
  }
}

// The ViewOptions flag an on|off view command sets.
bool ViewOptions::*view_flag(ScriptOp op) {
  switch (op) {
    case ScriptOp::Ghost:
      return &ViewOptions::show_ghost;
    case ScriptOp::Blend:
      return &ViewOptions::show_blend;
    case ScriptOp::Aligned:
      return &ViewOptions::aligned;
    case ScriptOp::Graphs:
      return &ViewOptions::show_graphs;
    case ScriptOp::Panel:
      return &ViewOptions::show_panel;
    case ScriptOp::Follow:
      return &ViewOptions::follow;
    case ScriptOp::Help:
      return &ViewOptions::show_help;
    case ScriptOp::Files:
      return &ViewOptions::show_files;
    case ScriptOp::Contacts:
      return &ViewOptions::show_contacts;
    default:
      return &ViewOptions::show_blend_panel;  // Sliders
  }
}

void view_command(const ScriptCommand& c, AppState& state) {
  if (c.op == ScriptOp::View) {
    state.view.side_by_side = c.flag;
    state.requests.relayout = state.requests.frame_camera = true;
  } else if (c.op == ScriptOp::FrameAll) {
    state.requests.frame_camera = true;
  } else if (c.op == ScriptOp::ContactCleanup) {
    state.blend.set_contact_cleanup(c.flag);
  } else {
    state.view.*view_flag(c.op) = c.flag;
  }
}

}  // namespace

Status run_command(const ScriptCommand& c, AppState& state, ScriptHost& host, std::ostream& log) {
  switch (c.op) {
    case ScriptOp::Load:
    case ScriptOp::Add:
    case ScriptOp::Session:
    case ScriptOp::Screenshot:
    case ScriptOp::Export:
    case ScriptOp::SaveSession:
    case ScriptOp::SaveGraphs:
      return file_command(c, state, host);
    case ScriptOp::Mirror:
    case ScriptOp::OptionEffector:
    case ScriptOp::OptionAlpha:
    case ScriptOp::OptionBeta:
    case ScriptOp::OptionGaussians:
    case ScriptOp::OptionSmoothing:
    case ScriptOp::OptionReference:
    case ScriptOp::Wait:
      return analysis_command(c, state, host);
    case ScriptOp::Set:
    case ScriptOp::Master:
    case ScriptOp::Gain:
    case ScriptOp::Reset:
    case ScriptOp::Undo:
    case ScriptOp::Redo:
    case ScriptOp::ExpectReady:
    case ScriptOp::MeasureSlider:
      return blend_command(c, state, host, log);
    case ScriptOp::Seek:
    case ScriptOp::Frame:
    case ScriptOp::Play:
    case ScriptOp::Pause:
    case ScriptOp::Speed:
      return playback_command(c, state);
    case ScriptOp::Render:
      for (int i = 0; i < c.ints[0]; ++i) host.render_frame(state, true);
      return Ok{};
    case ScriptOp::View:
    case ScriptOp::Ghost:
    case ScriptOp::Blend:
    case ScriptOp::Aligned:
    case ScriptOp::Graphs:
    case ScriptOp::Panel:
    case ScriptOp::Sliders:
    case ScriptOp::Follow:
    case ScriptOp::Help:
    case ScriptOp::Files:
    case ScriptOp::Contacts:
    case ScriptOp::ContactCleanup:
    case ScriptOp::FrameAll:
      view_command(c, state);
      return Ok{};
  }
  return Ok{};
}

Status run_script(const Script& script, AppState& state, ScriptHost& host, std::ostream& log) {
  for (const ScriptCommand& command : script.commands)
    if (Status s = run_command(command, state, host, log); !s) return s;
  return Ok{};
}

}  // namespace kosei
