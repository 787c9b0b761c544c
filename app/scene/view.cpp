#include "app/scene/view.h"

namespace kosei {

Status SceneView::init() {
  if (Status s = backdrop_.init(); !s) return s;
  if (Status s = floor_.init(); !s) return s;
  if (Status s = skeletons_.init(); !s) return s;
  if (Status s = markers_.init(); !s) return s;
  return lines_.init();
}

void SceneView::draw(const SceneFrame& frame, const AppState& state, const CameraView& view) {
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_MULTISAMPLE);
  backdrop_.draw({});
  if (state.view.show_floor) {
    FloorStyle floor;
    floor.centre = {state.camera.target.x, 0.0f, state.camera.target.z};
    floor.fade_radius = std::max(8.0f, state.camera.distance * 2.2f);
    floor_.draw(view, floor);
  }
  SkeletonLighting lighting;
  if (!state.view.show_shadows || !state.view.show_floor) lighting.shadow_strength = 0.0f;
  skeletons_.draw(frame.poses, view, lighting);
  markers_.draw(frame.contacts, view);
  if (state.view.show_trails) lines_.draw(frame.trails, view);
}

}  // namespace kosei
