// The choreography of the built-in demo: the key poses of the reference performer (A), as dance
// parameters rather than joint rotations, so that a second performer can be derived from them by
// changing times, angles and proportions.
//
// Conventions (all angles in degrees, lengths in metres of the reference proportions):
// * The dance frame is the performer's own start frame: x to the performer's left at the start,
//   z forward, y up. The performer's start position and facing place it on the world floor.
// * Positive yaw turns to the performer's left (about +Y). Spine bend and head pitch are forward
//   (nodding down), side bend and head roll lean to the performer's own left, twists turn left.
// * Arms are written for the left arm and mirrored for the right: clavicle_up lifts the shoulder,
//   clavicle_forward protracts it, swing_forward swings the arm forward from the side (90 =
//   pointing forward, negative = behind), raise lifts it from horizontal (90 = up, -90 = down),
//   twist rolls the upper arm about its length, elbow flexes, wrist bends the hand up.
#pragma once

#include <string_view>
#include <vector>

namespace kosei {

// Where a foot stands: the ankle's floor position in the dance frame and the toes' heading.
struct DemoFootKey {
  double x = 0.0, z = 0.0;
  double yaw = 0.0;  // degrees, unwrapped (a full turn reaches 360)
};

struct DemoArmKey {
  double clavicle_up = 0.0, clavicle_forward = 0.0;
  double swing_forward = 0.0, raise = 0.0, twist = 0.0;
  double elbow = 0.0, wrist = 0.0;
};

struct DemoKeyPose {
  double time =
      0.0;  // seconds: the middle of the hold (the first key is at 0, the last at the end)
  double hold = 0.0;  // seconds the body rests at this pose (one-sided at the first and last key)
  DemoFootKey left_foot, right_foot;
  double weight_left = 0.5;  // where the hips stand between the feet: 0 over the right, 1 the left
  double drop = 0.0;         // metres the hips sink below the rest height (knee bend)
  double yaw = 0.0, pitch = 0.0,
         roll = 0.0;  // pelvis: heading (unwrapped), forward tilt, left hip up
  double spine_bend = 0.0, spine_side = 0.0, spine_twist = 0.0;
  double head_pitch = 0.0, head_yaw = 0.0, head_roll = 0.0;
  DemoArmKey left_arm, right_arm;
};

// Performer A's key poses in time order: 14 keys over 10 s (a step-touch travelling left, a
// contraction, a lunge with a punch, a half turn in two steps, a wide plie, a second half turn and
// a closing pose). Every key moves both arms relative to the previous one. The poses are data,
// assets/demo/choreography.json (format: choreography_file.h), embedded into this library at
// build time and parsed here: the file in assets/ is their one source, and no program (the
// viewer, kosei-cli, the tests, the Python module, installed or not) has to find it at run time.
// The embedded file is checked by tests/core/demo/choreography_file_test.cpp; were it ever
// broken, this reports FILE:LINE on stderr and aborts (a defect of the build, not of input).
std::vector<DemoKeyPose> demo_choreography();

// The text of assets/demo/choreography.json, embedded at build time.
std::string_view demo_choreography_json();

// True when the foot stands in the same place with the same heading in both keys.
bool demo_foot_still(const DemoFootKey& a, const DemoFootKey& b);

}  // namespace kosei
