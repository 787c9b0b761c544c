#include "app/scene/frame.h"

#include <algorithm>

#include "app/editor/actors.h"
#include "app/editor/playback.h"
#include "app/scene/actor_contacts.h"
#include "app/scene/layout.h"

namespace kosei {

namespace {

// Largest bone radius as a fraction of standing height.
constexpr float kThicknessPerHeight = 0.022f;
constexpr float kLabelClearance = 0.16f;  // metres above the top of the head
constexpr int kMaxTrailPoints = 64;
constexpr float kGhostOpacity = 0.35f;
constexpr float kLabelStack = 0.22f;        // metres between stacked labels of overlaid actors
constexpr float kMarkerPerHeight = 0.075f;  // contact marker radius as a fraction of height
constexpr float kMarkerLift = 0.004f;       // metres above the floor

void append_trails(const Performer& p, int frame, const ViewOptions& view,
                   std::vector<Transform>& scratch, std::vector<Polyline>& out) {
  if (p.trail_joints.empty() || view.trail_seconds <= 0.0f) return;
  const Motion& m = p.motion;
  const int span = static_cast<int>(view.trail_seconds / m.frame_time);
  const int first = std::max(0, frame - span);
  if (frame - first < 2) return;
  const int step = std::max(1, (frame - first) / kMaxTrailPoints);
  const size_t base = out.size();
  for (size_t i = 0; i < p.trail_joints.size(); ++i)
    out.push_back({{}, glm::vec4(glm::mix(p.colour, glm::vec3(1.0f), 0.25f), 0.75f), 0.012f});
  // Step back from the current frame so that the newest point is exactly the joint.
  std::vector<int> frames;
  for (int f = frame; f >= first; f -= step) frames.push_back(f);
  std::reverse(frames.begin(), frames.end());
  for (int f : frames) {
    world_transforms(m, f, scratch);
    for (size_t i = 0; i < p.trail_joints.size(); ++i)
      out[base + i].points.push_back(to_display(p, scratch[p.trail_joints[i]].translation));
  }
}

}  // namespace

namespace {

SkeletonStyle actor_style(const Performer& p, const ViewOptions& view) {
  const float height_m = static_cast<float>(p.height * p.unit.metres_per_unit);
  SkeletonStyle style;
  style.colour = p.colour;
  style.thickness = std::max(0.004f, kThicknessPerHeight * height_m) * view.bone_thickness;
  style.head_joint = p.head_joint;
  return style;
}

// The label above the pose's top; `lift` metres higher (overlaid actors stack their labels).
void add_label(const SkeletonPose& pose, const Performer& p, float lift, std::vector<Label>& out) {
  if (pose.joints.empty()) return;
  glm::vec3 top(0.0f, -1e30f, 0.0f);
  glm::vec3 sum(0.0f);
  for (const glm::vec4& joint : pose.joints) {
    if (joint.y > top.y) top = glm::vec3(joint);
    sum += glm::vec3(joint);
  }
  const glm::vec3 centre = sum / static_cast<float>(pose.joints.size());
  out.push_back({{centre.x, top.y + kLabelClearance + lift, centre.z}, p.name, p.colour});
}

// The blend's basic motion at the blend's frame and placement, translucent.
void add_ghost(const AppState& state, int frame, std::vector<Transform>& scratch, SceneFrame& out) {
  const Performer& ghost = state.ghost_actor;
  if (ghost.motion.frame_count < 1) return;
  world_transforms(ghost.motion, std::min(frame, ghost.motion.frame_count - 1), scratch);
  SkeletonStyle style = actor_style(ghost, state.view);
  style.opacity = kGhostOpacity;
  out.poses.push_back(
      make_skeleton_pose(ghost.motion.skeleton, scratch, placement(state.blend_actor), style));
}

// Markers under the planted feet of `p`, posed by `world` at its shown frame.
void add_contact_markers(const AppState& state, const Performer& p,
                         std::span<const Transform> world, std::vector<ContactMarker>& out) {
  const GroundContacts* contacts = actor_contacts(state, p);
  const int frame = contact_frame_now(state, p);
  if (contacts == nullptr || frame < 0) return;
  const float radius =
      std::max(0.03f, kMarkerPerHeight * static_cast<float>(p.height * p.unit.metres_per_unit));
  for (int side = 0; side < 2; ++side) {
    if (!contacts->feet[static_cast<size_t>(side)].planted[static_cast<size_t>(frame)]) continue;
    glm::vec3 at;
    if (foot_marker_point(p, *contacts, side, world, kMarkerLift, at))
      out.push_back({at, radius, glm::vec4(p.colour, 0.9f)});
  }
}

}  // namespace

void build_scene_frame(const AppState& state, std::vector<Transform>& scratch, SceneFrame& out) {
  out.poses.clear();
  out.trails.clear();
  out.labels.clear();
  out.contacts.clear();
  int drawn = 0;
  for (const Performer* actor : actors(state)) {
    const Performer& p = *actor;
    if (!p.visible || p.motion.frame_count < 1) continue;
    const int frame = shown_frame(state, p);
    if (state.view.show_trails) append_trails(p, frame, state.view, scratch, out.trails);
    world_transforms(p.motion, frame, scratch);
    out.poses.push_back(
        make_skeleton_pose(p.motion.skeleton, scratch, placement(p), actor_style(p, state.view)));
    if (state.view.show_contacts) add_contact_markers(state, p, scratch, out.contacts);
    const float lift = state.view.side_by_side ? 0.0f : kLabelStack * static_cast<float>(drawn++);
    add_label(out.poses.back(), p, lift, out.labels);
    if (actor == &state.blend_actor && state.view.show_ghost) add_ghost(state, frame, scratch, out);
  }
}

}  // namespace kosei
