#include "core/model/body_map.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "core/formats/bvh.h"
#include "core/model/joint_names.h"
#include "core/model/smpl_skeleton.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// ---------------------------------------------------------------------------------------------
// Synthetic humanoids in T-pose (Y up, facing +Z, left = +X), one per naming scheme.

// What a joint is, which decides its rest offset.
enum class Role { Zero, Hip, Knee, Ankle, Toe, ToeEnd, Collar, Shoulder, Elbow, Wrist, Palm };

Vec3 left_offset(Role r) {
  switch (r) {
    case Role::Zero:
      return Vec3(0.0, 0.0, 0.0);
    case Role::Hip:
      return Vec3(0.09, -0.06, 0.0);
    case Role::Knee:
      return Vec3(0.0, -0.42, 0.01);
    case Role::Ankle:
      return Vec3(0.0, -0.40, -0.02);
    case Role::Toe:
      return Vec3(0.0, -0.06, 0.12);
    case Role::ToeEnd:
      return Vec3(0.0, 0.0, 0.05);
    case Role::Collar:
      return Vec3(0.03, 0.10, -0.02);
    case Role::Shoulder:
      return Vec3(0.13, 0.01, 0.0);
    case Role::Elbow:
      return Vec3(0.28, 0.0, 0.0);
    case Role::Wrist:
      return Vec3(0.25, 0.0, 0.0);
    case Role::Palm:
      return Vec3(0.08, 0.0, 0.0);
  }
  return Vec3::Zero();
}

struct Bone {
  std::string name;  // "$" is replaced by the long side word, "%" by the short one
  Role role;
};

struct Humanoid {
  std::string root;  // a joint above the waist (Bandai's joint_Root), or empty
  std::string waist;
  std::vector<std::string> spine;  // from the waist's child up to the joint the arms hang from
  std::vector<std::string> neck;   // from the neck up to the head
  std::vector<std::pair<std::string, Vec3>> head_children;  // leaves under the head ($/% sided)
  std::string long_side[2] = {"Left", "Right"};
  std::string short_side[2] = {"L", "R"};
  std::vector<Bone> leg;
  std::vector<Bone> arm;
  std::vector<std::vector<std::string>> fingers;  // chains under the last arm joint
  std::string prefix;                             // namespace, e.g. "mixamorig:"
};

std::string sided(const Humanoid& h, const std::string& pattern, int side) {
  std::string out;
  for (char c : pattern) {
    if (c == '$')
      out += h.long_side[side];
    else if (c == '%')
      out += h.short_side[side];
    else
      out += c;
  }
  return h.prefix + out;
}

Vec3 on_side(Vec3 left, int side) {
  if (side == 1) left.x() = -left.x();
  return left;
}

const std::vector<Channel> kRot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
const std::vector<Channel> kAll = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};

Skeleton build(const Humanoid& h) {
  Skeleton s;
  int parent = -1;
  if (!h.root.empty()) parent = s.add_joint(h.prefix + h.root, -1, Vec3::Zero(), kAll);
  const int waist = s.add_joint(h.prefix + h.waist, parent, Vec3(0, 0.95, 0), kAll);
  int chest = waist;
  for (const std::string& n : h.spine)
    chest = s.add_joint(h.prefix + n, chest, Vec3(0, 0.11, -0.01), kRot);
  int top = chest;
  for (size_t i = 0; i < h.neck.size(); ++i)
    top = s.add_joint(h.prefix + h.neck[i], top, i == 0 ? Vec3(0, 0.12, 0) : Vec3(0, 0.08, 0.01),
                      kRot);
  for (int side = 0; side < 2; ++side) {
    for (const auto& [name, offset] : h.head_children) {
      if (side == 1 && name.find_first_of("$%") == std::string::npos) continue;
      const int j = s.add_joint(sided(h, name, side), top, on_side(offset, side), kRot);
      s.end_sites[j] = Vec3(0, 0.01, 0);
    }
  }
  for (int side = 0; side < 2; ++side) {
    int j = chest;
    for (const Bone& b : h.arm)
      j = s.add_joint(sided(h, b.name, side), j, on_side(left_offset(b.role), side), kRot);
    for (size_t f = 0; f < h.fingers.size(); ++f) {
      int k = j;
      for (size_t i = 0; i < h.fingers[f].size(); ++i) {
        const Vec3 off =
            i == 0 ? Vec3(0.04, 0.0, 0.03 - 0.015 * static_cast<double>(f)) : Vec3(0.03, 0, 0);
        k = s.add_joint(sided(h, h.fingers[f][i], side), k, on_side(off, side), kRot);
      }
      s.end_sites[k] = on_side(Vec3(0.02, 0, 0), side);
    }
  }
  for (int side = 0; side < 2; ++side) {
    int j = waist;
    for (const Bone& b : h.leg)
      j = s.add_joint(sided(h, b.name, side), j, on_side(left_offset(b.role), side), kRot);
    s.end_sites[j] = Vec3(0, 0, 0.04);
  }
  EXPECT_EQ(problem_of(validate_skeleton(s)), "");
  return s;
}

Humanoid daz() {
  Humanoid h;
  h.waist = "hip";
  h.spine = {"abdomen", "chest"};
  h.neck = {"neck", "head"};
  h.head_children = {{"leftEye", Vec3(0.03, 0.06, 0.06)}, {"rightEye", Vec3(-0.03, 0.06, 0.06)}};
  h.short_side[0] = "l";
  h.short_side[1] = "r";
  h.leg = {{"%Buttock", Role::Hip},
           {"%Thigh", Role::Zero},
           {"%Shin", Role::Knee},
           {"%Foot", Role::Ankle}};
  h.arm = {{"%Collar", Role::Collar},
           {"%Shldr", Role::Shoulder},
           {"%ForeArm", Role::Elbow},
           {"%Hand", Role::Wrist}};
  h.fingers = {{"%Thumb1", "%Thumb2"},
               {"%Index1", "%Index2"},
               {"%Mid1", "%Mid2"},
               {"%Ring1", "%Ring2"},
               {"%Pinky1", "%Pinky2"}};
  return h;
}

Humanoid bandai() {
  Humanoid h;
  h.root = "joint_Root";
  h.waist = "Hips";
  h.spine = {"Spine", "Chest"};
  h.neck = {"Neck", "Head"};
  h.leg = {{"UpperLeg_%", Role::Hip},
           {"LowerLeg_%", Role::Knee},
           {"Foot_%", Role::Ankle},
           {"Toes_%", Role::Toe}};
  h.arm = {{"Shoulder_%", Role::Collar},
           {"UpperArm_%", Role::Shoulder},
           {"LowerArm_%", Role::Elbow},
           {"Hand_%", Role::Wrist}};
  return h;
}

Humanoid cmu_asf() {
  Humanoid h;
  h.waist = "Hips";
  h.spine = {"LowerBack", "Spine", "Spine1"};
  h.neck = {"Neck", "Neck1", "Head"};
  h.leg = {{"%HipJoint", Role::Zero},
           {"$UpLeg", Role::Hip},
           {"$Leg", Role::Knee},
           {"$Foot", Role::Ankle},
           {"$ToeBase", Role::Toe}};
  h.arm = {{"$Shoulder", Role::Collar},
           {"$Arm", Role::Shoulder},
           {"$ForeArm", Role::Elbow},
           {"$Hand", Role::Wrist}};
  h.fingers = {{"$FingerBase", "$HandIndex1"}, {"%Thumb"}};
  return h;
}

Humanoid mixamo() {
  Humanoid h;
  h.prefix = "mixamorig:";
  h.waist = "Hips";
  h.spine = {"Spine", "Spine1", "Spine2"};
  h.neck = {"Neck", "Head"};
  h.head_children = {{"HeadTop_End", Vec3(0, 0.18, 0)}};
  h.leg = {{"$UpLeg", Role::Hip},
           {"$Leg", Role::Knee},
           {"$Foot", Role::Ankle},
           {"$ToeBase", Role::Toe},
           {"$Toe_End", Role::ToeEnd}};
  h.arm = {{"$Shoulder", Role::Collar},
           {"$Arm", Role::Shoulder},
           {"$ForeArm", Role::Elbow},
           {"$Hand", Role::Wrist}};
  h.fingers = {{"$HandThumb1", "$HandThumb2", "$HandThumb3"},
               {"$HandIndex1", "$HandIndex2", "$HandIndex3"},
               {"$HandMiddle1", "$HandMiddle2", "$HandMiddle3"}};
  return h;
}

Humanoid smpl() {
  Humanoid h;
  h.waist = "pelvis";
  h.spine = {"spine1", "spine2", "spine3"};
  h.neck = {"neck", "head"};
  h.long_side[0] = "left";
  h.long_side[1] = "right";
  h.leg = {{"$_hip", Role::Hip},
           {"$_knee", Role::Knee},
           {"$_ankle", Role::Ankle},
           {"$_foot", Role::Toe}};
  h.arm = {{"$_collar", Role::Collar},
           {"$_shoulder", Role::Shoulder},
           {"$_elbow", Role::Elbow},
           {"$_wrist", Role::Wrist},
           {"$_hand", Role::Palm}};
  return h;
}

Humanoid unreal() {
  Humanoid h;
  h.waist = "pelvis";
  h.spine = {"spine_01", "spine_02", "spine_03"};
  h.neck = {"neck_01", "head"};
  h.short_side[0] = "l";
  h.short_side[1] = "r";
  h.leg = {{"thigh_%", Role::Hip},
           {"calf_%", Role::Knee},
           {"foot_%", Role::Ankle},
           {"ball_%", Role::Toe}};
  h.arm = {{"clavicle_%", Role::Collar},
           {"upperarm_%", Role::Shoulder},
           {"lowerarm_%", Role::Elbow},
           {"hand_%", Role::Wrist}};
  h.fingers = {{"thumb_01_%", "thumb_02_%"}, {"index_01_%", "index_02_%"}};
  return h;
}

Humanoid biped() {
  Humanoid h;
  h.root = "Bip01";
  h.waist = "Bip01 Pelvis";
  h.spine = {"Bip01 Spine", "Bip01 Spine1"};
  h.neck = {"Bip01 Neck", "Bip01 Head"};
  h.head_children = {{"Bip01 HeadNub", Vec3(0, 0.17, 0)}};
  h.leg = {{"Bip01 % Thigh", Role::Hip},
           {"Bip01 % Calf", Role::Knee},
           {"Bip01 % Foot", Role::Ankle},
           {"Bip01 % Toe0", Role::Toe},
           {"Bip01 % Toe0Nub", Role::ToeEnd}};
  h.arm = {{"Bip01 % Clavicle", Role::Collar},
           {"Bip01 % UpperArm", Role::Shoulder},
           {"Bip01 % Forearm", Role::Elbow},
           {"Bip01 % Hand", Role::Wrist}};
  h.fingers = {{"Bip01 % Finger0", "Bip01 % Finger01"}, {"Bip01 % Finger1", "Bip01 % Finger11"}};
  return h;
}

std::string part_joint(const Skeleton& s, const BodyMap& m, BodyPart p) {
  const int j = m.joint(p);
  return j >= 0 ? s.names[j] : std::string("<none>");
}

std::vector<std::string> chain_names(const Skeleton& s, const BodyMap& m, BodyPart p) {
  std::vector<std::string> out;
  for (int j : m.chains[static_cast<int>(p)]) out.push_back(s.names[j]);
  return out;
}

struct Expected {
  const char* waist;
  const char* chest;
  const char* head;
  const char* left_hand;
  const char* right_hand;
  const char* left_foot;
  const char* right_foot;
};

void expect_parts(const Skeleton& s, const BodyMap& m, const Expected& e) {
  EXPECT_EQ(part_joint(s, m, BodyPart::Waist), e.waist);
  EXPECT_EQ(part_joint(s, m, BodyPart::Chest), e.chest);
  EXPECT_EQ(part_joint(s, m, BodyPart::Head), e.head);
  EXPECT_EQ(part_joint(s, m, BodyPart::LeftHand), e.left_hand);
  EXPECT_EQ(part_joint(s, m, BodyPart::RightHand), e.right_hand);
  EXPECT_EQ(part_joint(s, m, BodyPart::LeftFoot), e.left_foot);
  EXPECT_EQ(part_joint(s, m, BodyPart::RightFoot), e.right_foot);
}

void expect_partners(const Skeleton& s, const BodyMap& m, const char* a, const char* b) {
  ASSERT_GE(s.find(a), 0) << a;
  ASSERT_GE(s.find(b), 0) << b;
  EXPECT_EQ(m.mirror_partner[s.find(a)], s.find(b)) << a;
  EXPECT_EQ(m.mirror_partner[s.find(b)], s.find(a)) << b;
}

void expect_midline(const Skeleton& s, const BodyMap& m, const char* a) {
  ASSERT_GE(s.find(a), 0) << a;
  EXPECT_EQ(m.mirror_partner[s.find(a)], s.find(a)) << a;
}

TEST(BodyMap, PartNamesRoundTrip) {
  for (int p = 0; p < kBodyPartCount; ++p) {
    BodyPart out = BodyPart::Waist;
    ASSERT_TRUE(parse_body_part(body_part_name(static_cast<BodyPart>(p)), out));
    EXPECT_EQ(static_cast<int>(out), p);
  }
  EXPECT_STREQ(body_part_name(BodyPart::LeftHand), "left_hand");
  BodyPart out = BodyPart::Waist;
  EXPECT_FALSE(parse_body_part("lefthand", out));
  EXPECT_FALSE(parse_body_part("", out));
}

TEST(BodyMap, DazNames) {
  const Skeleton s = build(daz());
  const BodyMap m = find_body_map(s);
  expect_parts(s, m, {"hip", "chest", "head", "lHand", "rHand", "lFoot", "rFoot"});
  EXPECT_EQ(m.method, "names");
  EXPECT_TRUE(m.complete());
  EXPECT_EQ(
      chain_names(s, m, BodyPart::LeftHand),
      (std::vector<std::string>{"abdomen", "chest", "lCollar", "lShldr", "lForeArm", "lHand"}));
  EXPECT_EQ(chain_names(s, m, BodyPart::RightFoot),
            (std::vector<std::string>{"rButtock", "rThigh", "rShin", "rFoot"}));
  EXPECT_EQ(chain_names(s, m, BodyPart::Head),
            (std::vector<std::string>{"abdomen", "chest", "neck", "head"}));
  EXPECT_TRUE(m.chains[static_cast<int>(BodyPart::Waist)].empty());
  EXPECT_TRUE(m.chains[static_cast<int>(BodyPart::Chest)].empty());
  expect_partners(s, m, "lThumb1", "rThumb1");
  expect_partners(s, m, "lPinky2", "rPinky2");
  expect_partners(s, m, "leftEye", "rightEye");
  expect_partners(s, m, "lButtock", "rButtock");
  for (const char* mid : {"hip", "abdomen", "chest", "neck", "head"}) expect_midline(s, m, mid);
}

TEST(BodyMap, BandaiWaistIsHipsNotTheRootAboveIt) {
  const Skeleton s = build(bandai());
  const BodyMap m = find_body_map(s);
  expect_parts(s, m, {"Hips", "Chest", "Head", "Hand_L", "Hand_R", "Foot_L", "Foot_R"});
  EXPECT_EQ(m.method, "names");
  EXPECT_EQ(chain_names(s, m, BodyPart::LeftFoot),
            (std::vector<std::string>{"UpperLeg_L", "LowerLeg_L", "Foot_L"}));
  expect_partners(s, m, "Hand_L", "Hand_R");
  expect_partners(s, m, "Toes_L", "Toes_R");
  expect_midline(s, m, "joint_Root");
}

TEST(BodyMap, CmuAsfNames) {
  const Skeleton s = build(cmu_asf());
  const BodyMap m = find_body_map(s);
  expect_parts(s, m, {"Hips", "Spine1", "Head", "LeftHand", "RightHand", "LeftFoot", "RightFoot"});
  EXPECT_EQ(m.method, "names");
  EXPECT_EQ(chain_names(s, m, BodyPart::LeftFoot),
            (std::vector<std::string>{"LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot"}));
  expect_partners(s, m, "LHipJoint", "RHipJoint");
  expect_partners(s, m, "LThumb", "RThumb");
  expect_partners(s, m, "LeftHandIndex1", "RightHandIndex1");
  expect_partners(s, m, "LeftUpLeg", "RightUpLeg");
  for (const char* mid : {"Hips", "LowerBack", "Spine", "Spine1", "Neck", "Neck1", "Head"})
    expect_midline(s, m, mid);
}

TEST(BodyMap, MixamoNames) {
  const Skeleton s = build(mixamo());
  const BodyMap m = find_body_map(s);
  expect_parts(s, m,
               {"mixamorig:Hips", "mixamorig:Spine2", "mixamorig:Head", "mixamorig:LeftHand",
                "mixamorig:RightHand", "mixamorig:LeftFoot", "mixamorig:RightFoot"});
  EXPECT_EQ(m.method, "names");
  expect_partners(s, m, "mixamorig:LeftArm", "mixamorig:RightArm");
  expect_partners(s, m, "mixamorig:LeftToe_End", "mixamorig:RightToe_End");
  expect_partners(s, m, "mixamorig:LeftHandIndex1", "mixamorig:RightHandIndex1");
  expect_midline(s, m, "mixamorig:HeadTop_End");
}

TEST(BodyMap, SmplPrefersHandOverWristAndAnkleOverFoot) {
  const Skeleton s = build(smpl());
  const BodyMap m = find_body_map(s);
  expect_parts(
      s, m, {"pelvis", "spine3", "head", "left_hand", "right_hand", "left_ankle", "right_ankle"});
  EXPECT_EQ(m.method, "names");
  expect_partners(s, m, "left_wrist", "right_wrist");
  expect_partners(s, m, "left_foot", "right_foot");
}

// The built-in SMPL table (smpl_skeleton.h, names as AIST++ and the shared data spell them:
// "l_hip") and the capitalised spelling other SMPL tools use ("L_Hip", "Pelvis", "Spine1").
void expect_smpl_map(const Skeleton& s, bool capitalised) {
  auto name = [&](std::string n) {
    if (!capitalised) return n;
    n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
    return n;
  };
  const BodyMap m = find_body_map(s);
  EXPECT_TRUE(m.complete());
  EXPECT_EQ(m.method, "names");
  const std::string parts[] = {name("pelvis"), name("spine3"),  name("head"),   name("l_hand"),
                               name("r_hand"), name("l_ankle"), name("r_ankle")};
  expect_parts(s, m,
               {parts[0].c_str(), parts[1].c_str(), parts[2].c_str(), parts[3].c_str(),
                parts[4].c_str(), parts[5].c_str(), parts[6].c_str()});
  // Every l_ joint pairs with its r_ joint; the spine, neck and head are on the midline.
  for (int j = 0; j < s.joint_count(); ++j) {
    const std::string& n = s.names[j];
    if (n[0] == 'l' || n[0] == 'L')
      expect_partners(s, m, n.c_str(),
                      (std::string(n[0] == 'l' ? "r" : "R") + n.substr(1)).c_str());
    else if (n[0] != 'r' && n[0] != 'R')
      expect_midline(s, m, n.c_str());
  }
  // The chains run from the waist out: the left hand's through the spine, collar, shoulder,
  // elbow and wrist; the right foot's through the hip and knee.
  auto names_of = [&](BodyPart p) {
    std::vector<std::string> out;
    for (int j : m.chains[static_cast<int>(p)]) out.push_back(s.names[j]);
    return out;
  };
  EXPECT_EQ(names_of(BodyPart::LeftHand),
            (std::vector<std::string>{name("spine1"), name("spine2"), name("spine3"),
                                      name("l_collar"), name("l_shoulder"), name("l_elbow"),
                                      name("l_wrist"), name("l_hand")}));
  EXPECT_EQ(names_of(BodyPart::RightFoot),
            (std::vector<std::string>{name("r_hip"), name("r_knee"), name("r_ankle")}));
}

TEST(BodyMap, TheBuiltInSmplSkeletonInBothSpellings) {
  Skeleton s = smpl_skeleton();
  expect_smpl_map(s, false);
  for (std::string& n : s.names)
    n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
  expect_smpl_map(s, true);
}

TEST(BodyMap, UnrealAndBipedNames) {
  const Skeleton ue = build(unreal());
  const BodyMap m = find_body_map(ue);
  expect_parts(ue, m, {"pelvis", "spine_03", "head", "hand_l", "hand_r", "foot_l", "foot_r"});
  EXPECT_EQ(m.method, "names");
  expect_partners(ue, m, "ball_l", "ball_r");
  expect_partners(ue, m, "index_02_l", "index_02_r");
  const Skeleton bip = build(biped());
  const BodyMap b = find_body_map(bip);
  expect_parts(bip, b,
               {"Bip01 Pelvis", "Bip01 Spine1", "Bip01 Head", "Bip01 L Hand", "Bip01 R Hand",
                "Bip01 L Foot", "Bip01 R Foot"});
  EXPECT_EQ(b.method, "names");
  expect_partners(bip, b, "Bip01 L Toe0Nub", "Bip01 R Toe0Nub");
  expect_midline(bip, b, "Bip01 HeadNub");
}

TEST(BodyMap, WristIsTheHandWhenThereIsNoHand) {
  Humanoid h = smpl();
  h.arm.pop_back();  // drop left_hand/right_hand
  const Skeleton s = build(h);
  const BodyMap m = find_body_map(s);
  EXPECT_EQ(part_joint(s, m, BodyPart::LeftHand), "left_wrist");
  EXPECT_EQ(part_joint(s, m, BodyPart::RightHand), "right_wrist");
}

// Renames every joint "bone<i>" so that only the hierarchy and rest offsets remain.
Skeleton nameless(Skeleton s) {
  for (int j = 0; j < s.joint_count(); ++j) s.names[j] = "bone" + std::to_string(j);
  return s;
}

// Topology must find the same joints as the names do, for the parts `parts`.
void expect_topology_matches_names(const Humanoid& h, std::initializer_list<BodyPart> parts) {
  const Skeleton named = build(h);
  const BodyMap by_names = find_body_map(named);
  const Skeleton bare = nameless(named);
  const BodyMap by_topology = find_body_map(bare);
  EXPECT_EQ(by_topology.method, "topology");
  for (BodyPart p : parts) {
    EXPECT_GE(by_topology.joint(p), 0) << body_part_name(p);
    EXPECT_EQ(by_topology.joint(p), by_names.joint(p)) << body_part_name(p);
    EXPECT_EQ(by_topology.chains[static_cast<int>(p)], by_names.chains[static_cast<int>(p)])
        << body_part_name(p);
  }
  EXPECT_EQ(by_topology.mirror_partner, by_names.mirror_partner);
}

TEST(BodyMap, TopologyFallbackOnNamelessSkeletons) {
  const auto all = {BodyPart::Waist,     BodyPart::Chest,    BodyPart::Head,     BodyPart::LeftHand,
                    BodyPart::RightHand, BodyPart::LeftFoot, BodyPart::RightFoot};
  expect_topology_matches_names(daz(), all);
  expect_topology_matches_names(bandai(), all);
  expect_topology_matches_names(cmu_asf(), all);
  // Mixamo's head ends in a HeadTop_End joint, which topology cannot tell from the head itself.
  expect_topology_matches_names(
      mixamo(), {BodyPart::Waist, BodyPart::Chest, BodyPart::LeftHand, BodyPart::RightHand,
                 BodyPart::LeftFoot, BodyPart::RightFoot});
}

TEST(BodyMap, TopologySidesFollowTheFacing) {
  // The same skeleton turned to face -Z: its left limbs now lie at -X, and the toes say so.
  const Skeleton named = build(cmu_asf());
  Skeleton turned = nameless(named);
  for (Vec3& o : turned.offsets) o = Vec3(-o.x(), o.y(), -o.z());
  for (auto& e : turned.end_sites)
    if (e) *e = Vec3(-e->x(), e->y(), -e->z());
  const BodyMap m = find_body_map(turned);
  EXPECT_EQ(m.joint(BodyPart::LeftHand), named.find("LeftHand"));
  EXPECT_EQ(m.joint(BodyPart::RightHand), named.find("RightHand"));
  EXPECT_EQ(m.joint(BodyPart::LeftFoot), named.find("LeftFoot"));
  EXPECT_EQ(m.joint(BodyPart::RightFoot), named.find("RightFoot"));
}

TEST(BodyMap, TopologyReportsNoSideWhenLeftAndRightCoincide) {
  // Both legs and both arms on top of each other: the structure is there, the sides are not.
  Skeleton s = nameless(build(bandai()));
  for (Vec3& o : s.offsets) o.x() = 0.0;
  const BodyMap m = find_body_map(s);
  EXPECT_EQ(m.joint(BodyPart::Waist), 1);
  EXPECT_EQ(m.joint(BodyPart::LeftHand), -1);
  EXPECT_EQ(m.joint(BodyPart::RightHand), -1);
  EXPECT_EQ(m.joint(BodyPart::LeftFoot), -1);
  EXPECT_EQ(m.joint(BodyPart::RightFoot), -1);
  EXPECT_FALSE(m.complete());
  for (int j = 0; j < s.joint_count(); ++j) EXPECT_EQ(m.mirror_partner[j], j);
}

TEST(BodyMap, TopologyFillsPartsTheNamesMiss) {
  // Feet renamed to something meaningless: found from the legs, with the side of the named thighs.
  Skeleton s = build(bandai());
  s.names[s.find("Foot_L")] = "joint_07";
  s.names[s.find("Foot_R")] = "joint_11";
  const BodyMap m = find_body_map(s);
  EXPECT_EQ(part_joint(s, m, BodyPart::LeftFoot), "joint_07");
  EXPECT_EQ(part_joint(s, m, BodyPart::RightFoot), "joint_11");
  EXPECT_EQ(part_joint(s, m, BodyPart::LeftHand), "Hand_L");
  EXPECT_EQ(m.method, "topology");
  expect_partners(s, m, "joint_07", "joint_11");
}

TEST(BodyMap, EmptySkeletonFindsNothing) {
  const BodyMap m = find_body_map(Skeleton{});
  for (int p = 0; p < kBodyPartCount; ++p) EXPECT_EQ(m.joints[p], -1);
  EXPECT_FALSE(m.complete());
  EXPECT_TRUE(m.mirror_partner.empty());
}

// ---------------------------------------------------------------------------------------------
// Override files

std::string write_file(const std::filesystem::path& dir, const std::string& name,
                       const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(BodyMapOverride, AppliesPartsAndRecomputesChains) {
  const Skeleton s = build(daz());
  const auto dir = testing::temp_dir("body-map");
  const std::string path =
      write_file(dir, "map.json", "{\n  \"left_hand\": \"lForeArm\",\n  \"head\": \"neck\"\n}\n");
  const Result<BodyMap> m = find_body_map(s, path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(part_joint(s, *m, BodyPart::LeftHand), "lForeArm");
  EXPECT_EQ(part_joint(s, *m, BodyPart::Head), "neck");
  EXPECT_EQ(part_joint(s, *m, BodyPart::RightHand), "rHand");
  EXPECT_EQ(part_joint(s, *m, BodyPart::Waist), "hip");
  EXPECT_EQ(m->method, "override");
  EXPECT_EQ(chain_names(s, *m, BodyPart::LeftHand),
            (std::vector<std::string>{"abdomen", "chest", "lCollar", "lShldr", "lForeArm"}));
  EXPECT_EQ(chain_names(s, *m, BodyPart::Head),
            (std::vector<std::string>{"abdomen", "chest", "neck"}));
  EXPECT_EQ(m->mirror_partner, find_body_map(s).mirror_partner);
}

TEST(BodyMapOverride, EmptyObjectChangesNothing) {
  const Skeleton s = build(mixamo());
  const std::string path = write_file(testing::temp_dir("body-map"), "empty.json", "{}");
  const Result<BodyMap> m = find_body_map(s, path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  const BodyMap plain = find_body_map(s);
  EXPECT_EQ(m->joints, plain.joints);
  EXPECT_EQ(m->method, "names");
}

TEST(BodyMapOverride, ErrorsNameTheFileAndTheProblem) {
  const Skeleton s = build(daz());
  const auto dir = testing::temp_dir("body-map");
  struct Case {
    const char* file;
    const char* text;
    int line;
    const char* message;
  };
  const Case cases[] = {
      {"part.json", "{\"lefthand\": \"lHand\"}", 0, "unknown body part 'lefthand'"},
      {"joint.json", "{\"left_hand\": \"LWrist\"}", 0, "no joint named 'LWrist' in the skeleton"},
      {"type.json", "{\"waist\": 3}", 0, "body part 'waist' must map to a joint name (a string)"},
      {"array.json", "[\"waist\", \"hip\"]", 0,
       "expected a JSON object mapping body part names to joint names"},
      {"below.json", "{\"waist\": \"lHand\"}", 0,
       "body part 'chest' (joint 'chest') is not below the waist joint 'lHand'"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(dir, c.file, c.text);
    const Result<BodyMap> m = find_body_map(s, path);
    ASSERT_FALSE(m.ok()) << c.file;
    EXPECT_EQ(m.error().file, path);
    EXPECT_EQ(m.error().line, c.line) << c.file;
    EXPECT_EQ(m.error().what(), path + ": " + c.message);
  }
}

TEST(BodyMapOverride, JsonSyntaxErrorsCarryTheLine) {
  const Skeleton s = build(daz());
  const auto dir = testing::temp_dir("body-map");
  // Missing comma at the end of line 2: the parser stops at the string on line 3.
  const std::string path =
      write_file(dir, "syntax.json", "{\n  \"waist\": \"hip\"\n  \"head\": \"head\"\n}\n");
  const Result<BodyMap> m = find_body_map(s, path);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().line, 3);
  EXPECT_EQ(m.error().what().rfind(path + ":3: invalid JSON: ", 0), 0u) << m.error().what();
  // Unterminated object: the error is at the end of the text, on its last line.
  const std::string eof = write_file(dir, "eof.json", "{\n\"waist\": \"hip\",\n");
  const Result<BodyMap> e = find_body_map(s, eof);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().line, 3) << e.error().what();
}

TEST(BodyMapOverride, MissingFileIsAnError) {
  const Skeleton s = build(daz());
  const std::string path = (testing::temp_dir("body-map") / "nope.json").string();
  const Result<BodyMap> m = find_body_map(s, path);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what().rfind(path + ": ", 0), 0u) << m.error().what();
}

// ---------------------------------------------------------------------------------------------
// Height

TEST(SkeletonHeight, BonePathFromHeadTopThroughWaistToLowestPointOfLongerLeg) {
  Skeleton s = build(mixamo());
  const BodyMap m = find_body_map(s);
  // Up: Spine x3 (0.11, 0.01), Neck 0.12, Head (0.08, 0.01), HeadTop_End 0.18 + End Site 0.01.
  const double up = 3 * std::hypot(0.11, 0.01) + 0.12 + std::hypot(0.08, 0.01) + 0.18 + 0.01;
  // Down: hip, knee, ankle bones, toe, toe end and the toe end's End Site.
  const double leg = left_offset(Role::Hip).norm() + left_offset(Role::Knee).norm() +
                     left_offset(Role::Ankle).norm() + left_offset(Role::Toe).norm() +
                     left_offset(Role::ToeEnd).norm() + 0.04;
  EXPECT_NEAR(skeleton_height(s, m), up + leg, 1e-12);
  // A longer right leg decides.
  Vec3& knee = s.offsets[s.find("mixamorig:RightLeg")];
  const double before = knee.norm();
  knee.y() -= 0.1;
  EXPECT_NEAR(skeleton_height(s, find_body_map(s)), up + leg - before + knee.norm(), 1e-12);
}

TEST(SkeletonHeight, FallsBackToTheRestPoseExtent) {
  const Skeleton s = build(bandai());
  // No map at all: the largest side of the rest-pose bounding box (here the arm span).
  const double span = 2.0 * (left_offset(Role::Collar).x() + left_offset(Role::Shoulder).x() +
                             left_offset(Role::Elbow).x() + left_offset(Role::Wrist).x());
  EXPECT_NEAR(skeleton_height(s, BodyMap{}), span, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// The shared motion capture

struct SharedCase {
  Expected parts;
  double min_height, max_height;
};

// The highest the head joint gets above the lower point of a foot (its joint or its End Site)
// over the whole take.
double max_head_above_foot(const Motion& m, const BodyMap& map) {
  double best = 0.0;
  for (int f = 0; f < m.frame_count; ++f) {
    const auto p = world_positions(m, f), e = end_site_positions(m, f);
    const double head = p[map.joint(BodyPart::Head)].y();
    for (BodyPart foot : {BodyPart::LeftFoot, BodyPart::RightFoot}) {
      const int j = map.joint(foot);
      best = std::max(best, head - std::min(p[j].y(), e[j].y()));
    }
  }
  return best;
}

TEST(BodyMapSharedData, FindsPartsAndHeightInEveryFile) {
  KOSEI_REQUIRE_FILE(testing::shared_data("cmu-salsa/60_10_scaled.bvh"));
  KOSEI_REQUIRE_FILE(testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh"));
  // Height ranges: the salsa figure stands about 1.18 m (data README) and the Bandai actors about
  // 1.6 m; the bone path runs along the sideways hip bones and the forward toes, which adds
  // 10-20 %, and Bandai's head End Site has length 0, so its path ends at the head joint.
  const SharedCase salsa = {
      {"hip", "chest", "head", "lHand", "rHand", "lFoot", "rFoot"}, 1.15, 1.4};
  const SharedCase walk = {
      {"Hips", "Chest", "Head", "Hand_L", "Hand_R", "Foot_L", "Foot_R"}, 135.0, 175.0};
  const std::set<std::string> midline = {"hip",  "abdomen", "chest", "neck", "head", "joint_Root",
                                         "Hips", "Spine",   "Chest", "Neck", "Head"};
  for (const std::string& path : testing::shared_bvh_files()) {
    SCOPED_TRACE(path);
    const Result<Motion> motion = load_bvh(path);
    ASSERT_TRUE(motion.ok()) << motion.error().what();
    const Skeleton& s = motion->skeleton;
    const BodyMap m = find_body_map(s);
    const SharedCase& c = path.find("cmu-salsa") != std::string::npos ? salsa : walk;
    expect_parts(s, m, c.parts);
    EXPECT_EQ(m.method, "names");
    ASSERT_TRUE(m.complete());
    const double h = skeleton_height(s, m);
    EXPECT_GT(h, c.min_height);
    EXPECT_LT(h, c.max_height);
    // A bone path is never shorter than the straight distance it spans, and not much longer than
    // the body ever stands.
    const double stands = max_head_above_foot(*motion, m);
    EXPECT_GE(h, stands);
    EXPECT_LE(h, 1.25 * stands);
    // Every joint off the midline is paired with its counterpart.
    for (int j = 0; j < s.joint_count(); ++j) {
      const int p = m.mirror_partner[j];
      EXPECT_EQ(m.mirror_partner[p], j);
      EXPECT_EQ(p == j, midline.count(s.names[j]) == 1) << s.names[j];
      if (p != j) {
        EXPECT_EQ(mirror_joint_name(s.names[j]), s.names[p]);
      }
    }
  }
}

}  // namespace
}  // namespace kosei
