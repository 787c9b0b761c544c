// Body map: which joints of an arbitrary skeleton are the waist, chest, head, hands and feet,
// and the chains of joints leading to them. Found from joint names in the common naming schemes
// (DAZ/CMU-BVH "hip, lHand, rFoot", Bandai "Hips, Hand_L, Foot_R", CMU ASF "Hips, LeftHand,
// RightFoot, LHipJoint", Mixamo "mixamorig:LeftHand", ...) with a fallback to topology, and
// optionally overridden by a JSON file.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/model/skeleton.h"

namespace kosei {

enum class BodyPart : int { Waist, Chest, Head, LeftHand, RightHand, LeftFoot, RightFoot };
inline constexpr int kBodyPartCount = 7;
// Snake-case name used in JSON and on the command line: "waist", "left_hand", ...
const char* body_part_name(BodyPart part);
// Parses a body_part_name(); returns false when `name` is not one.
bool parse_body_part(const std::string& name, BodyPart& out);

struct BodyMap {
  // Joint index for each BodyPart (index by static_cast<int>(part)); -1 if not found.
  std::array<int, kBodyPartCount> joints{-1, -1, -1, -1, -1, -1, -1};
  // For hands, feet and head: the joints from the waist (exclusive) down to the part (inclusive),
  // in order. Empty for waist and chest, and for parts not found.
  std::array<std::vector<int>, kBodyPartCount> chains;
  // For every joint, its left/right counterpart (itself for joints on the midline or unpaired).
  std::vector<int> mirror_partner;
  // How the map was found: "names", "topology" or "override" (parts may mix; this is the worst).
  std::string method;

  int joint(BodyPart part) const { return joints[static_cast<int>(part)]; }
  bool complete() const;  // waist, both hands and both feet found
};

// Finds the body map of `skeleton` from names, falling back to topology for parts the names do
// not reveal.
BodyMap find_body_map(const Skeleton& skeleton);

// Like find_body_map, then applies an override file: a JSON object mapping body part names to
// joint names, e.g. {"left_hand": "LWrist", "waist": "pelvis"}. Errors name the file and the
// unknown part or joint.
Result<BodyMap> find_body_map(const Skeleton& skeleton, const std::string& override_path);

// Standing height of the skeleton in file units: the bone-length path from the top of the head
// (its End Site if any) down through the waist to the lowest point of the longer leg (the foot's
// End Site or toe). Falls back to the extent of the rest pose when the map is incomplete.
double skeleton_height(const Skeleton& skeleton, const BodyMap& map);

}  // namespace kosei
