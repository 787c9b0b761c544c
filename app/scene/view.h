// Draws a SceneFrame with the render library: backdrop, floor, contact shadows, skeletons,
// ground contact markers and trails, into whatever framebuffer is bound (the window's or an
// offscreen target).
#pragma once

#include "app/editor/app_state.h"
#include "app/scene/frame.h"
#include "core/base/result.h"
#include "render/backdrop.h"
#include "render/contact_markers.h"
#include "render/floor_grid.h"
#include "render/line_renderer.h"
#include "render/skeleton_renderer.h"

namespace kosei {

class SceneView {
 public:
  // Creates the GPU resources; a GL 3.3 core context must be current. Errors carry shader logs.
  Status init();
  // Draws `frame` as seen by `view`, with the floor and options of `state`. The caller binds the
  // framebuffer and sets the viewport to view.viewport.
  void draw(const SceneFrame& frame, const AppState& state, const CameraView& view);

 private:
  Backdrop backdrop_;
  FloorGrid floor_;
  SkeletonRenderer skeletons_;
  LineRenderer lines_;
  ContactMarkerRenderer markers_;
};

}  // namespace kosei
