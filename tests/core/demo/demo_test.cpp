#include "core/demo/demo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/base/demo_random.h"
#include "core/base/min_jerk.h"
#include "core/demo/leg_ik.h"
#include "core/demo/noise.h"
#include "core/demo/skeleton.h"

namespace kosei {
namespace {

constexpr int kLeftHand = static_cast<int>(BodyPart::LeftHand);
constexpr int kWaist = static_cast<int>(BodyPart::Waist);
constexpr int kChest = static_cast<int>(BodyPart::Chest);

DemoOptions noise_free() {
  DemoOptions o;
  o.noise_mm = 0.0;
  return o;
}

// Heading (radians about +Y) of the hips' forward direction at `frame`.
double heading(const Motion& m, int frame) {
  const Vec3 f = m.rotation(frame, demo::Hips) * Vec3::UnitZ();
  return std::atan2(f.x(), f.z());
}

// Positions of `joint` relative to the hips in the body-centred heading frame (the hips' yaw
// removed), as the analysis sees them, for every frame.
std::vector<Vec3> body_frame_track(const Motion& m, int joint) {
  std::vector<Vec3> out(m.frame_count);
  for (int f = 0; f < m.frame_count; ++f) {
    const auto w = world_positions(m, f);
    out[f] = quat_axis_angle(Axis::Y, -heading(m, f)) * (w[joint] - w[demo::Hips]);
  }
  return out;
}

// Speed (units per second) by backward differences; speed[0] = speed[1].
std::vector<double> speed_of(const std::vector<Vec3>& track, double fps) {
  std::vector<double> s(track.size(), 0.0);
  for (size_t f = 1; f < track.size(); ++f) s[f] = (track[f] - track[f - 1]).norm() * fps;
  if (s.size() > 1) s[0] = s[1];
  return s;
}

// Number of maxima of v on [a, b] that stand out by at least `prominence` * max from the minima
// on both sides (so a plateau with ripples counts once).
int prominent_peaks(const std::vector<double>& v, int a, int b, double prominence) {
  const double top = *std::max_element(v.begin() + a, v.begin() + b + 1);
  const double step = prominence * top;
  int peaks = 0;
  bool rising = true;
  double high = v[a], low = v[a];
  for (int f = a + 1; f <= b; ++f) {
    if (rising) {
      high = std::max(high, v[f]);
      if (high - v[f] > step) {
        ++peaks;
        rising = false;
        low = v[f];
      }
    } else {
      low = std::min(low, v[f]);
      if (v[f] - low > step) {
        rising = true;
        high = v[f];
      }
    }
  }
  return peaks;
}

bool same_bits(const Motion& a, const Motion& b) {
  if (a.frame_count != b.frame_count || a.rotations.size() != b.rotations.size()) return false;
  for (size_t i = 0; i < a.rotations.size(); ++i)
    if (a.rotations[i].coeffs() != b.rotations[i].coeffs()) return false;
  for (size_t i = 0; i < a.root_positions.size(); ++i)
    if (a.root_positions[i] != b.root_positions[i]) return false;
  return a.translations == b.translations;
}

// Rest-pose world positions of the joints (root at its rest offset).
std::vector<Vec3> rest_positions(const Skeleton& s) {
  std::vector<Vec3> p(s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j)
    p[j] = j == 0 ? s.offsets[0] : Vec3(p[s.parents[j]] + s.offsets[j]);
  return p;
}

double rest_height(const Skeleton& s) {
  const auto p = rest_positions(s);
  const Vec3 top = p[demo::Head] + *s.end_sites[demo::Head];
  const Vec3 toe = p[demo::LeftToeBase] + *s.end_sites[demo::LeftToeBase];
  return top.y() - toe.y();
}

double arm_length(const Skeleton& s) {
  double len = 0.0;
  for (int j : {demo::LeftForeArm, demo::LeftHand, demo::LeftHandIndex1})
    len += s.offsets[j].norm();
  return len + s.end_sites[demo::LeftHandIndex1]->norm();
}

TEST(DemoRandom, MatchesTheSplitmix64ReferenceSequence) {
  // First outputs of splitmix64 seeded with 0 (the reference implementation's published values).
  DemoRandom r(0);
  EXPECT_EQ(r.next_u64(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.next_u64(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(r.next_u64(), 0x06C45D188009454Full);
  DemoRandom u(7);
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = u.normal();
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sum_sq / 20000, 1.0, 0.05);
}

TEST(MinJerk, ProfileHitsEndsWithZeroSpeedAndPeaksInTheMiddle) {
  EXPECT_DOUBLE_EQ(min_jerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(min_jerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(min_jerk(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(min_jerk(2.0), 1.0);
  EXPECT_DOUBLE_EQ(min_jerk_rate(0.5), 1.875);
  EXPECT_DOUBLE_EQ(min_jerk_rate(0.0), 0.0);
  EXPECT_NEAR(min_jerk_rate(0.3), min_jerk_rate(0.7), 1e-12);
  // Numerical derivative agrees with the rate.
  EXPECT_NEAR((min_jerk(0.3 + 1e-6) - min_jerk(0.3 - 1e-6)) / 2e-6, min_jerk_rate(0.3), 1e-6);
  // The delayed clock ends together with the plain one but lags inside.
  EXPECT_DOUBLE_EQ(delayed_min_jerk(1.0, 1.6), 1.0);
  EXPECT_LT(delayed_min_jerk(0.5, 1.6), min_jerk(0.5));
  EXPECT_DOUBLE_EQ(smooth_bump(0.0), 0.0);
  EXPECT_DOUBLE_EQ(smooth_bump(1.0), 0.0);
  EXPECT_NEAR(smooth_bump(0.5), 1.0, 1e-15);
}

TEST(DemoLegIk, PlacesTheAnkleOnTheTargetWithTheKneeForward) {
  const double thigh = 0.42, shin = 0.40;
  const Quat parent = quat_axis_angle(Axis::Y, 0.7) * quat_axis_angle(Axis::X, 0.1);
  const Vec3 hip(0.2, 0.9, -0.1);
  for (const Vec3& target : {Vec3(0.25, 0.1, 0.0), Vec3(0.0, 0.3, 0.2), Vec3(0.5, 0.2, -0.3)}) {
    DemoLegInput in;
    in.parent_world = parent;
    in.hip = hip;
    in.thigh = thigh;
    in.shin = shin;
    in.ankle_target = target;
    in.knee_forward = Vec3(0.3, 0.0, 1.0);
    in.foot_world = quat_axis_angle(Axis::Y, 0.4);
    const DemoLegPose leg = solve_demo_leg(in);
    EXPECT_TRUE(leg.reached);
    const Quat thigh_world = parent * leg.thigh;
    const Vec3 knee = hip + thigh_world * Vec3(0.0, -thigh, 0.0);
    const Quat shin_world = thigh_world * leg.shin;
    const Vec3 ankle = knee + shin_world * Vec3(0.0, -shin, 0.0);
    EXPECT_NEAR((ankle - target).norm(), 0.0, 1e-9);
    EXPECT_NEAR(quat_angle_between(shin_world * leg.foot, in.foot_world), 0.0, 1e-7);
    // The knee sits in front of the hip-ankle line, towards knee_forward.
    const Vec3 dir = (target - hip).normalized();
    const Vec3 off = (knee - hip) - (knee - hip).dot(dir) * dir;
    EXPECT_GT(off.dot(in.knee_forward), 0.0);
  }
  DemoLegInput far;
  far.hip = Vec3(0.0, 1.0, 0.0);
  far.ankle_target = Vec3(0.0, -1.0, 0.0);
  EXPECT_FALSE(solve_demo_leg(far).reached);
}

TEST(Demo, IsDeterministicAndSeeded) {
  const auto a = generate_demo_pair();
  const auto b = generate_demo_pair();
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(same_bits(a[i].motion, b[i].motion)) << a[i].name;
    EXPECT_EQ(a[i].truth.key_times, b[i].truth.key_times);
    EXPECT_EQ(a[i].truth.stop_frames, b[i].truth.stop_frames);
  }
  DemoOptions other;
  other.seed = 12345;
  const auto c = generate_demo_pair(other);
  EXPECT_FALSE(same_bits(a[0].motion, c[0].motion));
  EXPECT_FALSE(same_bits(a[1].motion, c[1].motion));
  EXPECT_NE(a[1].truth.key_times, c[1].truth.key_times);
}

TEST(Demo, MotionsAreValidLongAndFullBody) {
  for (const DemoPerformer& p : generate_demo_pair()) {
    const Motion& m = p.motion;
    EXPECT_EQ(problem_of(validate_motion(m)), "") << p.name;
    EXPECT_GE(m.joint_count(), 20);
    EXPECT_DOUBLE_EQ(m.fps(), 120.0);
    EXPECT_GE(m.duration(), 8.0);
    EXPECT_LE(m.duration(), 12.0);
    EXPECT_GE(p.truth.key_times.size(), 10u);
    EXPECT_TRUE(m.translations.empty());
  }
  const auto pair = generate_demo_pair();
  EXPECT_EQ(pair[0].name, "performer-a");
  EXPECT_EQ(pair[1].name, "performer-b");
  DemoOptions slow;
  slow.fps = 60.0;
  const auto at60 = generate_demo_pair(slow);
  EXPECT_EQ(at60[0].motion.frame_count, 601);
  EXPECT_EQ(problem_of(validate_motion(at60[1].motion)), "");
}

TEST(Demo, SkeletonHasCmuNamesAChannelLayoutAndAStandingTPose) {
  const Skeleton s = generate_demo_pair()[0].motion.skeleton;
  for (const char* name :
       {"Hips",      "LowerBack",     "Spine",        "Spine1",       "Neck",
        "Neck1",     "Head",          "LeftShoulder", "LeftArm",      "LeftForeArm",
        "LeftHand",  "RightShoulder", "RightArm",     "RightForeArm", "RightHand",
        "LHipJoint", "LeftUpLeg",     "LeftLeg",      "LeftFoot",     "LeftToeBase",
        "RHipJoint", "RightUpLeg",    "RightLeg",     "RightFoot",    "RightToeBase"})
    EXPECT_GE(s.find(name), 0) << name;
  EXPECT_EQ(s.find("LeftHand"), demo::LeftHand);
  EXPECT_EQ(s.find("RightHandIndex1"), demo::RightHandIndex1);
  for (int j : {demo::Head, demo::LeftHandIndex1, demo::RightHandIndex1, demo::LeftToeBase,
                demo::RightToeBase})
    EXPECT_TRUE(s.end_sites[j].has_value()) << s.names[j];
  const std::vector<Channel> root = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                     Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  EXPECT_EQ(s.channels[0], root);
  for (int j = 1; j < s.joint_count(); ++j) EXPECT_EQ(s.channels[j], rot) << s.names[j];
  // Rest pose: Y up, left along +X, facing +Z, standing on the floor, arms out (T-pose).
  const auto p = rest_positions(s);
  EXPECT_GT(p[demo::Head].y(), p[demo::Hips].y() + 0.5);
  EXPECT_GT(p[demo::LeftHand].x(), 0.6);
  EXPECT_LT(p[demo::RightHand].x(), -0.6);
  EXPECT_NEAR(p[demo::LeftHand].y(), p[demo::LeftArm].y(), 1e-12);
  EXPECT_GT(p[demo::LeftUpLeg].x(), 0.0);
  const Vec3 toe = p[demo::LeftToeBase] + *s.end_sites[demo::LeftToeBase];
  EXPECT_GT(toe.z(), p[demo::LeftFoot].z() + 0.1);
  EXPECT_NEAR(toe.y(), 0.0, 1e-12);
  EXPECT_NEAR(p[demo::LeftFoot].y(), demo_ankle_height({}), 1e-12);
  const double height = rest_height(s);
  EXPECT_GT(height, 1.6);
  EXPECT_LT(height, 1.85);
}

TEST(Demo, PerformersShareJointNamesButNotProportions) {
  const auto pair = generate_demo_pair();
  const Skeleton& a = pair[0].motion.skeleton;
  const Skeleton& b = pair[1].motion.skeleton;
  EXPECT_EQ(a.names, b.names);
  EXPECT_EQ(a.parents, b.parents);
  EXPECT_NE(a.offsets, b.offsets);
  const double taller = rest_height(b) / rest_height(a);
  EXPECT_GE(taller, 1.08);
  EXPECT_LE(taller, 1.12);
  EXPECT_GT(arm_length(b) / arm_length(a), taller + 0.03);  // longer arms, not only taller
}

TEST(Demo, TruthStopFramesAreIncreasingAndMatchTheKeyTimes) {
  for (const DemoPerformer& p : generate_demo_pair()) {
    const DemoTruth& t = p.truth;
    const int last = p.motion.frame_count - 1;
    ASSERT_GE(t.key_times.size(), 10u);
    EXPECT_DOUBLE_EQ(t.key_times.front(), 0.0);
    EXPECT_NEAR(t.key_times.back(), p.motion.duration(), 1e-9);
    for (size_t k = 1; k < t.key_times.size(); ++k)
      EXPECT_GT(t.key_times[k] - t.key_times[k - 1], 0.4) << p.name << " key " << k;
    for (int part = 0; part < kBodyPartCount; ++part) {
      const auto& f = t.stop_frames[part];
      ASSERT_GE(f.size(), 6u) << p.name << " part " << part;
      EXPECT_EQ(f.front(), 0);
      EXPECT_EQ(f.back(), last);
      for (size_t i = 1; i < f.size(); ++i) EXPECT_GT(f[i], f[i - 1]);
    }
    for (int part : {kWaist, kChest, static_cast<int>(BodyPart::Head)}) {
      const auto& f = t.stop_frames[part];
      ASSERT_EQ(f.size(), t.key_times.size());
      for (size_t k = 1; k + 1 < f.size(); ++k)
        EXPECT_EQ(f[k], static_cast<int>(std::lround(t.key_times[k] * p.motion.fps())));
    }
    // The hands stop at every key, a few frames after the body; the feet lead.
    const auto& hand = t.stop_frames[kLeftHand];
    const auto& waist = t.stop_frames[kWaist];
    ASSERT_EQ(hand.size(), waist.size());
    double hand_lag = 0.0, foot_lag = 0.0;
    int foot_count = 0;
    for (size_t k = 1; k + 1 < hand.size(); ++k) {
      hand_lag += hand[k] - waist[k];
      EXPECT_LE(std::abs(hand[k] - waist[k]), 6);
    }
    for (int f : t.stop_frames[static_cast<int>(BodyPart::LeftFoot)]) {
      if (f == 0 || f == last) continue;
      const auto near = std::min_element(waist.begin(), waist.end(), [f](int x, int y) {
        return std::abs(x - f) < std::abs(y - f);
      });
      foot_lag += f - *near;
      ++foot_count;
    }
    EXPECT_GT(hand_lag / static_cast<double>(hand.size() - 2), 0.5);
    EXPECT_LT(foot_lag / std::max(1, foot_count), -2.0);
  }
}

// The left hand's speed in the body frame rises to one peak between consecutive stops and nearly
// vanishes at the stops themselves (noise-free motion).
void expect_bell_shaped_left_hand(const DemoPerformer& p) {
  const std::vector<double> v =
      speed_of(body_frame_track(p.motion, demo::LeftHand), p.motion.fps());
  const auto& stops = p.truth.stop_frames[kLeftHand];
  int single_peak = 0;
  const int segments = static_cast<int>(stops.size()) - 1;
  for (int i = 0; i < segments; ++i) {
    const int a = stops[i], b = stops[i + 1];
    // The movement itself (a hold before the first movement shifts its middle).
    int first = a;
    while (first < b && v[first] < 0.05) ++first;
    const int mid = (first + b) / 2;
    const double at_mid = v[mid];
    const double at_stops = std::max(v[a], v[b]);
    const double top = *std::max_element(v.begin() + a, v.begin() + b + 1);
    EXPECT_GT(at_mid, 0.6) << p.name << " segment " << i;
    EXPECT_GT(at_mid, 20.0 * at_stops) << p.name << " segment " << i;
    EXPECT_GT(at_mid, 0.5 * top) << p.name << " segment " << i;
    EXPECT_LT(at_stops, 0.05) << p.name << " segment " << i;  // nearly held at the keys
    if (prominent_peaks(v, a, b, 0.1) == 1) ++single_peak;
  }
  EXPECT_GE(single_peak, (segments * 8 + 9) / 10) << p.name;
}

// Feet never sink more than 3 cm into the floor nor all float above it, and one foot always
// (nearly) stands still: no sliding, no flying (noise-free motion for the second part).
void expect_feet_on_floor(const DemoPerformer& p, bool check_support) {
  const Motion& m = p.motion;
  double lowest_ever = 1.0, highest_lowest = -1.0, fastest_support = 0.0;
  std::vector<Vec3> prev;
  for (int f = 0; f < m.frame_count; ++f) {
    const auto w = world_positions(m, f);
    const auto e = end_site_positions(m, f);
    const double lowest =
        std::min({w[demo::LeftFoot].y(), w[demo::RightFoot].y(), w[demo::LeftToeBase].y(),
                  w[demo::RightToeBase].y(), e[demo::LeftToeBase].y(), e[demo::RightToeBase].y()});
    lowest_ever = std::min(lowest_ever, lowest);
    highest_lowest = std::max(highest_lowest, lowest);
    if (f > 0) {
      const double still = std::min((w[demo::LeftFoot] - prev[demo::LeftFoot]).norm(),
                                    (w[demo::RightFoot] - prev[demo::RightFoot]).norm());
      fastest_support = std::max(fastest_support, still * m.fps());
    }
    prev = w;
  }
  EXPECT_GT(lowest_ever, -0.03) << p.name;
  EXPECT_LT(highest_lowest, 0.03) << p.name;
  if (check_support) {
    EXPECT_LT(fastest_support, 0.05) << p.name;  // metres per second
  }
}

TEST(Demo, LeftHandSpeedIsBellShapedBetweenClearStops) {
  for (const DemoPerformer& p : generate_demo_pair(noise_free())) expect_bell_shaped_left_hand(p);
}

TEST(Demo, LeftHandMovesInEveryTransition) {
  for (const DemoPerformer& p : generate_demo_pair(noise_free())) {
    const auto track = body_frame_track(p.motion, demo::LeftHand);
    const auto& stops = p.truth.stop_frames[kLeftHand];
    for (size_t i = 0; i + 1 < stops.size(); ++i) {
      double path = 0.0;
      for (int f = stops[i] + 1; f <= stops[i + 1]; ++f) path += (track[f] - track[f - 1]).norm();
      EXPECT_GT(path, 0.2) << p.name << " segment " << i;
    }
  }
}

TEST(Demo, StopTimesDifferNonUniformly) {
  const auto pair = generate_demo_pair();
  const auto& fa = pair[0].truth.stop_frames[kWaist];
  const auto& fb = pair[1].truth.stop_frames[kWaist];
  ASSERT_EQ(fa.size(), fb.size());
  const double ratio = pair[1].motion.duration() / pair[0].motion.duration();
  EXPECT_GT(ratio, 1.01);
  EXPECT_LT(ratio, 1.08);
  // Least-squares line fb = s * fa + c: a constant shift or a constant scale would fit exactly.
  const double n = static_cast<double>(fa.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = 0; k < fa.size(); ++k) {
    sx += fa[k];
    sy += fb[k];
    sxx += static_cast<double>(fa[k]) * fa[k];
    sxy += static_cast<double>(fa[k]) * fb[k];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double offset = (sy - slope * sx) / n;
  double residual_sq = 0.0, largest = 0.0;
  for (size_t k = 0; k < fa.size(); ++k) {
    const double r = fb[k] - (slope * fa[k] + offset);
    residual_sq += r * r;
    largest = std::max(largest, std::abs(r));
  }
  EXPECT_GT(std::sqrt(residual_sq / n), 4.0);  // frames
  EXPECT_GT(largest, 8.0);
  // The per-key differences in time vary in sign of their change (a warp, not a drift).
  int ups = 0, downs = 0;
  for (size_t k = 1; k < fa.size(); ++k) {
    const int change = (fb[k] - fa[k]) - (fb[k - 1] - fa[k - 1]);
    ups += change > 0;
    downs += change < 0;
  }
  EXPECT_GT(ups, 0);
  EXPECT_GT(downs, 0);
}

TEST(Demo, StopPosesDiffer) {
  const auto pair = generate_demo_pair(noise_free());
  const Motion& a = pair[0].motion;
  const Motion& b = pair[1].motion;
  const int left = kLeftHand, right = static_cast<int>(BodyPart::RightHand);
  const auto key_count = pair[0].truth.stop_frames[left].size();
  ASSERT_EQ(key_count, pair[1].truth.stop_frames[left].size());
  // Each arm joint compared at its own hand's stop frames (the arms rest there).
  const std::pair<int, int> joints[] = {{demo::LeftArm, left},       {demo::LeftForeArm, left},
                                        {demo::LeftHand, left},      {demo::RightArm, right},
                                        {demo::RightForeArm, right}, {demo::RightHand, right}};
  for (size_t k = 0; k < key_count; ++k) {
    int differing = 0;
    for (const auto& [j, part] : joints) {
      const int fa = pair[0].truth.stop_frames[part][k], fb = pair[1].truth.stop_frames[part][k];
      const double deg = rad_to_deg(quat_angle_between(a.rotation(fa, j), b.rotation(fb, j)));
      EXPECT_LT(deg, 16.0) << "key " << k << " joint " << a.skeleton.names[j];
      differing += deg >= 4.5;
    }
    EXPECT_GE(differing, 2) << "key " << k;
    // The shoulders (clavicles) differ a little everywhere: B carries them higher.
    const int fa = pair[0].truth.stop_frames[left][k], fb = pair[1].truth.stop_frames[left][k];
    EXPECT_GT(rad_to_deg(quat_angle_between(a.rotation(fa, demo::LeftShoulder),
                                            b.rotation(fb, demo::LeftShoulder))),
              3.0);
  }
}

TEST(Demo, StyleDiffersInsideSegments) {
  // B twists the upper arm as it rises: mid-movement the upper arm's twist relative to the
  // plain slerp between the stop poses is large for B and small for A.
  const auto pair = generate_demo_pair(noise_free());
  double largest[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    const Motion& m = pair[i].motion;
    const auto& stops = pair[i].truth.stop_frames[kLeftHand];
    for (size_t k = 0; k + 1 < stops.size(); ++k) {
      const int a = stops[k], b = stops[k + 1], mid = (a + b) / 2;
      const Quat q0 = m.rotation(a, demo::LeftArm), q1 = m.rotation(b, demo::LeftArm);
      const Quat qm = m.rotation(mid, demo::LeftArm);
      double best = kPi;  // distance of the mid pose from the slerp path between the stops
      for (int s = 0; s <= 100; ++s)
        best = std::min(best, quat_angle_between(qm, quat_slerp_shortest(q0, q1, s / 100.0)));
      largest[i] = std::max(largest[i], rad_to_deg(best));
    }
  }
  EXPECT_LT(largest[0], 3.0);
  EXPECT_GT(largest[1], 15.0);
}

TEST(Demo, NoiseHasTheRequestedMagnitudeAndIsSmoothish) {
  const auto clean = generate_demo_pair(noise_free());
  for (double mm : {2.0, 5.0}) {
    DemoOptions o;
    o.noise_mm = mm;
    const auto noisy = generate_demo_pair(o);
    for (int i = 0; i < 2; ++i) {
      const double rms = rms_joint_distance(clean[i].motion, noisy[i].motion) * 1000.0;
      EXPECT_NEAR(rms, mm, 0.15 * mm) << noisy[i].name;
      EXPECT_EQ(clean[i].truth.stop_frames, noisy[i].truth.stop_frames);
    }
  }
  // Smooth-ish: the frame-to-frame change of the displacement is well below its size.
  const auto noisy = generate_demo_pair();
  double disp_sq = 0.0, change_sq = 0.0;
  Vec3 previous = Vec3::Zero();
  for (int f = 0; f < clean[0].motion.frame_count; ++f) {
    const Vec3 d = world_positions(noisy[0].motion, f)[demo::LeftHand] -
                   world_positions(clean[0].motion, f)[demo::LeftHand];
    disp_sq += d.squaredNorm();
    if (f > 0) change_sq += (d - previous).squaredNorm();
    previous = d;
  }
  EXPECT_LT(std::sqrt(change_sq), 0.5 * std::sqrt(disp_sq));
  EXPECT_GT(std::sqrt(change_sq), 0.05 * std::sqrt(disp_sq));
}

TEST(Demo, FeetStayOnTheFloorAndOneFootSupports) {
  for (const DemoPerformer& p : generate_demo_pair()) expect_feet_on_floor(p, false);
  for (const DemoPerformer& p : generate_demo_pair(noise_free())) expect_feet_on_floor(p, true);
}

TEST(Demo, OtherSeedsKeepTheProperties) {
  for (std::uint64_t seed : {1ull, 2ull, 77ull, 0xFFFFFFFFFFFFFFFFull}) {
    DemoOptions o = noise_free();
    o.seed = seed;
    for (const DemoPerformer& p : generate_demo_pair(o)) {
      SCOPED_TRACE(seed);
      EXPECT_EQ(problem_of(validate_motion(p.motion)), "");
      for (const auto& frames : p.truth.stop_frames)
        for (size_t i = 1; i < frames.size(); ++i) EXPECT_GT(frames[i] - frames[i - 1], 30);
      expect_bell_shaped_left_hand(p);
      expect_feet_on_floor(p, true);
    }
  }
}

TEST(Demo, StartPlacesDifferAndTheDancersTravelAndTurn) {
  const auto pair = generate_demo_pair(noise_free());
  const Vec3 a0 = pair[0].motion.root_positions[0];
  const Vec3 b0 = pair[1].motion.root_positions[0];
  EXPECT_GT(Vec3(a0.x() - b0.x(), 0.0, a0.z() - b0.z()).norm(), 1.0);
  const double facing =
      rad_to_deg(std::abs(heading(pair[0].motion, 0) - heading(pair[1].motion, 0)));
  EXPECT_GT(facing, 20.0);
  EXPECT_LT(facing, 40.0);
  for (const DemoPerformer& p : pair) {
    const Motion& m = p.motion;
    double travel = 0.0, turned = 0.0, low = 10.0, high = 0.0;
    for (int f = 1; f < m.frame_count; ++f) {
      const Vec3 d = m.root_positions[f] - m.root_positions[f - 1];
      travel += std::hypot(d.x(), d.z());
      double dh = heading(m, f) - heading(m, f - 1);
      dh = std::remainder(dh, 2.0 * kPi);
      turned += dh;
      low = std::min(low, m.root_positions[f].y());
      high = std::max(high, m.root_positions[f].y());
    }
    EXPECT_GT(travel, 1.5) << p.name;
    EXPECT_GT(rad_to_deg(turned), 330.0) << p.name;  // a full turn to the left, in two halves
    EXPECT_GT(high - low, 0.06) << p.name;           // knees bend and stretch
  }
}

}  // namespace
}  // namespace kosei
