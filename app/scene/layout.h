// Where performers stand: each in its own lane along X (side by side) or at its captured place,
// and the box the camera frames. Display space is metres, Y up.
#pragma once

#include <glm/glm.hpp>

#include "app/editor/app_state.h"

namespace kosei {

// An axis-aligned box; empty until a point is added.
struct Box {
  glm::vec3 lo{1e30f};
  glm::vec3 hi{-1e30f};
  bool empty() const { return lo.x > hi.x; }
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
};

// True when a sweep is too wide to frame at once (a walk across the capture volume): more than
// 5 m horizontally.
bool travels(const Box& sweep);

// True when some visible actor travels (its own sweep, not the lanes side by side).
bool any_actor_travels(const AppState& state);

// The file-to-display transform of `performer`: scale to metres, turn by its yaw, move by its
// offset (or by `offset` in the second form, e.g. zero to get the unplaced sweep).
glm::mat4 placement(const Performer& performer);
glm::mat4 placement(const Performer& performer, const glm::vec3& offset);
// Display-space position of a file-space point of `performer`.
glm::vec3 to_display(const Performer& performer, const Vec3& p);

// The box swept by the performer's drawn bones over its motion (sampled at most 240 frames), in
// display space with its yaw but without the lane offset.
Box performer_sweep(const Performer& performer);

// Sets every actor's yaw and offset (actors.h: the performers and the blend). An actor that
// travels is turned to travel towards +Z (towards the default camera) and centred on its first
// pose, so that walkers start side by side and walk the same way; others are centred on their
// sweep. Side by side: lanes are packed left to right along X with a gap and centred on the
// origin, Z centred on 0. Overlaid: every actor centred on the origin.
void layout_performers(AppState& state);

// The box of every visible actor over its whole motion, lane offsets included.
Box scene_box(const AppState& state);

// The box of every visible actor's drawn bones at the current playback time.
Box current_box(const AppState& state);

// The mean of the visible actors' pose centres (the middle of each one's drawn bones) at the
// current playback time; the origin when none is visible.
glm::vec3 performers_centre(const AppState& state);

}  // namespace kosei
