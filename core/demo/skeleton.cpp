#include "core/demo/skeleton.h"

#include <string>
#include <vector>

namespace kosei {
namespace {

// Reference proportions (performer A, about 1.72 m tall), metres.
constexpr double kPelvisOut = 0.03, kPelvisDown = 0.03;  // Hips -> LHipJoint
constexpr double kHipOut = 0.06, kHipDown = 0.06;        // LHipJoint -> LeftUpLeg (hip socket)
constexpr double kThigh = 0.42, kShin = 0.40;
constexpr double kAnkleToBallDown = 0.06, kAnkleToBallForward = 0.13;
constexpr double kBallToTipDown = 0.02, kBallToTipForward = 0.06;

std::vector<Channel> root_channels() {
  return {Channel::Xposition, Channel::Yposition, Channel::Zposition,
          Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
}
std::vector<Channel> joint_channels() {
  return {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
}

// Adds one leg below the root; side is +1 for the left (+X) and -1 for the right.
void add_leg(Skeleton& s, const DemoProportions& p, double side, const std::string& prefix,
             const std::string& hip_name) {
  const double k = p.leg;
  int j = s.add_joint(hip_name, demo::Hips, Vec3(side * kPelvisOut, -kPelvisDown, 0.0) * k,
                      joint_channels());
  j = s.add_joint(prefix + "UpLeg", j, Vec3(side * kHipOut, -kHipDown, 0.0) * k, joint_channels());
  j = s.add_joint(prefix + "Leg", j, Vec3(0.0, -kThigh, 0.0) * k, joint_channels());
  j = s.add_joint(prefix + "Foot", j, Vec3(0.0, -kShin, 0.0) * k, joint_channels());
  j = s.add_joint(prefix + "ToeBase", j, Vec3(0.0, -kAnkleToBallDown, kAnkleToBallForward) * k,
                  joint_channels());
  s.end_sites[j] = Vec3(0.0, -kBallToTipDown, kBallToTipForward) * k;
}

// Adds one arm below Spine1; side is +1 for the left (+X) and -1 for the right.
void add_arm(Skeleton& s, const DemoProportions& p, double side, const std::string& prefix) {
  const double a = p.arm;
  int j = s.add_joint(prefix + "Shoulder", demo::Spine1, Vec3(side * 0.03, 0.12, 0.0) * p.spine,
                      joint_channels());
  j = s.add_joint(prefix + "Arm", j, Vec3(side * 0.15 * p.spine, 0.0, 0.0), joint_channels());
  j = s.add_joint(prefix + "ForeArm", j, Vec3(side * 0.28 * a, 0.0, 0.0), joint_channels());
  j = s.add_joint(prefix + "Hand", j, Vec3(side * 0.25 * a, 0.0, 0.0), joint_channels());
  j = s.add_joint(prefix + "HandIndex1", j, Vec3(side * 0.09 * a, 0.0, 0.0), joint_channels());
  s.end_sites[j] = Vec3(side * 0.07 * a, 0.0, 0.0);
}

}  // namespace

double demo_ankle_height(const DemoProportions& p) {
  return (kAnkleToBallDown + kBallToTipDown) * p.leg;
}

Skeleton make_demo_skeleton(const DemoProportions& p) {
  Skeleton s;
  const double hip_height =
      (kPelvisDown + kHipDown + kThigh + kShin) * p.leg + demo_ankle_height(p);
  s.add_joint("Hips", -1, Vec3(0.0, hip_height, 0.0), root_channels());
  add_leg(s, p, 1.0, "Left", "LHipJoint");
  add_leg(s, p, -1.0, "Right", "RHipJoint");
  int j = s.add_joint("LowerBack", demo::Hips, Vec3(0.0, 0.06, -0.01) * p.spine, joint_channels());
  j = s.add_joint("Spine", j, Vec3(0.0, 0.12, 0.0) * p.spine, joint_channels());
  j = s.add_joint("Spine1", j, Vec3(0.0, 0.12, 0.0) * p.spine, joint_channels());
  j = s.add_joint("Neck", j, Vec3(0.0, 0.14, 0.0) * p.spine, joint_channels());
  j = s.add_joint("Neck1", j, Vec3(0.0, 0.06, 0.01) * p.head, joint_channels());
  j = s.add_joint("Head", j, Vec3(0.0, 0.06, 0.0) * p.head, joint_channels());
  s.end_sites[j] = Vec3(0.0, 0.17, 0.02) * p.head;
  add_arm(s, p, 1.0, "Left");
  add_arm(s, p, -1.0, "Right");
  return s;
}

}  // namespace kosei
