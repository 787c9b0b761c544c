#include "core/model/skeleton.h"

#include <unordered_set>

namespace kosei {

const char* channel_name(Channel c) {
  static constexpr const char* kNames[] = {"Xposition", "Yposition", "Zposition",
                                           "Xrotation", "Yrotation", "Zrotation"};
  return kNames[static_cast<int>(c)];
}

int Skeleton::find(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (names[j] == name) return j;
  return -1;
}

std::vector<std::vector<int>> Skeleton::children() const {
  std::vector<std::vector<int>> out(names.size());
  for (int j = 1; j < joint_count(); ++j) out[parents[j]].push_back(j);
  return out;
}

bool Skeleton::has_position_channels(int joint) const {
  for (Channel c : channels[joint])
    if (!channel_is_rotation(c)) return true;
  return false;
}

int Skeleton::add_joint(std::string name, int parent, const Vec3& offset,
                        std::vector<Channel> channel_layout) {
  names.push_back(std::move(name));
  parents.push_back(parent);
  offsets.push_back(offset);
  channels.push_back(std::move(channel_layout));
  end_sites.emplace_back(std::nullopt);
  return joint_count() - 1;
}

namespace {

// The first problem validate_skeleton() reports, empty when there is none.
std::string skeleton_problem(const Skeleton& s) {
  const size_t n = s.names.size();
  if (n == 0) return "skeleton has no joints";
  if (s.parents.size() != n || s.offsets.size() != n || s.channels.size() != n ||
      s.end_sites.size() != n)
    return "skeleton arrays have different sizes";
  if (s.parents[0] != -1) return "first joint must be the root (parent -1)";
  std::unordered_set<std::string> seen;
  for (size_t j = 0; j < n; ++j) {
    if (j > 0 && (s.parents[j] < 0 || s.parents[j] >= static_cast<int>(j)))
      return "joint '" + s.names[j] + "' is not stored after its parent";
    if (s.names[j].empty()) return "joint " + std::to_string(j) + " has an empty name";
    if (!seen.insert(s.names[j]).second) return "joint name '" + s.names[j] + "' is used twice";
    if (!s.offsets[j].allFinite()) return "joint '" + s.names[j] + "' has a non-finite offset";
  }
  return {};
}

}  // namespace

Status validate_skeleton(const Skeleton& s) {
  return status_from_problem(skeleton_problem(s));
}

}  // namespace kosei
