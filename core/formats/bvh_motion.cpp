// BvhFile -> Motion: composes each joint's rotation channels in file order and replaces OFFSET
// components with position channels.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/base/file_io.h"
#include "core/formats/bvh.h"
#include "core/model/timebase.h"

namespace kosei {
namespace {

// q = q * R_axis(degrees), with the Hamilton product written out for an axis quaternion
// (cos h, sin h * e_axis): the inner loop of the import, so no general product and no temporaries.
void rotate_by_axis(std::array<double, 4>& q, Axis axis, double degrees) {
  const double half = 0.5 * deg_to_rad(degrees);
  const double c = std::cos(half), s = std::sin(half);
  const auto [w, x, y, z] = q;
  switch (axis) {
    case Axis::X:
      q = {w * c - x * s, x * c + w * s, y * c + z * s, z * c - y * s};
      break;
    case Axis::Y:
      q = {w * c - y * s, x * c - z * s, y * c + w * s, z * c + x * s};
      break;
    case Axis::Z:
      q = {w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s};
      break;
  }
}

// Problems a hand-built BvhFile may have that the parser rules out; empty when consistent.
std::string check_file(const BvhFile& file) {
  if (std::string s = problem_of(validate_skeleton(file.skeleton)); !s.empty()) return s;
  size_t channels = 0;
  for (const auto& layout : file.skeleton.channels) channels += layout.size();
  if (channels != static_cast<size_t>(file.channel_count))
    return "channel_count does not match the joints' channel layouts";
  if (file.frame_count < 0 || file.values.size() != channels * file.frame_count)
    return "the number of values is not frame_count x channel_count";
  if (!(file.frame_time > 0.0) || !std::isfinite(file.frame_time))
    return "frame time must be positive";
  if (!std::all_of(file.values.begin(), file.values.end(),
                   [](double v) { return std::isfinite(v); }))
    return "non-finite channel value";
  return {};
}

bool has_translated_joints(const Skeleton& s) {
  for (int j = 1; j < s.joint_count(); ++j)
    if (s.has_position_channels(j)) return true;
  return false;
}

// Converts one frame's row of channel values.
void convert_frame(const BvhFile& file, int frame, Motion& m) {
  const Skeleton& s = file.skeleton;
  const int joints = s.joint_count();
  const double* v = file.values.data() + static_cast<size_t>(frame) * file.channel_count;
  for (int j = 0; j < joints; ++j) {
    std::array<double, 4> q = {1.0, 0.0, 0.0, 0.0};  // w, x, y, z
    Vec3 t = s.offsets[j];
    for (Channel c : s.channels[j]) {
      if (channel_is_rotation(c))
        rotate_by_axis(q, channel_axis(c), *v);
      else
        t[static_cast<int>(channel_axis(c))] = *v;
      ++v;
    }
    m.rotation(frame, j) = Quat(q[0], q[1], q[2], q[3]).normalized();
    if (j == 0)
      m.root_positions[frame] = t;
    else if (!m.translations.empty())
      m.translations[static_cast<size_t>(frame) * joints + j] = t;
  }
}

}  // namespace

Result<Motion> motion_from_bvh(const BvhFile& file, const std::string& name) {
  if (std::string problem = check_file(file); !problem.empty()) return Error{name, 0, problem};
  Motion m;
  m.skeleton = file.skeleton;
  m.frame_time = normalise_frame_time(file.frame_time);
  m.resize(file.frame_count, has_translated_joints(file.skeleton));
  for (int f = 0; f < file.frame_count; ++f) convert_frame(file, f, m);
  return m;
}

Result<Motion> parse_bvh(std::string_view text, const std::string& name) {
  Result<BvhFile> file = parse_bvh_text(text, name);
  if (!file) return file.error();
  return motion_from_bvh(*file, name);
}

Result<Motion> load_bvh(const std::string& path) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.error();
  return parse_bvh(*text, path);
}

}  // namespace kosei
