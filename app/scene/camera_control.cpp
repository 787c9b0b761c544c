#include "app/scene/camera_control.h"

#include <algorithm>

#include "app/scene/layout.h"

namespace kosei {

namespace {

constexpr float kFollowMargin = 0.5f;  // metres around the current poses when following

}  // namespace

void apply_view_input(OrbitCamera& camera, const ViewInput& input, float viewport_height) {
  const bool pan = input.middle || (input.left && input.shift);
  if (pan)
    camera_pan(camera, input.drag.x, input.drag.y, viewport_height);
  else if (input.left)
    camera_orbit(camera, input.drag.x, input.drag.y);
  if (input.wheel != 0.0f) camera_zoom(camera, input.wheel);
}

void frame_all(AppState& state, float aspect, const ScreenRegion& region) {
  OrbitCamera& camera = state.camera;
  camera.yaw = 0.32f;
  camera.pitch = 0.24f;
  Box box = scene_box(state);
  const Box now = current_box(state);
  state.view.follow = !now.empty() && any_actor_travels(state);
  if (state.view.follow) {
    box = now;
    box.lo -= glm::vec3(kFollowMargin, 0.0f, kFollowMargin);
    box.hi += glm::vec3(kFollowMargin, 0.0f, kFollowMargin);
  }
  if (box.empty()) {
    box.add({-1.0f, 0.0f, -1.0f});
    box.add({1.0f, 1.8f, 1.0f});
  }
  box.lo.y = 0.0f;  // keep the feet on screen even when the sweep starts above the floor
  camera_frame_box(camera, box.lo, box.hi, aspect, region);
  state.follow_anchor = performers_centre(state);
}

void follow_performers(AppState& state) {
  const glm::vec3 centre = performers_centre(state);
  if (state.view.follow) {
    state.camera.target.x += centre.x - state.follow_anchor.x;
    state.camera.target.z += centre.z - state.follow_anchor.z;
  }
  state.follow_anchor = centre;
}

}  // namespace kosei
