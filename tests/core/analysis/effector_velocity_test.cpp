#include "core/analysis/effector_velocity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/base/quantile.h"
#include "core/demo/demo.h"
#include "core/demo/skeleton.h"
#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

const std::vector<Channel> kRot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
const std::vector<Channel> kAll = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
constexpr BodyPart kFour[] = {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot,
                              BodyPart::RightFoot};

const std::array<DemoPerformer, 2>& demo_pair() {
  static const std::array<DemoPerformer, 2> pair = generate_demo_pair();
  return pair;
}

// A rig whose hand moves on a known path c(t) relative to a yawing, translating hips:
// Hips (root) > LeftUpLeg > LeftFoot, RightUpLeg > RightFoot, and Hips > Spine > LeftHand, where
// Spine sits on the hips (zero offset) and counter-rotates any pelvis tilt, and the hand's
// translation (relative to Spine) is c(t).
constexpr double kFps = 120.0;
constexpr double kOmega = 2.0 * kPi * 0.5;

struct Rig {
  Motion motion;
  BodyMap map;
};

Vec3 hand_path(double t) {
  return Vec3(0.3 * std::cos(kOmega * t), 0.2 + 0.1 * std::sin(kOmega * t),
              0.25 * std::sin(kOmega * t) + 0.1 * std::cos(2.0 * kOmega * t));
}
// The velocity the discrete pipeline should measure: each harmonic k omega of the path scaled by
// the response of Gaussian smoothing, exp(-(sigma k omega)^2 / 2), and of the central difference,
// sin(k omega dt) / (k omega dt).
Vec3 hand_path_velocity(double t, double sigma_s = 0.0) {
  const double dt = 1.0 / kFps;
  const auto gain = [&](double w) {
    return std::exp(-0.5 * sigma_s * sigma_s * w * w) * std::sin(w * dt) / (w * dt);
  };
  const double g1 = gain(kOmega), g2 = gain(2.0 * kOmega);
  return Vec3(
      -0.3 * kOmega * std::sin(kOmega * t) * g1, 0.1 * kOmega * std::cos(kOmega * t) * g1,
      0.25 * kOmega * std::cos(kOmega * t) * g1 - 0.2 * kOmega * std::sin(2.0 * kOmega * t) * g2);
}

Rig make_rig(bool tilt, int frames = 480) {
  Skeleton s;
  const int hips = s.add_joint("Hips", -1, Vec3(0, 1, 0), kAll);
  const int lup = s.add_joint("LeftUpLeg", hips, Vec3(0.1, -0.1, 0), kRot);
  const int lfoot = s.add_joint("LeftFoot", lup, Vec3(0, -0.85, 0), kRot);
  const int rup = s.add_joint("RightUpLeg", hips, Vec3(-0.1, -0.1, 0), kRot);
  const int rfoot = s.add_joint("RightFoot", rup, Vec3(0, -0.85, 0), kRot);
  const int spine = s.add_joint("Spine", hips, Vec3::Zero(), kRot);
  const int hand = s.add_joint("LeftHand", spine, Vec3(0.3, 0.2, 0.1), kAll);
  Rig rig;
  rig.motion.skeleton = s;
  rig.motion.frame_time = 1.0 / kFps;
  rig.motion.resize(frames, true);
  for (int f = 0; f < frames; ++f) {
    const double t = f / kFps;
    const double heading = 1.5 * t + 0.3 * std::sin(2.0 * t);
    const Quat pelvis_tilt = tilt ? Quat(quat_axis_angle(Axis::Z, 0.3 * std::sin(3.0 * t)) *
                                         quat_axis_angle(Axis::X, 0.25 * std::cos(2.0 * t)))
                                  : Quat::Identity();
    rig.motion.root_positions[f] = Vec3(0.5 * t, 1.0 + 0.05 * std::sin(4.0 * t), -0.3 * t);
    rig.motion.rotation(f, hips) = quat_axis_angle(Axis::Y, heading) * pelvis_tilt;
    rig.motion.rotation(f, spine) = pelvis_tilt.conjugate();
    rig.motion.translations[static_cast<size_t>(f) * s.joint_count() + hand] = hand_path(t);
  }
  EXPECT_EQ(problem_of(validate_motion(rig.motion)), "");
  rig.map.joints[static_cast<int>(BodyPart::Waist)] = hips;
  rig.map.joints[static_cast<int>(BodyPart::LeftHand)] = hand;
  rig.map.joints[static_cast<int>(BodyPart::LeftFoot)] = lfoot;
  rig.map.joints[static_cast<int>(BodyPart::RightFoot)] = rfoot;
  rig.map.chains[static_cast<int>(BodyPart::LeftHand)] = {spine, hand};
  rig.map.chains[static_cast<int>(BodyPart::LeftFoot)] = {lup, lfoot};
  rig.map.chains[static_cast<int>(BodyPart::RightFoot)] = {rup, rfoot};
  return rig;
}

// Rotates the demo's left arm away in the first four frames so that the hand arrives at its
// frame-4 position in jumps of about 18 cm per frame (the salsa files' start-up transient).
Motion with_startup_jump(const Motion& m) {
  Motion out = m;
  for (int f = 0; f < 4; ++f)
    out.rotation(f, demo::LeftArm) =
        m.rotation(4, demo::LeftArm) * quat_axis_angle(Axis::Z, deg_to_rad(17.0) * (4 - f));
  return out;
}

TEST(EffectorVelocity, RefusesInvalidInput) {
  const Rig rig = make_rig(false, 10);
  const BodyPart left[] = {BodyPart::LeftHand};
  EXPECT_TRUE(validate_effectors(rig.motion, rig.map, left, {}).ok());
  const BodyPart right[] = {BodyPart::RightHand};
  Status s = validate_effectors(rig.motion, rig.map, right, {});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "the body map has no joint for 'right_hand'");
  EXPECT_FALSE(validate_effectors(rig.motion, rig.map, {}, {}).ok());
  EXPECT_FALSE(validate_effectors(rig.motion, rig.map, left, {-1.0, 95.0, 4.0}).ok());
  EXPECT_FALSE(validate_effectors(rig.motion, rig.map, left, {0.01, 0.0, 4.0}).ok());
  EXPECT_FALSE(validate_effectors(rig.motion, rig.map, left, {0.01, 101.0, 4.0}).ok());
  EXPECT_FALSE(validate_effectors(rig.motion, rig.map, left, {0.01, 95.0, 0.5}).ok());
  BodyMap no_legs = rig.map;
  no_legs.chains[static_cast<int>(BodyPart::RightFoot)].clear();
  s = validate_effectors(rig.motion, no_legs, left, {});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("hips"), std::string::npos);
  EXPECT_EQ(effector_features(rig.motion, rig.map, right, {}).size(), 0u);
}

TEST(EffectorVelocity, KnownPathRelativeToATurningWalkingHips) {
  const Rig rig = make_rig(false);
  const int hand = rig.map.joint(BodyPart::LeftHand);
  const std::vector<Vec3> p = body_frame_positions(rig.motion, rig.map, hand);
  ASSERT_EQ(p.size(), static_cast<size_t>(rig.motion.frame_count));
  for (int f = 0; f < rig.motion.frame_count; ++f)
    ASSERT_LT((p[f] - hand_path(f / kFps)).norm(), 1e-12) << f;

  // Without smoothing: the exact response of central differences.
  const std::vector<Vec3> raw = differentiate_positions(p, rig.motion.frame_time, 0.0);
  // With the default smoothing (1/60 s): the Gaussian's response on top.
  const EffectorTrack track = effector_track(rig.motion, rig.map, hand);
  double worst_raw = 0.0, worst_smooth = 0.0, peak = 0.0, attenuation = 0.0;
  for (int f = 20; f < rig.motion.frame_count - 20; ++f) {
    const double t = f / kFps;
    const Vec3 truth = hand_path_velocity(t);
    peak = std::max(peak, truth.norm());
    worst_raw = std::max(worst_raw, (raw[f] - truth).norm());
    worst_smooth =
        std::max(worst_smooth, (track.velocities[f] - hand_path_velocity(t, 1.0 / 60.0)).norm());
    attenuation = std::max(attenuation, (hand_path_velocity(t, 1.0 / 60.0) - truth).norm());
  }
  EXPECT_LT(worst_raw, 1e-9 * peak);
  EXPECT_LT(worst_smooth, 2e-4 * peak);
  EXPECT_GT(attenuation, 10.0 * worst_smooth);  // the smoothing is really there and accounted for
  // Analytic derivative vs measured: under 0.1% of the speed without smoothing.
  for (int f = 20; f < rig.motion.frame_count - 20; f += 7) {
    const double t = f / kFps;
    const Vec3 exact(
        -0.3 * kOmega * std::sin(kOmega * t), 0.1 * kOmega * std::cos(kOmega * t),
        0.25 * kOmega * std::cos(kOmega * t) - 0.2 * kOmega * std::sin(2.0 * kOmega * t));
    ASSERT_LT((raw[f] - exact).norm(), 1e-3 * peak);
  }
  EXPECT_GT(peak, 0.5);  // m/s, while the hips themselves walk at 0.58 m/s and turn
}

TEST(EffectorVelocity, PelvisRollAndPitchDoNotChangeTheResult) {
  const Rig upright = make_rig(false), tilted = make_rig(true);
  const int hand = upright.map.joint(BodyPart::LeftHand);
  // The hips really tilt: the left hip joint moves vertically by centimetres.
  const int lup = upright.motion.skeleton.find("LeftUpLeg");
  double hip_moves = 0.0;
  for (int f = 0; f < upright.motion.frame_count; ++f)
    hip_moves = std::max(hip_moves, std::abs(world_positions(tilted.motion, f)[lup].y() -
                                             world_positions(upright.motion, f)[lup].y()));
  EXPECT_GT(hip_moves, 0.02);
  const std::vector<Vec3> a = body_frame_positions(upright.motion, upright.map, hand);
  const std::vector<Vec3> b = body_frame_positions(tilted.motion, tilted.map, hand);
  for (size_t f = 0; f < a.size(); ++f) ASSERT_LT((a[f] - b[f]).norm(), 1e-12) << f;
  const BodyPart left[] = {BodyPart::LeftHand};
  const std::vector<double> fa = effector_features(upright.motion, upright.map, left);
  const std::vector<double> fb = effector_features(tilted.motion, tilted.map, left);
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t i = 0; i < fa.size(); ++i) ASSERT_NEAR(fa[i], fb[i], 1e-9);
}

TEST(EffectorVelocity, FeatureLayoutAndNormalisation) {
  const Motion& m = demo_pair()[0].motion;
  const BodyMap map = find_body_map(m.skeleton);
  const EffectorVelocities v = effector_velocities(m, map, kFour);
  ASSERT_EQ(v.frames, m.frame_count);
  ASSERT_EQ(v.effectors, 4);
  ASSERT_EQ(v.features.size(), static_cast<size_t>(m.frame_count) * 12);
  ASSERT_EQ(v.speed.size(), static_cast<size_t>(m.frame_count));
  EXPECT_NEAR(quantile(v.speed, 0.95), 1.0, 1e-12);
  // Row f, effector e: the raw velocity over the scale (unclamped frames).
  for (int f = 0; f < m.frame_count; f += 11) {
    if (v.speed[f] >= 4.0) continue;
    double sum = 0.0;
    for (int e = 0; e < 4; ++e) {
      const Vec3 expected = v.velocities[static_cast<size_t>(f) * 4 + e] / v.scale;
      const double* row = &v.features[(static_cast<size_t>(f) * 4 + e) * 3];
      ASSERT_NEAR((Vec3(row[0], row[1], row[2]) - expected).norm(), 0.0, 1e-12);
      sum += expected.norm();
    }
    ASSERT_NEAR(v.speed[f], sum, 1e-12);
  }
  // The left hand's own track is column block 0.
  const EffectorTrack left = effector_track(m, map, map.joint(BodyPart::LeftHand));
  for (int f = 0; f < m.frame_count; f += 50)
    ASSERT_LT((left.velocities[f] - v.velocities[static_cast<size_t>(f) * 4]).norm(), 1e-12);
  EXPECT_EQ(effector_features(m, map, kFour), v.features);
  EXPECT_EQ(normalised_effector_speed(m, map, kFour), v.speed);
}

TEST(EffectorVelocity, StartupJumpBarelyMovesTheNormalisation) {
  const Motion& m = demo_pair()[0].motion;
  const Motion jumpy = with_startup_jump(m);
  const BodyMap map = find_body_map(m.skeleton);
  const int hand = map.joint(BodyPart::LeftHand);
  for (int f = 0; f < 4; ++f) {
    const double jump =
        (world_positions(jumpy, f + 1)[hand] - world_positions(jumpy, f)[hand]).norm();
    EXPECT_GT(jump, 0.15) << f;
    EXPECT_LT(jump, 0.25) << f;
  }
  // The normalisation on its own: without the glitch repair, which removes the jump (below).
  VelocityOptions no_repair;
  no_repair.glitch_factor = 0.0;
  const EffectorVelocities clean = effector_velocities(m, map, kFour, no_repair);
  const EffectorVelocities glitched = effector_velocities(jumpy, map, kFour, no_repair);
  EXPECT_NEAR(glitched.scale / clean.scale, 1.0, 0.03);
  // The maximum would have been moved by the jump.
  const auto max_of = [](const EffectorVelocities& v) {
    double best = 0.0;
    for (int f = 0; f < v.frames; ++f) {
      double sum = 0.0;
      for (int e = 0; e < v.effectors; ++e)
        sum += v.velocities[static_cast<size_t>(f) * v.effectors + e].norm();
      best = std::max(best, sum);
    }
    return best;
  };
  EXPECT_GT(max_of(glitched) / max_of(clean), 1.25);
  // The repair finds the jump (the left hand's frames 0-4, a jump from rest of 29 times the
  // body's typical step) and nothing else: the maximum is the clean one's again.
  const EffectorVelocities repaired = effector_velocities(jumpy, map, kFour);
  EXPECT_EQ(repaired.repaired, (std::vector<FrameInterval>{{0, 4}}));
  EXPECT_NEAR(max_of(repaired) / max_of(clean), 1.0, 0.01);
}

TEST(EffectorVelocity, OutliersAreClampedKeepingTheirDirection) {
  Rig rig = make_rig(false);
  const int hand = rig.map.joint(BodyPart::LeftHand), joints = rig.motion.joint_count();
  for (int f = 200; f < 203; ++f)  // a 2 m glitch lasting three frames
    rig.motion.translations[static_cast<size_t>(f) * joints + hand] += Vec3(2.0, 0.0, 0.0);
  const BodyPart left[] = {BodyPart::LeftHand};
  // The repair removes this glitch: the jumps away (frames 199-200) and back (202-203); frame
  // 201 keeps its captured velocity. The clamp is for what the repair leaves.
  EXPECT_EQ(effector_velocities(rig.motion, rig.map, left).repaired,
            (std::vector<FrameInterval>{{199, 200}, {202, 203}}));
  VelocityOptions options;
  options.glitch_factor = 0.0;
  const EffectorVelocities v = effector_velocities(rig.motion, rig.map, left, options);
  EXPECT_GT(v.clamped_frames, 0);
  EXPECT_LT(v.clamped_frames, 20);
  EXPECT_NEAR(quantile(v.speed, 0.95), 1.0, 1e-12);
  for (int f = 0; f < v.frames; ++f) {
    ASSERT_LE(v.speed[f], options.outlier_factor + 1e-12);
    const Vec3 feature(v.features[3 * f], v.features[3 * f + 1], v.features[3 * f + 2]);
    ASSERT_NEAR(feature.norm(), v.speed[f], 1e-12);
    if (v.velocities[f].norm() > 0.0) {
      ASSERT_LT((feature.normalized() - v.velocities[f].normalized()).norm(), 1e-12);
    }
  }
  EXPECT_NEAR(*std::max_element(v.speed.begin(), v.speed.end()), options.outlier_factor, 1e-12);
}

TEST(EffectorVelocity, RepairGlitchesInterpolatesSpikesAndHoldsStartupRuns) {
  std::vector<Vec3> track;
  for (int f = 0; f < 1000; ++f) track.emplace_back(0.01 * f, 0.5 * std::sin(0.05 * f), 0.0);
  const std::vector<Vec3> clean = track;
  const double scale = glitch_scale(std::vector<std::vector<Vec3>>{clean});
  track[40].y() += 0.3;                                 // an isolated spike
  for (int f = 0; f < 4; ++f) track[f].x() += 0.2 * f;  // start-up jumps, back at frame 4
  const std::vector<FrameInterval> repaired = repair_glitches(track, scale, 6.0);
  ASSERT_EQ(repaired, (std::vector<FrameInterval>{{0, 4}, {39, 41}}));
  EXPECT_EQ(interval_frame_count(repaired), 8);
  // The start-up run is held at its last frame; the spike's steps continue the trajectory's.
  for (int f = 0; f < 4; ++f) EXPECT_EQ(track[f], clean[4]) << f;
  for (int f = 40; f <= 41; ++f)
    EXPECT_NEAR(((track[f] - track[f - 1]) - (clean[f] - clean[f - 1])).norm(), 0.0, 1e-4) << f;
  // Elsewhere every step is the captured one (later positions moved by what the repair removed).
  for (int f = 5; f < 1000; ++f) {
    if (f >= 39 && f <= 41) continue;
    ASSERT_NEAR(((track[f] - track[f - 1]) - (clean[f] - clean[f - 1])).norm(), 0.0, 1e-12) << f;
  }
  EXPECT_LT((track[999] - clean[999]).norm(), 1e-4);  // the spike came back: nothing removed
  // A clean track is left alone, bit for bit.
  std::vector<Vec3> again = clean;
  EXPECT_TRUE(repair_glitches(again, scale, 6.0).empty());
  EXPECT_EQ(again, clean);
  // Factor 0 or no scale: no repair.
  std::vector<Vec3> off = track;
  off[500].y() += 0.3;
  EXPECT_TRUE(find_glitches(off, scale, 0.0).empty());
  EXPECT_TRUE(find_glitches(off, 0.0, 6.0).empty());
}

TEST(EffectorVelocity, SalsaStartupTransientsAreRepairedNotNormalisedBy) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  Result<Motion> m = load_bvh(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  const BodyMap map = find_body_map(m->skeleton);
  const EffectorVelocities v = effector_velocities(*m, map, kFour);
  // Without the first 10 frames (the transient) the scale is nearly the same.
  Motion trimmed = *m;
  const int skip = 10, joints = m->joint_count();
  trimmed.frame_count -= skip;
  trimmed.root_positions.erase(trimmed.root_positions.begin(),
                               trimmed.root_positions.begin() + skip);
  trimmed.rotations.erase(trimmed.rotations.begin(), trimmed.rotations.begin() + skip * joints);
  ASSERT_EQ(problem_of(validate_motion(trimmed)), "");
  const EffectorVelocities t = effector_velocities(trimmed, map, kFour);
  EXPECT_NEAR(v.scale / t.scale, 1.0, 0.03);
  // The transient (hands jumping about 18 cm per frame) is repaired: the first frames lie in
  // the normal range instead of standing far above it.
  EXPECT_GT(v.repaired_frames, 0);
  EXPECT_LT(*std::max_element(v.speed.begin(), v.speed.begin() + 5), 1.5);
  VelocityOptions no_repair;
  no_repair.glitch_factor = 0.0;
  const EffectorVelocities raw = effector_velocities(*m, map, kFour, no_repair);
  EXPECT_GT(*std::max_element(raw.speed.begin(), raw.speed.begin() + 5), 2.0);
}

}  // namespace
}  // namespace kosei
