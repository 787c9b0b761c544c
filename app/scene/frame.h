// What one frame shows, computed from the app state without touching GL: the posed skeletons,
// the trails of the hands and feet, the name labels, and the markers under planted feet.
#pragma once

#include <string>
#include <vector>

#include "app/editor/app_state.h"
#include "render/contact_markers.h"
#include "render/line_renderer.h"
#include "render/skeleton_renderer.h"

namespace kosei {

// A name drawn above a performer's head.
struct Label {
  glm::vec3 anchor;  // display space
  std::string text;
  glm::vec3 colour;  // sRGB
};

struct SceneFrame {
  std::vector<SkeletonPose> poses;
  std::vector<Polyline> trails;
  std::vector<Label> labels;
  // ViewOptions::show_contacts: one marker on the floor under every planted foot of a shown
  // actor (actor_contacts.h), in the actor's colour.
  std::vector<ContactMarker> contacts;
};

// Fills `out` for the playback time in `state` (only visible performers). `scratch` avoids
// reallocating the forward-kinematics buffer every frame.
void build_scene_frame(const AppState& state, std::vector<Transform>& scratch, SceneFrame& out);

}  // namespace kosei
