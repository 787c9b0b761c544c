#include "app/scene_frame.h"

#include <algorithm>

#include "app/playback.h"
#include "app/scene_layout.h"

namespace kosei {

namespace {

// Largest bone radius as a fraction of standing height.
constexpr float kThicknessPerHeight = 0.022f;
constexpr float kLabelClearance = 0.16f;  // metres above the top of the head
constexpr int kMaxTrailPoints = 64;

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

void build_scene_frame(const AppState& state, std::vector<Transform>& scratch, SceneFrame& out) {
  out.poses.clear();
  out.trails.clear();
  out.labels.clear();
  for (const Performer& p : state.performers) {
    if (!p.visible || p.motion.frame_count < 1) continue;
    const int frame = frame_at(p.motion, state.playback.time);
    if (state.view.show_trails) append_trails(p, frame, state.view, scratch, out.trails);
    world_transforms(p.motion, frame, scratch);
    const float height_m = static_cast<float>(p.height * p.unit.metres_per_unit);
    SkeletonStyle style;
    style.colour = p.colour;
    style.thickness = std::max(0.004f, kThicknessPerHeight * height_m) * state.view.bone_thickness;
    style.head_joint = p.head_joint;
    out.poses.push_back(make_skeleton_pose(p.motion.skeleton, scratch, placement(p), style));
    glm::vec3 top(0.0f, -1e30f, 0.0f);
    glm::vec3 sum(0.0f);
    for (const glm::vec4& joint : out.poses.back().joints) {
      if (joint.y > top.y) top = glm::vec3(joint);
      sum += glm::vec3(joint);
    }
    if (!out.poses.back().joints.empty()) {
      const glm::vec3 centre = sum / static_cast<float>(out.poses.back().joints.size());
      out.labels.push_back({{centre.x, top.y + kLabelClearance, centre.z}, p.name, p.colour});
    }
  }
}

}  // namespace kosei
