#include "app/scene/layout.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "app/editor/actors.h"
#include "app/editor/playback.h"
#include "render/skeleton_renderer.h"

namespace kosei {

namespace {

constexpr float kTravelling = 5.0f;    // metres of horizontal sweep
constexpr float kLaneGap = 0.5f;       // metres between neighbouring lanes
constexpr float kMinLaneWidth = 0.9f;  // metres, so that still performers are not crowded

// Adds the drawn bones of `performer` at `frame` under `to_display` (so a placement joint such
// as Bandai's joint_Root at the origin, which is not drawn, does not count).
void add_pose(Box& box, const Performer& performer, int frame, const glm::mat4& to_display,
              std::vector<Transform>& scratch) {
  world_transforms(performer.motion, frame, scratch);
  const SkeletonPose pose = make_skeleton_pose(performer.motion.skeleton, scratch, to_display, {});
  for (const BoneSegment& bone : pose.bones) {
    box.add(bone.from);
    box.add(bone.to);
  }
}

Box pose_box(const Performer& performer, int frame, const glm::mat4& to_display,
             std::vector<Transform>& scratch) {
  Box box;
  add_pose(box, performer, frame, to_display, scratch);
  return box;
}

glm::vec3 centre(const Box& b) {
  return b.empty() ? glm::vec3(0.0f) : (b.lo + b.hi) * 0.5f;
}

// The yaw that turns a travelling performer's path (first pose to last) towards +Z.
float travel_yaw(const Performer& p, std::vector<Transform>& scratch) {
  const glm::mat4 unturned =
      placement(p, glm::vec3(0.0f)) * glm::rotate(glm::mat4(1.0f), -p.yaw, glm::vec3(0, 1, 0));
  const glm::vec3 travel = centre(pose_box(p, p.motion.frame_count - 1, unturned, scratch)) -
                           centre(pose_box(p, 0, unturned, scratch));
  if (std::abs(travel.x) + std::abs(travel.z) < 1e-3f) return 0.0f;
  return -std::atan2(travel.x, travel.z);
}

// The box an actor occupies in its lane (its sweep, or its first pose when it travels, then turned
// to travel towards +Z), setting its yaw.
Box lane_box(Performer& p, std::vector<Transform>& scratch) {
  p.yaw = 0.0f;
  Box lane = performer_sweep(p);
  if (travels(lane) && p.motion.frame_count > 1) {
    p.yaw = travel_yaw(p, scratch);
    lane = pose_box(p, 0, placement(p, glm::vec3(0.0f)), scratch);
  }
  return lane;
}

float lane_width(const Box& b) {
  return b.empty() ? kMinLaneWidth : std::max(kMinLaneWidth, b.hi.x - b.lo.x);
}

void layout_side_by_side(const std::vector<Performer*>& shown) {
  std::vector<Transform> scratch;
  std::vector<Box> lanes;
  float total = 0.0f;
  for (Performer* p : shown) {
    lanes.push_back(lane_box(*p, scratch));
    total += lane_width(lanes.back());
  }
  total += kLaneGap * static_cast<float>(std::max<size_t>(lanes.size(), 1) - 1);
  float left = -0.5f * total;
  for (size_t i = 0; i < lanes.size(); ++i) {
    const float width = lane_width(lanes[i]);
    const glm::vec3 c = centre(lanes[i]);
    shown[i]->offset = {left + 0.5f * width - c.x, 0.0f, -c.z};
    left += width + kLaneGap;
  }
}

// Every actor in the same place: each centred on the origin as it would be in its lane.
void layout_overlaid(const std::vector<Performer*>& shown) {
  std::vector<Transform> scratch;
  for (Performer* p : shown) {
    const glm::vec3 c = centre(lane_box(*p, scratch));
    p->offset = {-c.x, 0.0f, -c.z};
  }
}

}  // namespace

bool travels(const Box& sweep) {
  return !sweep.empty() && std::max(sweep.hi.x - sweep.lo.x, sweep.hi.z - sweep.lo.z) > kTravelling;
}

bool any_actor_travels(const AppState& state) {
  for (const Performer* p : actors(state))
    if (p->visible && travels(performer_sweep(*p))) return true;
  return false;
}

glm::mat4 placement(const Performer& performer, const glm::vec3& offset) {
  const auto s = static_cast<float>(performer.unit.metres_per_unit);
  glm::mat4 m = glm::translate(glm::mat4(1.0f), offset);
  m = glm::rotate(m, performer.yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  return glm::scale(m, glm::vec3(s));
}

glm::mat4 placement(const Performer& performer) {
  return placement(performer, performer.offset);
}

glm::vec3 to_display(const Performer& performer, const Vec3& p) {
  const glm::vec4 q(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                    1.0f);
  return glm::vec3(placement(performer) * q);
}

Box performer_sweep(const Performer& performer) {
  Box box;
  const Motion& m = performer.motion;
  const int step = std::max(1, m.frame_count / 240);
  const glm::mat4 unplaced = placement(performer, glm::vec3(0.0f));
  std::vector<Transform> scratch;
  for (int f = 0; f < m.frame_count; f += step) add_pose(box, performer, f, unplaced, scratch);
  return box;
}

void layout_performers(AppState& state) {
  const std::vector<Performer*> shown = actors(state);
  if (state.view.side_by_side)
    layout_side_by_side(shown);
  else
    layout_overlaid(shown);
}

Box scene_box(const AppState& state) {
  Box box;
  for (const Performer* actor : actors(state)) {
    const Performer& p = *actor;
    if (!p.visible) continue;
    const Box sweep = performer_sweep(p);
    if (sweep.empty()) continue;
    box.add(sweep.lo + p.offset);
    box.add(sweep.hi + p.offset);
  }
  return box;
}

Box current_box(const AppState& state) {
  Box box;
  std::vector<Transform> scratch;
  for (const Performer* actor : actors(state)) {
    const Performer& p = *actor;
    if (!p.visible || p.motion.frame_count < 1) continue;
    add_pose(box, p, shown_frame(state, p), placement(p), scratch);
  }
  return box;
}

glm::vec3 performers_centre(const AppState& state) {
  glm::vec3 sum(0.0f);
  int count = 0;
  std::vector<Transform> scratch;
  for (const Performer* actor : actors(state)) {
    const Performer& p = *actor;
    if (!p.visible || p.motion.frame_count < 1) continue;
    const Box box = pose_box(p, shown_frame(state, p), placement(p), scratch);
    if (box.empty()) continue;
    sum += centre(box);
    ++count;
  }
  return count > 0 ? sum / static_cast<float>(count) : glm::vec3(0.0f);
}

}  // namespace kosei
