#include "core/demo/choreography.h"

#include <cmath>

namespace kosei {
namespace {

DemoArmKey arm(double clavicle_up, double clavicle_forward, double swing_forward, double raise,
               double twist, double elbow, double wrist) {
  return {clavicle_up, clavicle_forward, swing_forward, raise, twist, elbow, wrist};
}

DemoKeyPose key(double time, double hold, DemoFootKey left, DemoFootKey right) {
  DemoKeyPose k;
  k.time = time;
  k.hold = hold;
  k.left_foot = left;
  k.right_foot = right;
  return k;
}

void set_pelvis(DemoKeyPose& k, double weight_left, double drop, double yaw, double pitch,
                double roll) {
  k.weight_left = weight_left;
  k.drop = drop;
  k.yaw = yaw;
  k.pitch = pitch;
  k.roll = roll;
}

void set_torso(DemoKeyPose& k, double bend, double side, double twist, double head_pitch,
               double head_yaw, double head_roll) {
  k.spine_bend = bend;
  k.spine_side = side;
  k.spine_twist = twist;
  k.head_pitch = head_pitch;
  k.head_yaw = head_yaw;
  k.head_roll = head_roll;
}

// Standing, feet under the hips, arms hanging.
DemoKeyPose opening() {
  DemoKeyPose k = key(0.00, 0.40, {0.12, 0.00, 8}, {-0.12, 0.00, -8});
  set_pelvis(k, 0.5, 0.02, 0, 0, 0);
  set_torso(k, 0, 0, 0, 0, 0, 0);
  k.left_arm = k.right_arm = arm(0, 0, 10, -78, 0, 12, 0);
  return k;
}

// The travelling step-touch to the left, then a contraction.
void step_touch(std::vector<DemoKeyPose>& keys) {
  DemoKeyPose k = key(1.05, 0.16, {0.40, 0.02, 14}, {-0.12, 0.00, -8});  // left steps out
  set_pelvis(k, 0.5, 0.08, 5, 3, 0);
  set_torso(k, -4, 0, 6, -6, 8, 0);
  k.left_arm = k.right_arm = arm(6, 0, 12, 6, 0, 15, -12);  // arms open to the sides
  keys.push_back(k);

  k = key(1.80, 0.00, {0.40, 0.02, 14}, {0.20, 0.04, -12});  // right closes, weight left
  set_pelvis(k, 0.78, 0.03, 10, 0, 4);
  set_torso(k, 2, -9, -12, 4, -22, -5);
  k.left_arm = arm(15, 0, 15, 78, 30, 22, 10);  // overhead
  k.right_arm = arm(0, 10, 118, -8, 0, 55, 0);  // across the chest
  keys.push_back(k);

  k = key(2.55, 0.20, {0.66, 0.05, 16}, {0.20, 0.04, -12});  // left steps out again
  set_pelvis(k, 0.5, 0.06, -5, 2, -2);
  set_torso(k, 3, 10, 15, 0, 25, 6);
  k.left_arm = arm(0, 0, 5, -35, 0, 10, -20);    // low, reaching the way we travel
  k.right_arm = arm(12, 0, 20, 70, 20, 25, 10);  // high diagonal
  keys.push_back(k);

  k = key(3.25, 0.10, {0.66, 0.05, 16}, {0.46, 0.04, -6});  // right closes: contraction
  set_pelvis(k, 0.45, 0.05, 0, 6, -3);
  set_torso(k, 14, 0, 0, 16, 0, 0);
  k.left_arm = k.right_arm = arm(0, 12, 70, -30, 0, 115, 0);  // hands to the chest
  keys.push_back(k);

  k = key(4.00, 0.24, {0.62, 0.42, 2}, {0.46, 0.04, -6});  // lunge forward with a punch
  set_pelvis(k, 0.6, 0.09, -15, 6, 0);
  set_torso(k, 4, 0, -18, -2, 5, 0);
  k.left_arm = arm(0, 10, 88, 8, -10, 5, -5);
  k.right_arm = arm(0, -8, -25, -60, 0, 100, 0);  // fist pulled back to the hip
  keys.push_back(k);
}

// Half turn to the left in two steps, pivoting on the left foot and then on the right.
void first_half_turn(std::vector<DemoKeyPose>& keys) {
  DemoKeyPose k = key(4.75, 0.00, {0.62, 0.42, 95}, {0.62, 0.72, 85});
  set_pelvis(k, 0.5, 0.05, 90, 0, 0);
  set_torso(k, 0, 0, 12, 0, 28, 0);                          // the head spots ahead of the turn
  k.left_arm = k.right_arm = arm(0, 8, 105, -15, 0, 85, 0);  // arms wrap in
  keys.push_back(k);

  k = key(5.50, 0.30, {0.32, 0.72, 188}, {0.62, 0.72, 175});
  set_pelvis(k, 0.5, 0.03, 180, -2, 0);
  set_torso(k, -7, 0, 0, -12, 0, 0);
  k.left_arm = k.right_arm = arm(10, 0, 5, 50, 0, 12, -15);  // open high V
  keys.push_back(k);

  k = key(6.25, 0.00, {0.32, 0.72, 188}, {0.62, 0.72, 175});  // weight to the right foot
  set_pelvis(k, 0.25, 0.06, 175, 0, -4);
  set_torso(k, 0, -10, -10, 5, -20, -6);
  k.left_arm = arm(0, 5, 115, -40, 0, 30, 0);
  k.right_arm = arm(14, 0, 15, 82, 25, 18, 10);
  keys.push_back(k);

  k = key(6.95, 0.20, {0.04, 0.70, 190}, {0.62, 0.72, 175});  // wide plie, facing the back
  set_pelvis(k, 0.5, 0.10, 180, 8, 0);
  set_torso(k, 18, 0, 0, 18, 0, 0);
  k.left_arm = k.right_arm = arm(5, 0, 45, -20, 0, 60, 0);  // rounded, low in front
  keys.push_back(k);
}

// Second half turn (completing a full turn), then travelling back and closing.
void second_half_turn(std::vector<DemoKeyPose>& keys) {
  DemoKeyPose k = key(7.70, 0.00, {0.04, 0.70, 278}, {0.04, 0.40, 262});
  set_pelvis(k, 0.5, 0.05, 270, 0, 0);
  set_torso(k, 0, 4, 12, -4, 28, 0);
  k.left_arm = arm(8, 0, 20, 30, 0, 40, 0);
  k.right_arm = arm(0, 10, 100, -10, 0, 90, 0);
  keys.push_back(k);

  k = key(8.40, 0.16, {0.34, 0.40, 368}, {0.04, 0.40, 352});
  set_pelvis(k, 0.5, 0.04, 360, 0, 0);
  set_torso(k, 0, -4, 12, -2, 25, 0);
  k.left_arm = arm(0, 10, 100, -12, 0, 90, 0);
  k.right_arm = arm(8, 0, 20, 30, 0, 40, 0);
  keys.push_back(k);

  k = key(9.05, 0.10, {0.34, 0.40, 368}, {0.06, 0.10, 352});  // right steps back, arms up
  set_pelvis(k, 0.4, 0.06, 360, -3, -2);
  set_torso(k, -6, 0, 0, -14, 0, 0);
  k.left_arm = k.right_arm = arm(15, 0, 8, 85, 20, 15, 10);
  keys.push_back(k);

  k = key(10.00, 0.30, {0.32, 0.10, 368}, {0.06, 0.10, 352});  // left closes: final pose
  set_pelvis(k, 0.5, 0.025, 358, 0, 0);
  set_torso(k, -2, 0, 5, -8, 6, 0);
  k.left_arm = k.right_arm = arm(2, 0, 25, -35, 0, 10, -15);
  keys.push_back(k);
}

}  // namespace

bool demo_foot_still(const DemoFootKey& a, const DemoFootKey& b) {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.z - b.z) < 1e-9 && std::abs(a.yaw - b.yaw) < 1e-9;
}

std::vector<DemoKeyPose> demo_choreography() {
  std::vector<DemoKeyPose> keys{opening()};
  step_touch(keys);
  first_half_turn(keys);
  second_half_turn(keys);
  return keys;
}

}  // namespace kosei
