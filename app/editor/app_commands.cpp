#include "app/editor/app_commands.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "app/editor/analysis_runner.h"
#include "app/editor/file_window.h"
#include "app/editor/performers.h"
#include "core/base/file_io.h"
#include "core/figures/figure_svg.h"
#include "core/figures/svg_document.h"
#include "core/formats/motion_io.h"

namespace kosei {

namespace {

// The performers' files (the demo has none).
std::vector<std::string> input_files(const AppState& state) {
  std::vector<std::string> files;
  for (const Performer& p : state.performers)
    if (std::filesystem::exists(p.source)) files.push_back(p.source);
  return files;
}

// Forgets everything computed from the performers (they changed).
void reset_derived(AppState& state) {
  state.blend.clear();
  state.analysis.result.reset();
  state.analysis.hovered_segment = -1;
  state.playback.time = 0.0;
  state.requests.relayout = true;
  state.requests.frame_camera = true;
}

void load_files(AppState& state, const std::vector<std::string>& files,
                const std::vector<int>& mirror) {
  const size_t errors_before = state.errors.size();
  load_file_performers(state, files, mirror);
  for (Performer& p : state.performers) apply_mirroring(p);
  for (const Performer& p : state.performers)
    if (std::find(files.begin(), files.end(), p.source) != files.end())
      note_opened(state.files, p.source);
  for (size_t i = errors_before; i < state.errors.size(); ++i) notify(state, state.errors[i], true);
  reset_derived(state);
}

void open_files(AppState& state, const std::vector<std::string>& files) {
  state.performers.clear();
  state.errors.clear();
  state.blend_view.pending.reset();
  load_files(state, files, {});
}

AnalysisSettings settings_of(const AnalysisOptions& o, AppState& state) {
  AnalysisSettings s;
  s.reference = o.reference;
  s.per_part = o.per_part;
  if (!o.effectors.empty()) s.effector = static_cast<int>(o.effectors.front());
  if (!o.per_part && o.effectors.size() > 1)
    notify(state,
           "the viewer aligns on one effector: using " +
               std::string(body_part_name(o.effectors.front())),
           false);
  s.alpha = o.dtw.alpha;
  s.beta = o.dtw.beta;
  s.gaussians = o.mixture.components;
  s.smoothing_s = o.velocity.smoothing_s;
  return s;
}

void load_session_file(AppState& state, const std::string& path) {
  Result<Session> session = load_session(path);
  if (!session) return notify(state, session.error().what(), true);
  if (path == state.restoring) {  // a crashed session's autosave: ours from now on
    std::error_code ec;
    std::filesystem::remove(path, ec);
    state.restoring.clear();
  }
  if (!session->reference_skeleton_path.empty())
    notify(state, path + ": the viewer normalises to the reference performer's own skeleton",
           false);
  state.performers.clear();
  state.errors.clear();
  load_files(state, session->inputs, session->options.mirrored);
  if (state.performers.size() != session->inputs.size())
    return notify(state, path + ": not every input could be loaded", true);
  state.analysis.settings = settings_of(session->options, state);
  state.blend_view.pending = session->ratios;
  state.blend.set_contact_cleanup(session->contact_cleanup);
  note_opened(state.files, path);
  notify(state, "loaded session " + path, false);
}

void save_session_file(AppState& state, const std::string& path) {
  Result<Session> session = current_session(state);
  if (!session) return notify(state, session.error().what(), true);
  for (const std::string& input : session->inputs)
    if (same_file(input, path))
      return notify(state, path + ": refusing to overwrite an input file", true);
  if (Status s = save_session(*session, path); !s) return notify(state, s.error().what(), true);
  notify(state, "saved session " + path, false);
}

void save_graphs_svg(AppState& state, const std::string& path) {
  if (!state.analysis.result) return notify(state, path + ": no analysis to draw yet", true);
  FigureOptions options;
  for (const Performer& p : state.performers)
    options.performer_colours.push_back(svg_hex_colour(p.colour.r, p.colour.g, p.colour.b));
  const std::string svg = analysis_figure_svg(*state.analysis.result, options);
  for (const std::string& input : input_files(state))
    if (same_file(input, path))
      return notify(state, path + ": refusing to overwrite an input file", true);
  if (Status s = write_file_atomic(path, svg); !s) return notify(state, s.error().what(), true);
  notify(state, "saved graphs " + path, false);
}

}  // namespace

void notify(AppState& state, std::string text, bool error) {
  (error ? std::cerr : std::cout) << "kosei: " << (error ? "error: " : "") << text << "\n";
  state.notices.push_back({std::move(text), error});
  constexpr size_t kMaxNotices = 8;
  if (state.notices.size() > kMaxNotices)
    state.notices.erase(state.notices.begin(), state.notices.end() - kMaxNotices);
}

Status export_blend(const AppState& state, const std::string& path) {
  if (!state.blend.ready()) return Error{path, 0, "no blend to export yet (the analysis runs)"};
  return save_motion(state.blend.motion(), path, input_files(state));
}

Result<Session> current_session(const AppState& state) {
  Session session;
  for (const Performer& p : state.performers) {
    if (!std::filesystem::exists(p.source))
      return Error{"", 0,
                   "cannot save a session of the built-in demo (it has no files): write it with "
                   "'kosei-cli demo -o DIR' and open those"};
    session.inputs.push_back(std::filesystem::absolute(p.source).lexically_normal().string());
  }
  const AnalysisRequest request = make_analysis_request(state);
  session.options = request.options;
  session.options.progress = nullptr;
  if (state.blend.ready()) session.ratios = state.blend.ratios();
  session.contact_cleanup = state.blend.contact_cleanup();
  return session;
}

void carry_out_file_requests(AppState& state) {
  Requests& r = state.requests;
  if (!r.open_files.empty()) open_files(state, std::exchange(r.open_files, {}));
  if (!r.add_files.empty()) load_files(state, std::exchange(r.add_files, {}), {});
  if (!r.load_session.empty()) load_session_file(state, std::exchange(r.load_session, {}));
  if (!r.save_session.empty()) save_session_file(state, std::exchange(r.save_session, {}));
  if (!r.export_blend.empty()) {
    const std::string path = std::exchange(r.export_blend, {});
    if (Status s = export_blend(state, path); !s)
      notify(state, s.error().what(), true);
    else
      notify(state, "exported the blend to " + path, false);
  }
  if (file_extension(r.save_graphs) == ".svg")
    save_graphs_svg(state, std::exchange(r.save_graphs, {}));
}

}  // namespace kosei
