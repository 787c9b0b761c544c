#include "app/platform/viewer_frame.h"

#include <algorithm>

#include "app/editor/actors.h"
#include "app/editor/app_commands.h"
#include "app/editor/performers.h"
#include "app/editor/playback.h"
#include "app/scene/layout.h"
#include "app/ui/panels.h"

namespace kosei {

void apply_requests(AppState& state, int width, int height) {
  sync_blend_actors(state);
  Requests& r = state.requests;
  if (r.remirror) {
    for (Performer& p : state.performers) apply_mirroring(p);
    r.relayout = true;
  }
  if (r.relayout) layout_performers(state);
  if (r.frame_camera) {
    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    frame_all(state, aspect, free_view_region(state.view, width, height));
  }
  r.frame_camera = r.relayout = r.remirror = false;
}

void render_viewer_frame(AppState& state, ViewerResources& resources, int width, int height,
                         const ViewInput& input) {
  carry_out_file_requests(state);
  resources.analysis.update(state);  // may adopt a finished analysis into state.blend
  apply_requests(state, width, height);
  follow_performers(state);
  apply_view_input(state.camera, input, static_cast<float>(height));
  const CameraView view = camera_view(state.camera, width, height);
  const PlaybackTimeline timeline = make_timeline(state);
  build_scene_frame(state, resources.scratch, resources.frame);
  const long revision = state.blend.revision();
  draw_ui(state, timeline, resources.frame.labels, view);
  // A slider moved in this UI pass: show the new blend in this very frame, not the next (the
  // labels, already laid out, follow one frame later).
  if (state.blend.revision() != revision) {
    sync_blend_actors(state);
    build_scene_frame(state, resources.scratch, resources.frame);
  }
  glViewport(0, 0, width, height);
  resources.scene.draw(resources.frame, state, view);
}

}  // namespace kosei
