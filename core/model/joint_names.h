// Joint names: what a joint's name says about it in the common naming schemes (DAZ "lHand",
// Bandai "Hand_L", CMU ASF "LeftHand"/"LHipJoint", Mixamo "mixamorig:LeftHand", SMPL
// "left_wrist", 3ds Max "Bip01 L Hand", Blender "hand.L", Unreal "hand_l"), and the left/right
// pairing of joints that body maps and mirroring rely on.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/model/skeleton.h"

namespace kosei {

enum class Side : int { None, Left, Right };

// What a name identifies. Hand vs Wrist and Foot vs Toe are kept apart so that callers can prefer
// "hand" over "wrist" and the ankle-level "foot" over the toe.
enum class JointKind : int {
  Other,   // anything not listed below (arms, legs, twist bones, props, unknown names)
  End,     // a chain-end marker: "HeadTop_End", "LeftToe_End", "Bip01 HeadNub"
  Face,    // eyes, jaw and other face joints
  Finger,  // "lThumb1", "LeftHandIndex1", "LeftFingerBase", "index_01_l"
  Toe,     // "Toes_L", "LeftToeBase", "ball_l"
  Hand,    // "lHand", "Hand_L", "LeftHand", "hand.L"
  Wrist,   // "l_wrist", "Wrist_L", "left_wrist"
  Foot,    // "lFoot", "Foot_L", "L_Ankle", "left_ankle", "left_foot"
  Head,    // "head", "Head"
  Neck,    // "neck", "Neck1"
  Waist,   // unsided "hip", "Hips", "pelvis", "Bip01 Pelvis"
  Spine,   // "abdomen", "chest", "Spine2", "LowerBack", "UpperChest", "spine3"
};

struct JointName {
  Side side = Side::None;
  JointKind kind = JointKind::Other;
};

// Classifies one joint name. A namespace prefix ("mixamorig:", "rig|") is ignored. The name is
// split into words at separators (_ . - space), case changes ("lowerBack" -> lower, back;
// "LHipJoint" -> L, Hip, Joint) and digits; lower-case compounds are split with a small body-part
// vocabulary ("lefthand" -> left, hand; "toebase" -> toe, base). The side comes from a word
// "l"/"left"/"r"/"right" in any case, as prefix, suffix or middle word, or from an "l"/"r" prefix
// glued to a body word ("lhand"), so "lowerBack" and "Lowerarm" have no side but "leftEye" does.
JointName classify_joint_name(std::string_view name);

// The name with its left/right word swapped, keeping the case style: "lThumb1" -> "rThumb1",
// "Hand_L" -> "Hand_R", "mixamorig:LeftArm" -> "mixamorig:RightArm", "leftEye" -> "rightEye",
// "LHipJoint" -> "RHipJoint". Empty when the name has no side.
std::string mirror_joint_name(std::string_view name);

// For every joint, its counterpart found by mirror_joint_name() when a joint of that name exists
// and has the opposite side; the joint itself otherwise. The result is made consistent with
// make_partners_consistent().
std::vector<int> mirror_partners_by_name(const Skeleton& skeleton);

// Repairs a partner table in place so that mirroring can use it: partner.size() becomes
// joint_count() (missing or out-of-range entries become the joint itself), it is an involution
// (partner[partner[j]] == j), the root is its own partner, and pairs respect the hierarchy
// (partner[parents[j]] == parents[partner[j]]). Pairs that break a rule are split into two
// unpaired joints, repeatedly, until every rule holds.
void make_partners_consistent(const Skeleton& skeleton, std::vector<int>& partner);

}  // namespace kosei
