// Where performers stand: each in its own lane along X (side by side) or at its captured place,
// and the box the camera frames. Display space is metres, Y up.
#pragma once

#include <glm/glm.hpp>

#include "app/app_state.h"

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

// Display-space position of a file-space point: scaled to metres, then moved by `offset`.
glm::vec3 to_display(const Vec3& p, double metres_per_unit, const glm::vec3& offset);
// The same for a point of `performer` (its unit and lane offset).
glm::vec3 to_display(const Performer& performer, const Vec3& p);

// The box swept by the performer's drawn bones over its motion (sampled at most 240 frames), in
// display space without the lane offset.
Box performer_sweep(const Performer& performer);

// Sets every performer's offset. Side by side: each sweep is centred on its own lane, lanes are
// packed left to right along X with a gap and centred on the origin, Z centred on 0. Otherwise
// performers keep their captured placement, the group centred on the origin.
void layout_performers(AppState& state);

// The box of every visible performer over its whole motion, lane offsets included.
Box scene_box(const AppState& state);

// The box of every visible performer's drawn bones at the current playback time.
Box current_box(const AppState& state);

// The mean of the visible performers' pose centres (the middle of each one's drawn bones) at the
// current playback time; the origin when none is visible.
glm::vec3 performers_centre(const AppState& state);

}  // namespace kosei
