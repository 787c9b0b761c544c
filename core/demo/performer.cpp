#include "core/demo/performer.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/demo_random.h"

namespace kosei {
namespace {

// Named random streams, so that each aspect draws its own numbers.
enum Stream : std::uint64_t { kTimingA = 1, kTimingB = 2, kKeyJitterB = 3, kPoseB = 4 };

// Timing habits of a performer: how much the feet lead and the hands follow the key times.
struct PartTiming {
  double foot_lead, foot_jitter, hand_lag, hand_jitter;
};

// Rescales key times so the duration is a whole number of frames at `fps`.
void snap_to_frames(std::vector<DemoKeyPose>& keys, double fps) {
  const double duration = keys.back().time;
  const double frames = std::max(1.0, std::round(duration * fps));
  const double scale = frames / fps / duration;
  for (DemoKeyPose& k : keys) k.time *= scale;
  keys.back().time = frames / fps;
}

std::array<std::vector<double>, kBodyPartCount> part_offsets(size_t key_count,
                                                             const PartTiming& timing,
                                                             std::uint64_t seed) {
  DemoRandom rng(seed);
  std::array<std::vector<double>, kBodyPartCount> out;
  for (int p = 0; p < kBodyPartCount; ++p) {
    out[p].assign(key_count, 0.0);
    const auto part = static_cast<BodyPart>(p);
    const bool foot = part == BodyPart::LeftFoot || part == BodyPart::RightFoot;
    const bool hand = part == BodyPart::LeftHand || part == BodyPart::RightHand;
    if (!foot && !hand) continue;  // waist, chest and head keep the whole-body key times
    for (double& o : out[p]) {
      o = foot ? -timing.foot_lead + rng.uniform(-timing.foot_jitter, timing.foot_jitter)
               : timing.hand_lag + rng.uniform(-timing.hand_jitter, timing.hand_jitter);
    }
  }
  return out;
}

// B's clock as a function of A's normalised time u in [0, 1]: monotone, non-linear, fixing 0 and
// 1. warp(u) = u + a sin(2 pi u) / (2 pi) + b sin(4 pi u) / (4 pi), warp' = 1 + a cos + b cos > 0.
constexpr double kWarpA = 0.12, kWarpB = -0.06;
double warp(double u) {
  return u + kWarpA * std::sin(2.0 * kPi * u) / (2.0 * kPi) +
         kWarpB * std::sin(4.0 * kPi * u) / (4.0 * kPi);
}
double warp_rate(double u) {
  return 1.0 + kWarpA * std::cos(2.0 * kPi * u) + kWarpB * std::cos(4.0 * kPi * u);
}

void retime_for_b(std::vector<DemoKeyPose>& keys, std::uint64_t seed) {
  constexpr double kLonger = 1.035, kJitter = 0.035;
  DemoRandom rng(seed);
  const double end_a = keys.back().time;
  const double end_b = end_a * kLonger;
  for (size_t k = 0; k < keys.size(); ++k) {
    const double u = keys[k].time / end_a;
    const bool inner = k > 0 && k + 1 < keys.size();
    keys[k].time = end_b * warp(u) + (inner ? rng.uniform(-kJitter, kJitter) : 0.0);
    keys[k].hold *= warp_rate(u) * kLonger;
  }
  keys.back().time = end_b;
}

// Picks `count` distinct indices below `n` (a partial Fisher-Yates shuffle).
std::vector<int> pick_distinct(DemoRandom& rng, int n, int count) {
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  for (int i = 0; i < count; ++i) {
    const int j = i + static_cast<int>(rng.next_u64() % static_cast<std::uint64_t>(n - i));
    std::swap(all[i], all[j]);
  }
  all.resize(count);
  return all;
}

// One arm's stop pose moved on one joint: the upper arm (one of its three angles), the elbow or
// the wrist, by +-(5..15) degrees; the elbow does not hyperextend.
void perturb_arm(DemoRandom& rng, DemoArmKey& arm, int joint) {
  double delta = rng.sign() * rng.uniform(5.0, 15.0);
  if (joint == 0) {
    double* upper[] = {&arm.swing_forward, &arm.raise, &arm.twist};
    *upper[rng.next_u64() % 3] += delta;
  } else if (joint == 1) {
    if (arm.elbow + delta < 3.0) delta = -delta;
    arm.elbow += delta;
  } else {
    arm.wrist += delta;
  }
}

// B's stop poses: at every key three distinct arm joints (of six) move by 5-15 degrees and one or
// two spine or head angles by 5-10 (spread over three joints, so the lean stays plausible); B
// also carries its shoulders a little higher and bends its spine a little more.
void perturb_poses_for_b(std::vector<DemoKeyPose>& keys, std::uint64_t seed) {
  DemoRandom rng(seed);
  for (DemoKeyPose& k : keys) {
    for (int slot : pick_distinct(rng, 6, 3))
      perturb_arm(rng, slot < 3 ? k.left_arm : k.right_arm, slot % 3);
    double* torso[] = {&k.spine_bend, &k.spine_side, &k.spine_twist, &k.head_yaw, &k.head_pitch};
    const int torso_count = 1 + static_cast<int>(rng.next_u64() % 2);
    for (int slot : pick_distinct(rng, 5, torso_count))
      *torso[slot] += rng.sign() * rng.uniform(5.0, 10.0);
    k.left_arm.clavicle_up += 4.0;
    k.right_arm.clavicle_up += 4.0;
    k.spine_bend *= 1.15;
    k.drop += 0.01;
  }
}

void scale_lengths(std::vector<DemoKeyPose>& keys, double leg) {
  for (DemoKeyPose& k : keys) {
    for (DemoFootKey* f : {&k.left_foot, &k.right_foot}) {
      f->x *= leg;
      f->z *= leg;
    }
    k.drop *= leg;
  }
}

}  // namespace

DemoPerformerSpec demo_performer_a(const std::vector<DemoKeyPose>& choreography, std::uint64_t seed,
                                   double fps) {
  DemoPerformerSpec spec;
  spec.name = "performer-a";
  spec.keys = choreography;
  snap_to_frames(spec.keys, fps);
  spec.part_offsets = part_offsets(spec.keys.size(), {0.030, 0.008, 0.015, 0.010},
                                   demo_stream_seed(seed, kTimingA));
  spec.style.head_delay = 1.15;
  spec.style.sway = 1.0;
  spec.style.breath_amplitude = 0.6;
  spec.style.breath_hz = 0.23;
  spec.start_position = Vec3(-0.75, 0.0, 0.0);
  spec.start_yaw = 0.0;
  return spec;
}

DemoPerformerSpec demo_performer_b(const std::vector<DemoKeyPose>& choreography, std::uint64_t seed,
                                   double fps) {
  DemoPerformerSpec spec;
  spec.name = "performer-b";
  spec.proportions = {1.11, 1.09, 1.05, 1.17};
  spec.keys = choreography;
  retime_for_b(spec.keys, demo_stream_seed(seed, kKeyJitterB));
  perturb_poses_for_b(spec.keys, demo_stream_seed(seed, kPoseB));
  scale_lengths(spec.keys, spec.proportions.leg);
  snap_to_frames(spec.keys, fps);
  spec.part_offsets = part_offsets(spec.keys.size(), {0.040, 0.010, 0.025, 0.012},
                                   demo_stream_seed(seed, kTimingB));
  spec.style.arm_twist_per_raise = 0.35;
  spec.style.max_arm_twist = 30.0;
  spec.style.forearm_delay = 1.45;
  spec.style.wrist_delay = 1.8;
  spec.style.head_delay = 1.5;
  spec.style.sway = 3.0;
  spec.style.breath_amplitude = 0.9;
  spec.style.breath_hz = 0.28;
  spec.start_position = Vec3(0.75, 0.0, 0.0);
  spec.start_yaw = -30.0;
  return spec;
}

}  // namespace kosei
