// Time base: frame-time normalisation, continuous-time sampling and resampling.
#include "core/model/timebase.h"

#include <gtest/gtest.h>

#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// Two joints: the root turns about Y at 90 deg/s and slides along X at 1 unit/s, the child turns
// about X at -45 deg/s. Constant angular velocity, so slerp and lerp reproduce it exactly.
Motion spinning(int frames, double frame_time, bool with_translations = false) {
  Motion m;
  m.skeleton.add_joint("root", -1, Vec3(0, 1, 0), {Channel::Yrotation});
  m.skeleton.add_joint("child", 0, Vec3(0, 2, 0), {Channel::Xrotation});
  m.frame_time = frame_time;
  m.resize(frames, with_translations);
  for (int f = 0; f < frames; ++f) {
    const double t = f * frame_time;
    m.rotation(f, 0) = quat_axis_angle(Axis::Y, deg_to_rad(90) * t);
    m.rotation(f, 1) = quat_axis_angle(Axis::X, deg_to_rad(-45) * t);
    m.root_positions[f] = Vec3(t, 1, 0);
    if (with_translations) m.translations[static_cast<size_t>(f) * 2 + 1] = Vec3(0, 2 + t, 0);
  }
  return m;
}

void expect_identical(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.frame_time, b.frame_time);
  ASSERT_EQ(a.rotations.size(), b.rotations.size());
  for (size_t i = 0; i < a.rotations.size(); ++i)
    ASSERT_EQ(a.rotations[i].coeffs(), b.rotations[i].coeffs()) << i;
  EXPECT_EQ(a.root_positions, b.root_positions);
  EXPECT_EQ(a.translations, b.translations);
  EXPECT_EQ(a.skeleton.names, b.skeleton.names);
}

TEST(Timebase, NormalisesTruncatedFrameTimes) {
  EXPECT_EQ(normalise_frame_time(0.008333), 1.0 / 120.0);
  EXPECT_EQ(normalise_frame_time(0.0083333), 1.0 / 120.0);
  EXPECT_EQ(normalise_frame_time(0.0333333), 1.0 / 30.0);
  EXPECT_EQ(normalise_frame_time(0.033333), 1.0 / 30.0);
  EXPECT_EQ(normalise_frame_time(0.016667), 1.0 / 60.0);
  EXPECT_EQ(normalise_frame_time(0.041667), 1.0 / 24.0);
  EXPECT_EQ(normalise_frame_time(0.01), 1.0 / 100.0);
  EXPECT_EQ(normalise_frame_time(1.0 / 120.0), 1.0 / 120.0);
  // Not within 0.05% of an integer rate: unchanged.
  EXPECT_EQ(normalise_frame_time(0.011), 0.011);      // 90.9 fps
  EXPECT_EQ(normalise_frame_time(0.00835), 0.00835);  // 119.76 fps, 0.2% off
  EXPECT_EQ(normalise_frame_time(2.5), 2.5);          // 0.4 fps
}

TEST(Timebase, ResamplingAtTheSameRateIsExactlyTheIdentity) {
  const Motion m = spinning(50, 1.0 / 120.0, true);
  expect_identical(resample(m, 120.0), m);
  const std::string path = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  KOSEI_REQUIRE_FILE(path);
  const auto walk = load_bvh(path);
  ASSERT_TRUE(walk.ok()) << walk.error().what();
  expect_identical(resample(*walk, walk->fps()), *walk);
  expect_identical(resample(*walk, 30.0), *walk);
}

TEST(Timebase, ResamplingReproducesConstantVelocityMotion) {
  const Motion m = spinning(121, 1.0 / 120.0, true);  // exactly one second
  const Motion out = resample(m, 50.0);
  ASSERT_EQ(out.frame_count, 51);
  EXPECT_EQ(out.frame_time, 1.0 / 50.0);
  EXPECT_EQ(problem_of(validate_motion(out)), "");
  const Motion expected = spinning(51, 1.0 / 50.0, true);
  for (int f = 0; f < out.frame_count; ++f) {
    for (int j = 0; j < 2; ++j)
      EXPECT_LT(quat_angle_between(out.rotation(f, j), expected.rotation(f, j)), 1e-7) << f;
    EXPECT_LT((out.root_positions[f] - expected.root_positions[f]).norm(), 1e-12) << f;
    EXPECT_LT((out.local_translation(f, 1) - expected.local_translation(f, 1)).norm(), 1e-12);
  }
}

TEST(Timebase, OutputEndsAtTheLastFrameWithinTheDuration) {
  EXPECT_EQ(resample(spinning(10, 1.0 / 120.0), 30.0).frame_count, 3);  // 0.075 s: 0, 1/30, 2/30
  EXPECT_EQ(resample(spinning(121, 1.0 / 120.0), 30.0).frame_count, 31);
  EXPECT_EQ(resample(spinning(31, 1.0 / 30.0), 120.0).frame_count, 121);
  EXPECT_EQ(resample(spinning(1, 1.0 / 30.0), 120.0).frame_count, 1);
  const Motion up = resample(spinning(31, 1.0 / 30.0), 120.0);
  EXPECT_LE(up.duration(), 1.0 + 1e-12);
}

// Largest and mean distance between the world joint positions of `a` and `b`, divided by `scale`,
// and the largest distance over the frames that are multiples of `kept_every`.
struct PositionError {
  double worst = 0.0;
  double mean = 0.0;
  double worst_kept = 0.0;
};
PositionError compare(const Motion& a, const Motion& b, double scale, int kept_every) {
  PositionError e;
  int count = 0;
  for (int f = 0; f < a.frame_count; ++f) {
    const auto pa = world_positions(a, f);
    const auto pb = world_positions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) {
      const double d = (pa[j] - pb[j]).norm() / scale;
      e.worst = std::max(e.worst, d);
      if (f % kept_every == 0) e.worst_kept = std::max(e.worst_kept, d);
      e.mean += d;
      ++count;
    }
  }
  e.mean /= std::max(count, 1);
  return e;
}

// A smooth 1 Hz swing of a three-bone chain, 2 s at 120 fps.
Motion swinging() {
  Motion m;
  m.skeleton.add_joint("root", -1, Vec3::Zero(), {Channel::Zrotation, Channel::Xrotation});
  m.skeleton.add_joint("a", 0, Vec3(0, 1, 0), {Channel::Xrotation});
  m.skeleton.add_joint("b", 1, Vec3(0, 1, 0), {Channel::Yrotation, Channel::Zrotation});
  m.skeleton.end_sites[2] = Vec3(0, 1, 0);
  m.frame_time = 1.0 / 120.0;
  m.resize(241, false);
  for (int f = 0; f < m.frame_count; ++f) {
    const double w = 2 * kPi * f * m.frame_time;
    m.rotation(f, 0) =
        quat_from_euler({Axis::Z, Axis::X, Axis::X}, {0.5 * std::sin(w), 0.3 * std::cos(w), 0}, 2);
    m.rotation(f, 1) = quat_axis_angle(Axis::X, 0.8 * std::sin(w + 1));
    m.rotation(f, 2) =
        quat_from_euler({Axis::Y, Axis::Z, Axis::X}, {std::sin(w), 0.4 * std::sin(2 * w), 0}, 2);
  }
  return m;
}

TEST(Timebase, DownToThirtyAndBackToOneTwentyIsCloseForSmoothMotion) {
  const Motion m = swinging();
  const Motion back = resample(resample(m, 30.0), 120.0);
  ASSERT_EQ(back.frame_count, m.frame_count);
  const PositionError e = compare(m, back, 3.0, 4);
  std::cout << "smooth 120->30->120: max error " << e.worst << " of the chain length\n";
  EXPECT_LT(e.worst_kept, 1e-12);
  // Linear interpolation over 1/30 s of a 1 Hz swing errs by about dt^2/8 * (2 pi)^2 ~ 0.6%.
  EXPECT_LT(e.worst, 0.01);
  EXPECT_GT(e.worst, 1e-5);  // the in-between frames really were interpolated
}

double height(const Motion& m) {
  return testing::vertical_extent(m);
}

// Real capture is jittery (the salsa hip turns up to 57 degrees in one 1/120 s frame), so single
// in-between frames can be far off; the frames kept at 30 fps must come back exactly and the
// average error must stay small.
TEST(Timebase, DownToThirtyAndBackToOneTwentyKeepsRealCaptureClose) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const auto m = load_bvh(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  const Motion down = resample(*m, 30.0);
  EXPECT_EQ(down.frame_count, 300);  // 1196 / 120 s = 299 / 30 s
  const Motion back = resample(down, 120.0);
  ASSERT_EQ(back.frame_count, m->frame_count);
  EXPECT_EQ(back.frame_time, m->frame_time);
  const PositionError e = compare(*m, back, height(*m), 4);
  std::cout << "salsa 120->30->120: max error " << e.worst << ", mean " << e.mean
            << " of the height\n";
  EXPECT_LT(e.worst_kept, 1e-9);
  EXPECT_LT(e.mean, 5e-3);
}

TEST(Timebase, SamplePoseInterpolatesAtFractionalTimesAndClamps) {
  const Motion m = spinning(10, 0.1, true);
  std::vector<Quat> pose;
  Vec3 root;
  std::vector<Vec3> translations;
  sample_pose(m, 0.25, pose, root, &translations);
  ASSERT_EQ(pose.size(), 2u);
  EXPECT_LT(quat_angle_between(pose[0], quat_axis_angle(Axis::Y, deg_to_rad(22.5))), 1e-7);
  EXPECT_LT(quat_angle_between(pose[1], quat_axis_angle(Axis::X, deg_to_rad(-11.25))), 1e-7);
  EXPECT_LT((root - Vec3(0.25, 1, 0)).norm(), 1e-12);
  ASSERT_EQ(translations.size(), 2u);
  EXPECT_LT((translations[1] - Vec3(0, 2.25, 0)).norm(), 1e-12);
  // On a frame: that frame, bit for bit.
  sample_pose(m, 0.3, pose, root, &translations);
  EXPECT_EQ(pose[0].coeffs(), m.rotation(3, 0).coeffs());
  EXPECT_EQ(root, m.root_positions[3]);
  // Outside the range: the first or last frame.
  sample_pose(m, -5.0, pose, root);
  EXPECT_EQ(pose[1].coeffs(), m.rotation(0, 1).coeffs());
  sample_pose(m, 99.0, pose, root);
  EXPECT_EQ(pose[1].coeffs(), m.rotation(9, 1).coeffs());
  EXPECT_EQ(root, m.root_positions[9]);
  // A motion without joint translations leaves `translations` empty.
  sample_pose(spinning(10, 0.1), 0.25, pose, root, &translations);
  EXPECT_TRUE(translations.empty());
}

TEST(Timebase, SamplePoseTakesTheShorterArc) {
  Motion m = spinning(2, 1.0);
  m.rotation(0, 0) = quat_axis_angle(Axis::Y, deg_to_rad(170));
  m.rotation(1, 0) = Quat(-quat_axis_angle(Axis::Y, deg_to_rad(-170)).coeffs());
  std::vector<Quat> pose;
  Vec3 root;
  sample_pose(m, 0.5, pose, root);
  // 170 -> 190 (= -170) passes through 180, not through 0.
  EXPECT_LT(quat_angle_between(pose[0], quat_axis_angle(Axis::Y, kPi)), 1e-7);
}

}  // namespace
}  // namespace kosei
