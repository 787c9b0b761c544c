#include "core/model/body_map.h"

#include "core/base/json_error.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/base/file_io.h"
#include "core/model/body_map_search.h"
#include "core/model/joint_names.h"

namespace kosei {
namespace {

constexpr const char* kPartNames[kBodyPartCount] = {
    "waist", "chest", "head", "left_hand", "right_hand", "left_foot", "right_foot"};
constexpr const char* kLevelNames[] = {"names", "topology", "override"};

using body_map_detail::analyse;
using body_map_detail::chain_between;
using body_map_detail::find_by_names;
using body_map_detail::find_by_topology;
using body_map_detail::find_chest;
using body_map_detail::find_mirror_partners;
using body_map_detail::Finder;
using body_map_detail::idx;
using body_map_detail::is_below;
using body_map_detail::kByOverride;
using body_map_detail::kByTopology;
using body_map_detail::kFeet;
using body_map_detail::kNone;
using body_map_detail::Level;

// Chains from the waist to the head, hands and feet (from the root when there is no waist).
void fill_chains(const Skeleton& s, BodyMap& map) {
  for (int p = 0; p < kBodyPartCount; ++p) {
    map.chains[p].clear();
    const auto part = static_cast<BodyPart>(p);
    if (part == BodyPart::Waist || part == BodyPart::Chest || map.joints[p] < 0) continue;
    map.chains[p] = chain_between(s, map.joint(BodyPart::Waist), map.joints[p]);
  }
}

std::string worst_method(const std::array<Level, kBodyPartCount>& levels) {
  Level worst = kNone;
  for (Level l : levels) worst = std::max(worst, l);
  return kLevelNames[worst == kNone ? kByTopology : worst];
}

Result<nlohmann::json> parse_override(const std::string& path) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.error();
  try {
    return nlohmann::json::parse(*text, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{path, json_line_at(*text, e.byte),
                 "invalid JSON: " + json_error_message(e.what())};
  }
}

// Every part must lie below the waist, or the chains would not exist.
Status check_below_waist(const Skeleton& s, const BodyMap& map, const std::string& path) {
  const int waist = map.joint(BodyPart::Waist);
  if (waist < 0) return Ok{};
  for (int p = 1; p < kBodyPartCount; ++p) {
    const int j = map.joints[p];
    if (j >= 0 && (j == waist || !is_below(s, waist, j)))
      return Error{path, 0,
                   "body part '" + std::string(kPartNames[p]) + "' (joint '" + s.names[j] +
                       "') is not below the waist joint '" + s.names[waist] + "'"};
  }
  return Ok{};
}

// Total bone length of a chain (each joint's offset is the bone from its parent).
double chain_length(const Skeleton& s, const std::vector<int>& chain) {
  double sum = 0.0;
  for (int k : chain) sum += s.offsets[k].norm();
  return sum;
}

// The longest bone path from `j` down through its children and End Sites.
double longest_below(const Skeleton& s, const std::vector<std::vector<int>>& children, int j) {
  double best = s.end_sites[j] ? s.end_sites[j]->norm() : 0.0;
  for (int c : children[j])
    best = std::max(best, s.offsets[c].norm() + longest_below(s, children, c));
  return best;
}

// The head's top above the head joint: its End Site, or a chain-end child ("HeadTop_End").
double head_top(const Skeleton& s, const std::vector<std::vector<int>>& children, int head) {
  double best = s.end_sites[head] ? s.end_sites[head]->norm() : 0.0;
  for (int c : children[head])
    if (classify_joint_name(s.names[c]).kind == JointKind::End)
      best = std::max(best, s.offsets[c].norm() + longest_below(s, children, c));
  return best;
}

}  // namespace

const char* body_part_name(BodyPart part) {
  return kPartNames[idx(part)];
}

bool parse_body_part(const std::string& name, BodyPart& out) {
  for (int p = 0; p < kBodyPartCount; ++p)
    if (name == kPartNames[p]) {
      out = static_cast<BodyPart>(p);
      return true;
    }
  return false;
}

bool BodyMap::complete() const {
  for (BodyPart p : {BodyPart::Waist, BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot,
                     BodyPart::RightFoot})
    if (joint(p) < 0) return false;
  return true;
}

BodyMap find_body_map(const Skeleton& skeleton) {
  std::vector<JointName> names;
  for (const std::string& name : skeleton.names) names.push_back(classify_joint_name(name));
  Finder f{skeleton, analyse(skeleton), std::move(names)};
  find_by_names(f);
  find_by_topology(f);
  find_chest(f);
  BodyMap map;
  map.joints = f.joint;
  fill_chains(skeleton, map);
  map.mirror_partner = find_mirror_partners(skeleton, f.t);
  map.method = worst_method(f.level);
  return map;
}

Result<BodyMap> find_body_map(const Skeleton& skeleton, const std::string& override_path) {
  Result<nlohmann::json> doc = parse_override(override_path);
  if (!doc) return doc.error();
  if (!doc->is_object())
    return Error{override_path, 0, "expected a JSON object mapping body part names to joint names"};
  BodyMap map = find_body_map(skeleton);
  for (const auto& [key, value] : doc->items()) {
    BodyPart part;
    if (!parse_body_part(key, part))
      return Error{override_path, 0, "unknown body part '" + key + "'"};
    if (!value.is_string())
      return Error{override_path, 0, "body part '" + key + "' must map to a joint name (a string)"};
    const std::string name = value.get<std::string>();
    const int j = skeleton.find(name);
    if (j < 0) return Error{override_path, 0, "no joint named '" + name + "' in the skeleton"};
    map.joints[idx(part)] = j;
    map.method = kLevelNames[kByOverride];
  }
  fill_chains(skeleton, map);
  if (Status ok = check_below_waist(skeleton, map, override_path); !ok) return ok.error();
  return map;
}

double skeleton_height(const Skeleton& skeleton, const BodyMap& map) {
  const int n = skeleton.joint_count();
  const auto valid = [n](int j) { return j >= 0 && j < n; };
  const int waist = map.joint(BodyPart::Waist), head = map.joint(BodyPart::Head);
  const auto children = skeleton.children();
  double legs = 0.0;
  for (BodyPart foot : kFeet) {
    const int j = map.joint(foot);
    if (!valid(j) || !valid(waist)) continue;
    const std::vector<int> chain = chain_between(skeleton, waist, j);
    if (!chain.empty())
      legs = std::max(legs, chain_length(skeleton, chain) + longest_below(skeleton, children, j));
  }
  if (valid(waist) && valid(head) && legs > 0.0) {
    const std::vector<int> up = chain_between(skeleton, waist, head);
    if (!up.empty()) return chain_length(skeleton, up) + head_top(skeleton, children, head) + legs;
  }
  return analyse(skeleton).extent;
}

}  // namespace kosei
