#include "app/editor/performers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/editor/display_units.h"
#include "core/demo/demo.h"
#include "core/formats/motion_io.h"
#include "core/model/body_map.h"
#include "core/prepare/mirror.h"

namespace kosei {

namespace {

constexpr glm::vec3 kPalette[] = {
    {0.96f, 0.62f, 0.28f},  // amber
    {0.30f, 0.76f, 0.88f},  // sky blue
    {0.68f, 0.54f, 0.96f},  // violet
    {0.52f, 0.82f, 0.42f},  // green
    {0.94f, 0.46f, 0.58f},  // rose
    {0.92f, 0.84f, 0.40f},  // sand
};

}  // namespace

glm::vec3 performer_colour(int index) {
  constexpr int kCount = static_cast<int>(std::size(kPalette));
  return kPalette[((index % kCount) + kCount) % kCount];
}

namespace {

// Hands and feet, the end effectors whose paths the paper's analysis follows.
std::vector<int> end_effectors(const BodyMap& map) {
  std::vector<int> joints;
  for (BodyPart part :
       {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot, BodyPart::RightFoot}) {
    if (map.joint(part) >= 0) joints.push_back(map.joint(part));
  }
  return joints;
}

// Vertical extent of frame 0 (joints and End Sites) in file units.
double first_frame_stature(const Motion& motion) {
  if (motion.frame_count < 1) return 0.0;
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec3& p : end_site_positions(motion, 0))
    lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
  for (const Vec3& p : world_positions(motion, 0))
    lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
  return hi - lo;
}

}  // namespace

Performer make_performer(std::string name, std::string source, Motion motion, glm::vec3 colour) {
  Performer p;
  p.name = std::move(name);
  p.source = std::move(source);
  const BodyMap map = find_body_map(motion.skeleton);
  p.height = skeleton_height(motion.skeleton, map);
  p.unit = guess_length_unit(p.height);
  p.stature = first_frame_stature(motion);
  p.trail_joints = end_effectors(map);
  p.head_joint = map.joint(BodyPart::Head);
  p.colour = colour;
  p.original = std::move(motion);
  p.motion = p.original;
  return p;
}

void add_performer(AppState& state, std::string name, std::string source, Motion motion) {
  const glm::vec3 colour = performer_colour(static_cast<int>(state.performers.size()));
  state.performers.push_back(
      make_performer(std::move(name), std::move(source), std::move(motion), colour));
  state.requests.relayout = true;
  state.requests.frame_camera = true;
}

void load_demo_performers(AppState& state) {
  for (DemoPerformer& performer : generate_demo_pair())
    add_performer(state, performer.name, "built-in demo", std::move(performer.motion));
}

void load_file_performers(AppState& state, const std::vector<std::string>& files,
                          const std::vector<int>& mirror) {
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& path = files[i];
    Result<Motion> motion = load_motion(path);
    if (!motion) {
      state.errors.push_back(motion.error().what());
      continue;
    }
    if (std::string problem = problem_of(validate_motion(*motion)); !problem.empty()) {
      state.errors.push_back(path + ": " + problem);
      continue;
    }
    if (motion->frame_count < 1) {
      state.errors.push_back(path + ": the file has no frames");
      continue;
    }
    add_performer(state, std::filesystem::path(path).stem().string(), path,
                  std::move(motion).value());
    state.performers.back().mirrored =
        std::find(mirror.begin(), mirror.end(), static_cast<int>(i)) != mirror.end();
  }
}

void apply_mirroring(Performer& performer) {
  if (performer.shown_mirrored == performer.mirrored) return;
  performer.shown_mirrored = performer.mirrored;
  performer.motion = performer.mirrored ? mirror_motion(performer.original,
                                                        find_body_map(performer.original.skeleton))
                                        : performer.original;
}

}  // namespace kosei

namespace kosei {

void load_scene(AppState& state, const Options& options) {
  if (options.files.empty()) {
    load_demo_performers(state);
    for (int index : options.mirror)
      if (index >= 0 && index < static_cast<int>(state.performers.size()))
        state.performers[index].mirrored = true;
  } else {
    load_file_performers(state, options.files, options.mirror);
  }
  for (Performer& p : state.performers) apply_mirroring(p);
  state.playback.playing = !options.paused;
}

}  // namespace kosei
