// The actors the 3D view shows: every performer, then the blend (with its ghost, the blend's
// basic motion) when an analysis has been adopted, and which frame each shows at the playback
// time. With ViewOptions::aligned and a ready blend, the playback clock is the blend's and every
// performer shows the frame the synthesis's time warp maps the blend's frame to
// (BlendEditor::performer_frame), so the originals follow the blend segment by segment;
// otherwise every actor plays its own frames at its own rate.
#pragma once

#include <vector>

#include "app/editor/app_state.h"

namespace kosei {

// The colour of the blend actor (light lavender, apart from the performer palette).
inline constexpr glm::vec3 kBlendColour{0.90f, 0.86f, 1.0f};

// Keeps state.blend_actor and state.ghost_actor in step with state.blend (copies the motions
// when the blend's revision changed; relayouts when the blend appeared or changed length).
void sync_blend_actors(AppState& state);

// True when the blend actor is shown (a ready blend and ViewOptions::show_blend).
bool blend_shown(const AppState& state);

// Performers, then the blend actor when shown. Pointers into `state`.
std::vector<Performer*> actors(AppState& state);
std::vector<const Performer*> actors(const AppState& state);

// True when playback runs on the blend's clock (ViewOptions::aligned and a ready blend).
bool playing_aligned(const AppState& state);

// The frame `actor` (one of actors(state)) shows at the playback time.
int shown_frame(const AppState& state, const Performer& actor);

// The playback times (seconds on make_timeline(state)) of `actor`'s body segment boundaries:
// for a performer its own stop frames at its own clock, or, playing aligned, the blend's
// boundaries (every performer reaches boundary b when the blend does); for the blend its blended
// boundary frames. Empty before an analysis (or a blend, for the blend actor).
std::vector<double> boundary_times(const AppState& state, const Performer& actor);

// The reference performer's frame (at the analysis frame rate) at the playback time, for the
// graphs' cursor: the blend's warp when aligned, else the time times the analysis frame rate.
// Precondition: state.analysis.result is set.
double reference_frame_now(const AppState& state);

}  // namespace kosei
