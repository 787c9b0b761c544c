// Skeleton: the joint hierarchy of a motion, independent of any file format, plus each joint's
// BVH channel layout so an exporter can write the file back as it came in.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math.h"
#include "core/base/result.h"

namespace kosei {

// One animated degree of freedom of a joint, as BVH names them.
enum class Channel : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

inline bool channel_is_rotation(Channel c) {
  return c >= Channel::Xrotation;
}
inline Axis channel_axis(Channel c) {
  return static_cast<Axis>(static_cast<int>(c) % 3);
}
const char* channel_name(Channel c);  // "Xposition", ..., "Zrotation"

// Joints are stored depth-first: parents[0] == -1 and parents[j] < j for every other joint, so
// forward kinematics is one loop. Every per-joint vector has joint_count() entries.
struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<Vec3> offsets;  // rest translation relative to the parent (file units)
  // Channel layout per joint in file order (may be empty for a joint without channels).
  std::vector<std::vector<Channel>> channels;
  // Offset of the joint's "End Site" (a leaf marker without its own joint), if the file had one.
  std::vector<std::optional<Vec3>> end_sites;

  int joint_count() const { return static_cast<int>(names.size()); }
  // Index of the joint called `name` (exact match), or -1.
  int find(std::string_view name) const;
  // children()[j] lists the direct children of j in increasing order.
  std::vector<std::vector<int>> children() const;
  // True when the joint has at least one position channel (its translation is animated).
  bool has_position_channels(int joint) const;
  // Appends a joint; `parent` must be -1 for the first joint and an existing index otherwise.
  int add_joint(std::string name, int parent, const Vec3& offset,
                std::vector<Channel> channel_layout);
};

// Checks the invariants above (sizes agree, depth-first parents, unique non-empty names).
// Ok when valid, otherwise an Error describing the first problem.
Status validate_skeleton(const Skeleton& skeleton);

}  // namespace kosei
