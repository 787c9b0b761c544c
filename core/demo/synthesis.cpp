#include "core/demo/synthesis.h"

#include <algorithm>
#include <cmath>

#include "core/base/min_jerk.h"
#include "core/demo/leg_ik.h"
#include "core/demo/timeline.h"

namespace kosei {
namespace {

using JointRotations = std::array<Quat, demo::JointCount>;

constexpr int kArmJointCount = 5;
constexpr std::array<demo::Joint, kArmJointCount> kLeftArm = {
    demo::LeftShoulder, demo::LeftArm, demo::LeftForeArm, demo::LeftHand, demo::LeftHandIndex1};
constexpr std::array<demo::Joint, kArmJointCount> kRightArm = {demo::RightShoulder, demo::RightArm,
                                                               demo::RightForeArm, demo::RightHand,
                                                               demo::RightHandIndex1};
constexpr std::array<demo::Joint, 3> kSpine = {demo::LowerBack, demo::Spine, demo::Spine1};
constexpr std::array<demo::Joint, 3> kNeck = {demo::Neck, demo::Neck1, demo::Head};

Quat rot(Axis axis, double degrees) {
  return quat_axis_angle(axis, deg_to_rad(degrees));
}

// The rotation mirrored across the body's midline (the YZ plane): (w, x, y, z) -> (w, x, -y, -z).
Quat mirror_x(const Quat& q) {
  return Quat(q.w(), q.x(), -q.y(), -q.z());
}

// A bend, side lean and twist shared over a chain of joints by `shares`.
void set_chain(JointRotations& out, const std::array<demo::Joint, 3>& chain,
               const std::array<double, 3>& shares, double bend, double side, double twist) {
  for (size_t i = 0; i < chain.size(); ++i) {
    const double w = shares[i];
    out[chain[i]] = rot(Axis::Y, twist * w) * rot(Axis::X, bend * w) * rot(Axis::Z, -side * w);
  }
}

// Left-arm rotations of one key (the right arm uses their mirror images).
std::array<Quat, kArmJointCount> arm_rotations(const DemoArmKey& a) {
  return {rot(Axis::Y, -a.clavicle_forward) * rot(Axis::Z, a.clavicle_up),
          rot(Axis::Y, -a.swing_forward) * rot(Axis::Z, a.raise) * rot(Axis::X, a.twist),
          rot(Axis::Y, -a.elbow), rot(Axis::Z, a.wrist), rot(Axis::Z, -12.0)};
}

// The key pose's joint rotations above the hips (legs are solved per frame).
JointRotations key_rotations(const DemoKeyPose& k) {
  JointRotations out;
  out.fill(Quat::Identity());
  set_chain(out, kSpine, {0.3, 0.35, 0.35}, k.spine_bend, k.spine_side, k.spine_twist);
  set_chain(out, kNeck, {0.3, 0.3, 0.4}, k.head_pitch, k.head_roll, k.head_yaw);
  const auto left = arm_rotations(k.left_arm);
  const auto right = arm_rotations(k.right_arm);
  for (int i = 0; i < kArmJointCount; ++i) {
    out[kLeftArm[i]] = left[i];
    out[kRightArm[i]] = mirror_x(right[i]);
  }
  return out;
}

// A key pose placed in the world.
struct PlacedKey {
  Vec3 root;                        // hips position
  double yaw, pitch, roll;          // pelvis, radians; yaw about world +Y, unwrapped
  std::array<Vec3, 2> ankle;        // ankle targets (left, right)
  std::array<double, 2> foot_yaw;   // radians, unwrapped
  std::array<double, 2> arm_raise;  // degrees (left, right), for the arm style
  JointRotations local;
};

struct Context {
  const DemoPerformerSpec* spec = nullptr;
  Skeleton skeleton;
  std::vector<PlacedKey> keys;
  std::array<DemoTimeline, kBodyPartCount> timelines;
  std::array<std::vector<double>, 2> lift;  // per foot and segment: swing height (m)
};

Vec3 on_floor(const DemoPerformerSpec& spec, double x, double z, double height) {
  const Vec3 local = rot(Axis::Y, spec.start_yaw) * Vec3(x, 0.0, z);
  return spec.start_position + local + Vec3(0.0, height, 0.0);
}

PlacedKey place_key(const DemoPerformerSpec& spec, const DemoKeyPose& k, double hip_height,
                    double ankle_height) {
  PlacedKey p;
  const double w = k.weight_left;
  const double x = k.right_foot.x + w * (k.left_foot.x - k.right_foot.x);
  const double z = k.right_foot.z + w * (k.left_foot.z - k.right_foot.z);
  p.root = on_floor(spec, x, z, hip_height - k.drop);
  p.yaw = deg_to_rad(spec.start_yaw + k.yaw);
  p.pitch = deg_to_rad(k.pitch);
  p.roll = deg_to_rad(k.roll);
  const DemoFootKey* feet[2] = {&k.left_foot, &k.right_foot};
  for (int s = 0; s < 2; ++s) {
    p.ankle[s] = on_floor(spec, feet[s]->x, feet[s]->z, ankle_height);
    p.foot_yaw[s] = deg_to_rad(spec.start_yaw + feet[s]->yaw);
  }
  p.arm_raise = {k.left_arm.raise, k.right_arm.raise};
  p.local = key_rotations(k);
  return p;
}

std::array<DemoTimeline, kBodyPartCount> make_timelines(const DemoPerformerSpec& spec) {
  std::array<DemoTimeline, kBodyPartCount> out;
  for (int p = 0; p < kBodyPartCount; ++p)
    out[p] = make_demo_timeline(spec.keys, spec.part_offsets[p]);
  return out;
}

Context make_context(const DemoPerformerSpec& spec) {
  Context c;
  c.spec = &spec;
  c.skeleton = make_demo_skeleton(spec.proportions);
  const double hip_height = c.skeleton.offsets[demo::Hips].y();
  const double ankle_height = demo_ankle_height(spec.proportions);
  for (const DemoKeyPose& k : spec.keys)
    c.keys.push_back(place_key(spec, k, hip_height, ankle_height));
  c.timelines = make_timelines(spec);
  const double full_lift = 0.06 * spec.proportions.leg, full_step = 0.15 * spec.proportions.leg;
  for (int s = 0; s < 2; ++s) {
    for (size_t k = 0; k + 1 < c.keys.size(); ++k) {
      const Vec3 step = c.keys[k + 1].ankle[s] - c.keys[k].ankle[s];
      c.lift[s].push_back(full_lift * std::min(1.0, step.norm() / full_step));
    }
  }
  return c;
}

double lerp(double a, double b, double s) {
  return a + (b - a) * s;
}

Quat pose_root(const Context& c, double t, Motion& m, int frame) {
  const DemoPhase ph = c.timelines[static_cast<int>(BodyPart::Waist)].phase(t);
  const PlacedKey& a = c.keys[ph.from];
  const PlacedKey& b = c.keys[ph.from + 1];
  const double s = min_jerk(ph.tau);
  m.root_positions[frame] = a.root + (b.root - a.root) * s;
  const Quat q = quat_axis_angle(Axis::Y, lerp(a.yaw, b.yaw, s)) *
                 quat_axis_angle(Axis::X, lerp(a.pitch, b.pitch, s)) *
                 quat_axis_angle(Axis::Z, lerp(a.roll, b.roll, s));
  m.rotation(frame, demo::Hips) = q;
  return q;
}

void pose_torso(const Context& c, double t, Motion& m, int frame) {
  const DemoStyle& style = c.spec->style;
  const DemoPhase ph = c.timelines[static_cast<int>(BodyPart::Chest)].phase(t);
  const PlacedKey& a = c.keys[ph.from];
  const PlacedKey& b = c.keys[ph.from + 1];
  const double s = min_jerk(ph.tau);
  for (demo::Joint j : kSpine)
    m.rotation(frame, j) = quat_slerp_shortest(a.local[j], b.local[j], s);
  const double s_head = delayed_min_jerk(ph.tau, style.head_delay);
  for (demo::Joint j : kNeck)
    m.rotation(frame, j) = quat_slerp_shortest(a.local[j], b.local[j], s_head);
  // Secondary motion: a side sway inside each movement (alternating sides) and breathing.
  const double side = ph.from % 2 == 0 ? 1.0 : -1.0;
  m.rotation(frame, demo::Spine) *= rot(Axis::Z, side * style.sway * smooth_bump(ph.tau));
  const double breath = style.breath_amplitude * std::sin(2.0 * kPi * style.breath_hz * t);
  m.rotation(frame, demo::Spine1) *= rot(Axis::X, -breath);
  m.rotation(frame, demo::Neck) *= rot(Axis::X, 0.5 * breath);
}

// One arm: the shoulder and upper arm on the plain minimum-jerk clock, forearm and hand on
// delayed clocks, plus the style's upper-arm twist that peaks mid-movement.
void pose_arm(const Context& c, int side, double t, Motion& m, int frame) {
  const DemoStyle& style = c.spec->style;
  const BodyPart part = side == 0 ? BodyPart::LeftHand : BodyPart::RightHand;
  const auto& joints = side == 0 ? kLeftArm : kRightArm;
  const DemoPhase ph = c.timelines[static_cast<int>(part)].phase(t);
  const PlacedKey& a = c.keys[ph.from];
  const PlacedKey& b = c.keys[ph.from + 1];
  const double s = min_jerk(ph.tau);
  const double s_fore = delayed_min_jerk(ph.tau, style.forearm_delay);
  const double s_wrist = delayed_min_jerk(ph.tau, style.wrist_delay);
  const double clocks[kArmJointCount] = {s, s, s_fore, s_wrist, s_wrist};
  for (int i = 0; i < kArmJointCount; ++i)
    m.rotation(frame, joints[i]) =
        quat_slerp_shortest(a.local[joints[i]], b.local[joints[i]], clocks[i]);
  // Rising turns the upper arm outward (negative about the bone for the left arm; the mirror
  // image for the right, which is the same quaternion).
  const double rise = b.arm_raise[side] - a.arm_raise[side];
  const double twist =
      std::clamp(-style.arm_twist_per_raise * rise, -style.max_arm_twist, style.max_arm_twist);
  if (twist == 0.0) return;
  m.rotation(frame, joints[1]) *= rot(Axis::X, twist * smooth_bump(ph.tau));
  const double late = std::pow(ph.tau, style.forearm_delay);
  m.rotation(frame, joints[2]) *= rot(Axis::X, 0.5 * twist * smooth_bump(late));
}

void pose_legs(const Context& c, const Quat& root_q, double t, Motion& m, int frame) {
  const Skeleton& sk = c.skeleton;
  const Vec3 root = m.root_positions[frame];
  const Vec3 pelvis_forward = root_q * Vec3::UnitZ();
  for (int side = 0; side < 2; ++side) {
    const BodyPart part = side == 0 ? BodyPart::LeftFoot : BodyPart::RightFoot;
    const int hip = side == 0 ? demo::LHipJoint : demo::RHipJoint;
    const DemoPhase ph = c.timelines[static_cast<int>(part)].phase(t);
    const PlacedKey& a = c.keys[ph.from];
    const PlacedKey& b = c.keys[ph.from + 1];
    const double s = min_jerk(ph.tau);
    const double yaw = lerp(a.foot_yaw[side], b.foot_yaw[side], s);
    DemoLegInput in;
    in.parent_world = root_q;  // the pelvis joints (LHipJoint, RHipJoint) keep identity
    in.hip = root + root_q * (sk.offsets[hip] + sk.offsets[hip + 1]);
    in.thigh = sk.offsets[hip + 2].norm();
    in.shin = sk.offsets[hip + 3].norm();
    in.ankle_target = a.ankle[side] + (b.ankle[side] - a.ankle[side]) * s +
                      Vec3::UnitY() * (c.lift[side][ph.from] * smooth_bump(ph.tau));
    const Vec3 foot_forward(std::sin(yaw), 0.0, std::cos(yaw));
    in.knee_forward = Vec3(pelvis_forward.x(), 0.0, pelvis_forward.z()).normalized() + foot_forward;
    in.foot_world = quat_axis_angle(Axis::Y, yaw);
    const DemoLegPose leg = solve_demo_leg(in);
    m.rotation(frame, hip + 1) = leg.thigh;
    m.rotation(frame, hip + 2) = leg.shin;
    m.rotation(frame, hip + 3) = leg.foot;
  }
}

// Flips quaternions onto the hemisphere of the previous frame, joint by joint.
void make_sign_continuous(Motion& m) {
  for (int f = 1; f < m.frame_count; ++f)
    for (int j = 0; j < m.joint_count(); ++j)
      m.rotation(f, j) = quat_same_hemisphere(m.rotation(f, j), m.rotation(f - 1, j));
}

int frame_count_of(const DemoPerformerSpec& spec, double fps) {
  return static_cast<int>(std::lround(spec.duration() * fps)) + 1;
}

}  // namespace

Motion generate_demo_motion(const DemoPerformerSpec& spec, double fps) {
  const Context c = make_context(spec);
  Motion m;
  m.skeleton = c.skeleton;
  m.frame_time = 1.0 / fps;
  m.resize(frame_count_of(spec, fps), false);
  for (int f = 0; f < m.frame_count; ++f) {
    const double t = std::min(spec.duration(), f / fps);
    const Quat root_q = pose_root(c, t, m, f);
    pose_torso(c, t, m, f);
    pose_arm(c, 0, t, m, f);
    pose_arm(c, 1, t, m, f);
    pose_legs(c, root_q, t, m, f);
  }
  make_sign_continuous(m);
  return m;
}

DemoTruth demo_truth(const DemoPerformerSpec& spec, double fps, int frame_count) {
  const auto timelines = make_timelines(spec);
  const int n = static_cast<int>(spec.keys.size());
  DemoTruth truth;
  for (int k = 0; k < n; ++k) truth.key_times.push_back(timelines[0].stop_time(k));
  for (int p = 0; p < kBodyPartCount; ++p) {
    const auto part = static_cast<BodyPart>(p);
    const bool foot = part == BodyPart::LeftFoot || part == BodyPart::RightFoot;
    auto& frames = truth.stop_frames[p];
    for (int k = 0; k < n; ++k) {
      if (foot && k > 0 && k + 1 < n) {
        auto foot_at = [&](int i) -> const DemoFootKey& {
          return part == BodyPart::LeftFoot ? spec.keys[i].left_foot : spec.keys[i].right_foot;
        };
        if (demo_foot_still(foot_at(k - 1), foot_at(k)) &&
            demo_foot_still(foot_at(k), foot_at(k + 1)))
          continue;
      }
      int frame = static_cast<int>(std::lround(timelines[p].stop_time(k) * fps));
      frame = k == 0 ? 0 : (k + 1 == n ? frame_count - 1 : std::clamp(frame, 1, frame_count - 2));
      if (frames.empty() || frame > frames.back()) frames.push_back(frame);
    }
  }
  return truth;
}

}  // namespace kosei
