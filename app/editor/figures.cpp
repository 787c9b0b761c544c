#include "app/editor/figures.h"

#include "app/editor/performers.h"
#include "app/editor/playback.h"

namespace kosei {

namespace {

constexpr glm::vec3 kGhostColour{0.80f, 0.84f, 0.92f};

}  // namespace

void sync_blend_figures(AppState& state) {
  if (state.blend_figure_revision == state.blend.revision()) return;
  state.blend_figure_revision = state.blend.revision();
  if (!state.blend.ready()) {
    if (state.blend_figure.motion.frame_count > 0) state.requests.relayout = true;
    state.blend_figure = Performer{};
    state.ghost_figure = Performer{};
    return;
  }
  const bool appeared = state.blend_figure.motion.frame_count == 0;
  if (appeared) {
    state.blend_figure = make_performer("blend", "blend", state.blend.motion(), kBlendColour);
    state.ghost_figure = make_performer("basic motion", "blend", state.blend.ghost(), kGhostColour);
    state.requests.relayout = true;
    state.requests.frame_camera = true;  // a new lane: show every figure
    return;
  }
  state.blend_figure.motion = state.blend.motion();
  state.ghost_figure.motion = state.blend.ghost();
}

bool blend_shown(const AppState& state) {
  return state.view.show_blend && state.blend.ready() && state.blend_figure.motion.frame_count > 0;
}

std::vector<Performer*> figures(AppState& state) {
  std::vector<Performer*> out;
  for (Performer& p : state.performers) out.push_back(&p);
  if (blend_shown(state)) out.push_back(&state.blend_figure);
  return out;
}

std::vector<const Performer*> figures(const AppState& state) {
  std::vector<const Performer*> out;
  for (const Performer& p : state.performers) out.push_back(&p);
  if (blend_shown(state)) out.push_back(&state.blend_figure);
  return out;
}

bool playing_aligned(const AppState& state) {
  return state.view.aligned && state.blend.ready() && state.blend_figure.motion.frame_count > 0;
}

int shown_frame(const AppState& state, const Performer& figure) {
  const double t = state.playback.time;
  if (!playing_aligned(state) || &figure == &state.blend_figure || &figure == &state.ghost_figure)
    return frame_at(figure.motion, t);
  const auto k = &figure - state.performers.data();
  if (k < 0 || k >= static_cast<long>(state.performers.size())) return frame_at(figure.motion, t);
  const double blend_frame = t / state.blend.motion().frame_time;
  const double x = state.blend.performer_frame(static_cast<int>(k), blend_frame);
  return frame_at(figure.motion, x / state.blend.analysis()->fps);
}

std::vector<double> boundary_times(const AppState& state, const Performer& figure) {
  std::vector<double> times;
  const bool blend = &figure == &state.blend_figure;
  if ((blend || playing_aligned(state)) && state.blend.ready()) {
    for (double e : state.blend.synthesiser().boundary_frames(0))
      times.push_back(e * state.blend.motion().frame_time);
    return times;
  }
  const Analysis* a = state.analysis.result.get();
  const auto k = &figure - state.performers.data();
  if (a == nullptr || blend || k < 0 || k >= static_cast<long>(a->performers.size())) return times;
  for (int f : a->performers[static_cast<size_t>(k)].segment_frames) times.push_back(f / a->fps);
  return times;
}

double reference_frame_now(const AppState& state) {
  const Analysis& a = *state.analysis.result;
  if (playing_aligned(state) && state.blend.analysis().get() == &a)
    return state.blend.performer_frame(a.reference,
                                       state.playback.time / state.blend.motion().frame_time);
  return state.playback.time * a.fps;
}

}  // namespace kosei
