#include "core/model/joint_names.h"

#include <gtest/gtest.h>

namespace kosei {
namespace {

struct NameCase {
  const char* name;
  Side side;
  JointKind kind;
};

TEST(JointNames, ClassifiesTheCommonSchemes) {
  const NameCase cases[] = {
      // DAZ-style CMU BVH (the salsa files)
      {"hip", Side::None, JointKind::Waist},
      {"abdomen", Side::None, JointKind::Spine},
      {"chest", Side::None, JointKind::Spine},
      {"neck", Side::None, JointKind::Neck},
      {"head", Side::None, JointKind::Head},
      {"lCollar", Side::Left, JointKind::Other},
      {"lShldr", Side::Left, JointKind::Other},
      {"lForeArm", Side::Left, JointKind::Other},
      {"lHand", Side::Left, JointKind::Hand},
      {"lThumb1", Side::Left, JointKind::Finger},
      {"rPinky2", Side::Right, JointKind::Finger},
      {"rMid1", Side::Right, JointKind::Finger},
      {"lThigh", Side::Left, JointKind::Other},
      {"lShin", Side::Left, JointKind::Other},
      {"lFoot", Side::Left, JointKind::Foot},
      {"rButtock", Side::Right, JointKind::Other},
      {"leftEye", Side::Left, JointKind::Face},
      {"rightEye", Side::Right, JointKind::Face},
      // Bandai
      {"joint_Root", Side::None, JointKind::Other},
      {"Hips", Side::None, JointKind::Waist},
      {"Shoulder_L", Side::Left, JointKind::Other},
      {"UpperArm_L", Side::Left, JointKind::Other},
      {"LowerArm_R", Side::Right, JointKind::Other},
      {"Hand_L", Side::Left, JointKind::Hand},
      {"UpperLeg_R", Side::Right, JointKind::Other},
      {"Foot_R", Side::Right, JointKind::Foot},
      {"Toes_L", Side::Left, JointKind::Toe},
      // CMU ASF-derived
      {"LowerBack", Side::None, JointKind::Spine},
      {"Spine1", Side::None, JointKind::Spine},
      {"Neck1", Side::None, JointKind::Neck},
      {"LeftShoulder", Side::Left, JointKind::Other},
      {"LeftArm", Side::Left, JointKind::Other},
      {"LeftHand", Side::Left, JointKind::Hand},
      {"LeftFingerBase", Side::Left, JointKind::Finger},
      {"LeftHandIndex1", Side::Left, JointKind::Finger},
      {"LThumb", Side::Left, JointKind::Finger},
      {"LHipJoint", Side::Left, JointKind::Other},
      {"RHipJoint", Side::Right, JointKind::Other},
      {"LeftUpLeg", Side::Left, JointKind::Other},
      {"RightLeg", Side::Right, JointKind::Other},
      {"LeftFoot", Side::Left, JointKind::Foot},
      {"LeftToeBase", Side::Left, JointKind::Toe},
      // Mixamo
      {"mixamorig:Hips", Side::None, JointKind::Waist},
      {"mixamorig:Spine2", Side::None, JointKind::Spine},
      {"mixamorig:LeftHand", Side::Left, JointKind::Hand},
      {"mixamorig:LeftHandIndex1", Side::Left, JointKind::Finger},
      {"mixamorig:LeftToeBase", Side::Left, JointKind::Toe},
      {"mixamorig:LeftToe_End", Side::Left, JointKind::End},
      {"mixamorig:HeadTop_End", Side::None, JointKind::End},
      // Others
      {"pelvis", Side::None, JointKind::Waist},
      {"l_wrist", Side::Left, JointKind::Wrist},
      {"L_Ankle", Side::Left, JointKind::Foot},
      {"LeftAnkle", Side::Left, JointKind::Foot},
      {"Wrist_L", Side::Left, JointKind::Wrist},
      {"Bip01 L Hand", Side::Left, JointKind::Hand},
      {"Bip01 R Toe0Nub", Side::Right, JointKind::End},
      {"Bip01 Pelvis", Side::None, JointKind::Waist},
      {"left_foot", Side::Left, JointKind::Foot},
      {"hand.L", Side::Left, JointKind::Hand},
      {"foot.R", Side::Right, JointKind::Foot},
      {"hand_l", Side::Left, JointKind::Hand},
      {"ball_r", Side::Right, JointKind::Toe},
      {"UpperChest", Side::None, JointKind::Spine},
      // SMPL
      {"left_wrist", Side::Left, JointKind::Wrist},
      {"right_hand", Side::Right, JointKind::Hand},
      {"left_ankle", Side::Left, JointKind::Foot},
      {"spine3", Side::None, JointKind::Spine},
      // Glued lower-case compounds and look-alikes that are not sides
      {"lefthand", Side::Left, JointKind::Hand},
      {"rfoot", Side::Right, JointKind::Foot},
      {"lhipjoint", Side::Left, JointKind::Other},
      {"lowerBack", Side::None, JointKind::Spine},
      {"Lowerarm", Side::None, JointKind::Other},
      {"lowerarm_l", Side::Left, JointKind::Other},
      {"RIGHT_HAND", Side::Right, JointKind::Hand},
      {"Root", Side::None, JointKind::Other},
      {"ribs", Side::None, JointKind::Other},
      {"ring_01_l", Side::Left, JointKind::Finger},
  };
  for (const NameCase& c : cases) {
    const JointName got = classify_joint_name(c.name);
    EXPECT_EQ(got.side, c.side) << c.name;
    EXPECT_EQ(got.kind, c.kind) << c.name;
  }
}

TEST(JointNames, MirrorNameSwapsTheSideWordKeepingItsCase) {
  const std::pair<const char*, const char*> cases[] = {
      {"lThumb1", "rThumb1"},
      {"Hand_L", "Hand_R"},
      {"LeftHandIndex1", "RightHandIndex1"},
      {"LHipJoint", "RHipJoint"},
      {"mixamorig:LeftArm", "mixamorig:RightArm"},
      {"leftEye", "rightEye"},
      {"rightEye", "leftEye"},
      {"Bip01 L Hand", "Bip01 R Hand"},
      {"hand.L", "hand.R"},
      {"left_wrist", "right_wrist"},
      {"RIGHT_FOOT", "LEFT_FOOT"},
      {"lhand", "rhand"},
      {"ball_r", "ball_l"},
  };
  for (const auto& [name, mirrored] : cases) EXPECT_EQ(mirror_joint_name(name), mirrored) << name;
  EXPECT_EQ(mirror_joint_name("lowerBack"), "");
  EXPECT_EQ(mirror_joint_name("mixamorig:Spine2"), "");
}

Skeleton pair_skeleton() {
  Skeleton s;
  const int hips = s.add_joint("Hips", -1, Vec3::Zero(), {});
  const int l = s.add_joint("UpLeg_L", hips, Vec3(1, 0, 0), {});
  const int r = s.add_joint("UpLeg_R", hips, Vec3(-1, 0, 0), {});
  s.add_joint("Foot_L", l, Vec3(0, -1, 0), {});
  const int foot_r = s.add_joint("Foot_R", r, Vec3(0, -1, 0), {});
  s.add_joint("Shin_L", l, Vec3(0, -1, 0), {});
  s.add_joint("Shin_R", foot_r, Vec3(0, -1, 0), {});  // one level deeper than Shin_L
  return s;
}

TEST(JointNames, PartnersByNameRespectTheHierarchy) {
  const Skeleton s = pair_skeleton();
  const std::vector<int> p = mirror_partners_by_name(s);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[s.find("UpLeg_L")], s.find("UpLeg_R"));
  EXPECT_EQ(p[s.find("Foot_R")], s.find("Foot_L"));
  // Shin_L hangs under UpLeg_L but Shin_R under Foot_R: swapping them would not be a mirror image.
  EXPECT_EQ(p[s.find("Shin_L")], s.find("Shin_L"));
  EXPECT_EQ(p[s.find("Shin_R")], s.find("Shin_R"));
}

TEST(JointNames, ConsistencyRepairKeepsValidPairsAndFillsGaps) {
  const Skeleton s = pair_skeleton();
  std::vector<int> p = {0, 2, 1, 4, 3, 99};  // one entry out of range, one missing
  make_partners_consistent(s, p);
  EXPECT_EQ(p, (std::vector<int>{0, 2, 1, 4, 3, 5, 6}));
}

TEST(JointNames, ConsistencyRepairSplitsBrokenPairs) {
  const Skeleton s = pair_skeleton();
  // 1 -> 2 is one-way; 3 <-> 4 then lose their parents' pairing; 5 <-> 6 sit at different depths;
  // and the root can never be paired.
  std::vector<int> p = {1, 2, 2, 4, 3, 6, 5};
  make_partners_consistent(s, p);
  EXPECT_EQ(p, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
}

}  // namespace
}  // namespace kosei
