#include "app/editor/actors.h"

#include "app/editor/performers.h"
#include "app/editor/playback.h"

namespace kosei {

namespace {

constexpr glm::vec3 kGhostColour{0.80f, 0.84f, 0.92f};

}  // namespace

void sync_blend_actors(AppState& state) {
  if (state.blend_actor_revision == state.blend.revision()) return;
  state.blend_actor_revision = state.blend.revision();
  if (!state.blend.ready()) {
    if (state.blend_actor.motion.frame_count > 0) state.requests.relayout = true;
    state.blend_actor = Performer{};
    state.ghost_actor = Performer{};
    return;
  }
  const bool appeared = state.blend_actor.motion.frame_count == 0;
  if (appeared) {
    state.blend_actor = make_performer("blend", "blend", state.blend.motion(), kBlendColour);
    state.ghost_actor = make_performer("basic motion", "blend", state.blend.ghost(), kGhostColour);
    state.requests.relayout = true;
    state.requests.frame_camera = true;  // a new lane: show every actor
    return;
  }
  state.blend_actor.motion = state.blend.motion();
  state.ghost_actor.motion = state.blend.ghost();
}

bool blend_shown(const AppState& state) {
  return state.view.show_blend && state.blend.ready() && state.blend_actor.motion.frame_count > 0;
}

std::vector<Performer*> actors(AppState& state) {
  std::vector<Performer*> out;
  for (Performer& p : state.performers) out.push_back(&p);
  if (blend_shown(state)) out.push_back(&state.blend_actor);
  return out;
}

std::vector<const Performer*> actors(const AppState& state) {
  std::vector<const Performer*> out;
  for (const Performer& p : state.performers) out.push_back(&p);
  if (blend_shown(state)) out.push_back(&state.blend_actor);
  return out;
}

bool playing_aligned(const AppState& state) {
  return state.view.aligned && state.blend.ready() && state.blend_actor.motion.frame_count > 0;
}

int shown_frame(const AppState& state, const Performer& actor) {
  const double t = state.playback.time;
  if (!playing_aligned(state) || &actor == &state.blend_actor || &actor == &state.ghost_actor)
    return frame_at(actor.motion, t);
  const auto k = &actor - state.performers.data();
  if (k < 0 || k >= static_cast<long>(state.performers.size())) return frame_at(actor.motion, t);
  const double blend_frame = t / state.blend.motion().frame_time;
  const double x = state.blend.performer_frame(static_cast<int>(k), blend_frame);
  return frame_at(actor.motion, x / state.blend.analysis()->fps);
}

std::vector<double> boundary_times(const AppState& state, const Performer& actor) {
  std::vector<double> times;
  const bool blend = &actor == &state.blend_actor;
  if ((blend || playing_aligned(state)) && state.blend.ready()) {
    for (double e : state.blend.synthesiser().boundary_frames(0))
      times.push_back(e * state.blend.motion().frame_time);
    return times;
  }
  const Analysis* a = state.analysis.result.get();
  const auto k = &actor - state.performers.data();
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
