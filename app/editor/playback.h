// The shared timeline of all performers: its length, its frame step, and moving along it.
#pragma once

#include <vector>

#include "app/editor/app_state.h"

namespace kosei {

// The timeline of the loaded performers: as long as the longest, stepping by the smallest frame
// time. With no performers: duration 0, step 1/30 s.
struct PlaybackTimeline {
  double duration = 0.0;
  double frame_time = 1.0 / 30.0;
  int frame_count = 1;  // steps from 0 to duration inclusive
};
PlaybackTimeline make_timeline(const std::vector<Performer>& performers);
// The timeline of what the view shows: the blend's when playing aligned (actors.h), else that
// of every actor (performers and the blend).
PlaybackTimeline make_timeline(const AppState& state);

// Advances playback by `seconds` of wall time (times the speed) when playing. At the end, wraps
// to the start when looping, otherwise stops on the last frame and pauses.
void advance_playback(Playback& playback, const PlaybackTimeline& timeline, double seconds);

// Moves by `frames` timeline steps (negative = backwards), pausing playback; wraps when looping.
void step_playback(Playback& playback, const PlaybackTimeline& timeline, int frames);

// The frame of `motion` shown at timeline time `t`: the nearest frame, clamped to the motion.
int frame_at(const Motion& motion, double t);

// The timeline step index at time `t`.
int timeline_frame(const PlaybackTimeline& timeline, double t);

}  // namespace kosei
