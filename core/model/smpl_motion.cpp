#include "core/model/smpl_motion.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/model/smpl_skeleton.h"

namespace kosei {
namespace {

constexpr size_t kPoseSize = 3 * kSmplJointCount;

Error problem(std::string message) {
  return Error{"", 0, "smpl_motion: " + std::move(message)};
}

// The shortest text that reads back as `v` ("0", "-2.5", "nan").
std::string number_text(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// The first non-finite number of `values` (rows of `width`), as "poses frame 3, joint 7 (l_ankle)"
// or "trans frame 3", or empty.
std::string first_non_finite(std::span<const double> values, size_t width, bool joints,
                             const char* what) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    std::string where = std::string(what) + " frame " + std::to_string(i / width);
    if (joints) {
      const size_t j = (i % width) / 3;
      where += ", joint " + std::to_string(j) + " (" + kSmplJoints[j].name + ")";
    }
    return where + " is not finite";
  }
  return {};
}

}  // namespace

Result<Motion> smpl_motion(std::span<const double> poses, std::span<const double> trans,
                           double fps) {
  if (!std::isfinite(fps) || fps <= 0.0)
    return problem("fps must be a finite number > 0, got " + number_text(fps));
  if (poses.empty() || poses.size() % kPoseSize != 0)
    return problem(
        "poses must hold 72 numbers (24 axis-angle rotations) per frame and at least "
        "one frame, got " +
        std::to_string(poses.size()) + " numbers");
  const size_t frames = poses.size() / kPoseSize;
  if (trans.size() != 3 * frames)
    return problem("trans must hold 3 numbers for each of the poses' " + std::to_string(frames) +
                   " frames (" + std::to_string(3 * frames) + "), got " +
                   std::to_string(trans.size()));
  if (std::string e = first_non_finite(poses, kPoseSize, true, "poses"); !e.empty())
    return problem(e);
  if (std::string e = first_non_finite(trans, 3, false, "trans"); !e.empty()) return problem(e);
  Motion m;
  m.skeleton = smpl_skeleton();
  m.frame_time = 1.0 / fps;
  m.resize(static_cast<int>(frames), false);
  const Vec3 pelvis = m.skeleton.offsets[0];
  for (size_t f = 0; f < frames; ++f) {
    m.root_positions[f] = pelvis + Vec3(trans[3 * f], trans[3 * f + 1], trans[3 * f + 2]);
    for (int j = 0; j < kSmplJointCount; ++j) {
      const double* r = &poses[f * kPoseSize + 3 * static_cast<size_t>(j)];
      m.rotation(static_cast<int>(f), j) = smpl_rotation(Vec3(r[0], r[1], r[2]));
    }
  }
  return m;
}

}  // namespace kosei
