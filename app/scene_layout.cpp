#include "app/scene_layout.h"

#include <algorithm>

#include "app/playback.h"
#include "render/skeleton_renderer.h"

namespace kosei {

glm::vec3 to_display(const Vec3& p, double metres_per_unit, const glm::vec3& offset) {
  const Vec3 scaled = p * metres_per_unit;
  return glm::vec3(static_cast<float>(scaled.x()), static_cast<float>(scaled.y()),
                   static_cast<float>(scaled.z())) +
         offset;
}

glm::vec3 to_display(const Performer& performer, const Vec3& p) {
  return to_display(p, performer.unit.metres_per_unit, performer.offset);
}

namespace {

constexpr float kLaneGap = 0.5f;       // metres between neighbouring sweeps
constexpr float kMinLaneWidth = 0.9f;  // metres, so that still performers are not crowded

// Adds the drawn bones of `performer` at `frame` (so a placement joint such as Bandai's
// joint_Root at the origin, which is not drawn, does not count).
void add_pose(Box& box, const Performer& performer, int frame, const glm::vec3& offset,
              std::vector<Transform>& scratch) {
  world_transforms(performer.motion, frame, scratch);
  const SkeletonPose pose = make_skeleton_pose(performer.motion.skeleton, scratch,
                                               performer.unit.metres_per_unit, offset, {});
  for (const BoneSegment& bone : pose.bones) {
    box.add(bone.from);
    box.add(bone.to);
  }
}

}  // namespace

Box performer_sweep(const Performer& performer) {
  Box box;
  const Motion& m = performer.motion;
  const int step = std::max(1, m.frame_count / 240);
  std::vector<Transform> scratch;
  for (int f = 0; f < m.frame_count; f += step)
    add_pose(box, performer, f, glm::vec3(0.0f), scratch);
  return box;
}

void layout_performers(AppState& state) {
  std::vector<Box> sweeps;
  for (const Performer& p : state.performers) sweeps.push_back(performer_sweep(p));
  if (state.view.side_by_side) {
    std::vector<float> widths;
    float total = 0.0f;
    for (const Box& b : sweeps) {
      widths.push_back(b.empty() ? kMinLaneWidth : std::max(kMinLaneWidth, b.hi.x - b.lo.x));
      total += widths.back();
    }
    total += kLaneGap * static_cast<float>(std::max<size_t>(sweeps.size(), 1) - 1);
    float left = -0.5f * total;
    for (size_t i = 0; i < sweeps.size(); ++i) {
      const Box& b = sweeps[i];
      const glm::vec3 centre = b.empty() ? glm::vec3(0.0f) : (b.lo + b.hi) * 0.5f;
      state.performers[i].offset = {left + 0.5f * widths[i] - centre.x, 0.0f, -centre.z};
      left += widths[i] + kLaneGap;
    }
  } else {
    Box all;
    for (const Box& b : sweeps)
      if (!b.empty()) all.add(b.lo), all.add(b.hi);
    const glm::vec3 centre = all.empty() ? glm::vec3(0.0f) : (all.lo + all.hi) * 0.5f;
    for (Performer& p : state.performers) p.offset = {-centre.x, 0.0f, -centre.z};
  }
}

Box scene_box(const AppState& state) {
  Box box;
  for (const Performer& p : state.performers) {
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
  for (const Performer& p : state.performers) {
    if (!p.visible || p.motion.frame_count < 1) continue;
    add_pose(box, p, frame_at(p.motion, state.playback.time), p.offset, scratch);
  }
  return box;
}

glm::vec3 performers_centre(const AppState& state) {
  glm::vec3 sum(0.0f);
  int count = 0;
  std::vector<Transform> scratch;
  for (const Performer& p : state.performers) {
    if (!p.visible || p.motion.frame_count < 1) continue;
    Box box;
    add_pose(box, p, frame_at(p.motion, state.playback.time), p.offset, scratch);
    if (box.empty()) continue;
    sum += (box.lo + box.hi) * 0.5f;
    ++count;
  }
  return count > 0 ? sum / static_cast<float>(count) : glm::vec3(0.0f);
}

}  // namespace kosei
