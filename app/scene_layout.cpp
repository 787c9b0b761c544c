#include "app/scene_layout.h"

#include <algorithm>

#include "app/playback.h"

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

Box performer_sweep(const Performer& performer) {
  const double scale = performer.unit.metres_per_unit;
  const glm::vec3 unplaced(0.0f);
  Box box;
  const Motion& m = performer.motion;
  const int step = std::max(1, m.frame_count / 240);
  std::vector<Vec3> positions;
  for (int f = 0; f < m.frame_count; f += step) {
    positions = end_site_positions(m, f);
    for (const Vec3& p : positions) box.add(to_display(p, scale, unplaced));
    positions = world_positions(m, f);
    for (const Vec3& p : positions) box.add(to_display(p, scale, unplaced));
  }
  return box;
}

namespace {

constexpr float kLaneGap = 0.5f;         // metres between neighbouring sweeps
constexpr float kMinLaneWidth = 0.9f;    // metres, so that still performers are not crowded

}  // namespace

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

}  // namespace kosei

namespace kosei {

Box current_box(const AppState& state) {
  Box box;
  for (const Performer& p : state.performers) {
    if (!p.visible || p.motion.frame_count < 1) continue;
    const int frame = frame_at(p.motion, state.playback.time);
    for (const Vec3& q : end_site_positions(p.motion, frame)) box.add(to_display(p, q));
  }
  return box;
}

glm::vec3 performers_centre(const AppState& state) {
  glm::vec3 sum(0.0f);
  int count = 0;
  for (const Performer& p : state.performers) {
    if (!p.visible || p.motion.frame_count < 1) continue;
    sum += to_display(p, p.motion.root_positions[frame_at(p.motion, state.playback.time)]);
    ++count;
  }
  return count > 0 ? sum / static_cast<float>(count) : glm::vec3(0.0f);
}

}  // namespace kosei
