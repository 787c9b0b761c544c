#include "core/analysis/decomposition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/demo/demo.h"
#include "core/demo/skeleton.h"
#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

const std::vector<Channel>& kRot = testing::kRotationChannels;
const std::vector<Channel>& kAll = testing::kAllChannels;
const auto& demo_pair = testing::cached_demo_pair;

// The angle of the rotation between a and b, accurate for tiny angles (acos of the dot is not).
double rotation_error(const Quat& a, const Quat& b) {
  const Quat d = a.conjugate() * b;
  return 2.0 * std::asin(std::min(1.0, d.vec().norm()));
}

double heading_of_rotation(const Quat& q) {
  return split_heading(q, 0.0).heading;
}

struct Errors {
  double rotation = 0.0;     // radians
  double translation = 0.0;  // root positions and joint translations, file units
};

Errors compare(const Motion& a, const Motion& b) {
  Errors e;
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.rotations.size(), b.rotations.size());
  EXPECT_EQ(a.translations.size(), b.translations.size());
  for (size_t i = 0; i < std::min(a.rotations.size(), b.rotations.size()); ++i)
    e.rotation = std::max(e.rotation, rotation_error(a.rotations[i], b.rotations[i]));
  for (int f = 0; f < std::min(a.frame_count, b.frame_count); ++f)
    e.translation = std::max(e.translation, (a.root_positions[f] - b.root_positions[f]).norm());
  for (size_t i = 0; i < std::min(a.translations.size(), b.translations.size()); ++i)
    e.translation = std::max(e.translation, (a.translations[i] - b.translations[i]).norm());
  return e;
}

// Decomposes and recomposes; the round trip must reproduce the motion.
void expect_exact_round_trip(const Motion& m, const BodyMap& map, const JointBoundaries& b,
                             const std::string& label) {
  Result<Decomposition> d = decompose(m, map, b);
  ASSERT_TRUE(d.ok()) << label << ": " << d.error().what();
  ASSERT_EQ(problem_of(validate_decomposition(*d)), "") << label;
  const Motion back = recompose(m, *d);
  ASSERT_EQ(problem_of(validate_motion(back)), "") << label;
  const Errors e = compare(m, back);
  EXPECT_LE(e.rotation, 1e-10) << label;  // required: 1e-5 rad
  EXPECT_LE(e.translation, 1e-9) << label;
}

// Per-part lists with different spacings and phases, all valid for `frames` frames.
std::array<std::vector<int>, kBodyPartCount> staggered_part_lists(int frames) {
  std::array<std::vector<int>, kBodyPartCount> parts;
  const int spacing[kBodyPartCount] = {60, 0, 0, 37, 23, 45, 51};
  const int phase[kBodyPartCount] = {0, 0, 0, 11, 5, 30, 2};
  for (int p = 0; p < kBodyPartCount; ++p) {
    if (spacing[p] == 0) continue;
    parts[p].push_back(0);
    for (int f = phase[p] > 0 ? phase[p] : spacing[p]; f < frames - 1; f += spacing[p])
      parts[p].push_back(f);
    parts[p].push_back(frames - 1);
  }
  return parts;
}

void expect_round_trips(const Motion& m, const std::string& label) {
  const BodyMap map = find_body_map(m.skeleton);
  const int frames = m.frame_count, joints = m.joint_count();
  expect_exact_round_trip(m, map, shared_boundaries(uniform_boundaries(frames, 60), joints),
                          label + " every 60 frames");
  expect_exact_round_trip(m, map, shared_boundaries(uniform_boundaries(frames, 1), joints),
                          label + " one-frame segments");
  expect_exact_round_trip(m, map, shared_boundaries(uniform_boundaries(frames, 2), joints),
                          label + " two-frame segments");
  const JointBoundaries parts = part_boundaries(m.skeleton, map, staggered_part_lists(frames));
  EXPECT_EQ(parts.lists.size(), 5u) << label;
  expect_exact_round_trip(m, map, parts, label + " per-part lists");
}

// Hips (root) > Spine > Arm, plus legs so that a body map exists.
Skeleton small_rig() {
  Skeleton s;
  const int hips = s.add_joint("Hips", -1, Vec3(0, 1, 0), kAll);
  const int spine = s.add_joint("Spine", hips, Vec3(0, 0.2, 0), kRot);
  s.add_joint("LeftArm", spine, Vec3(0.2, 0.2, 0), kRot);
  EXPECT_EQ(problem_of(validate_skeleton(s)), "");
  return s;
}

BodyMap rig_map() {
  BodyMap map;
  map.joints[static_cast<int>(BodyPart::Waist)] = 0;
  return map;
}

TEST(Decomposition, SegmentFormulas) {
  const Quat q0 = quat_axis_angle(Axis::X, 0.3), q1 = quat_axis_angle(Axis::Z, -1.1) * q0;
  EXPECT_LT(rotation_error(basic_rotation(q0, q1, 0.0), q0), 1e-15);
  EXPECT_LT(rotation_error(basic_rotation(q0, q1, 1.0), q1), 1e-14);
  EXPECT_NEAR(rotation_error(q0, basic_rotation(q0, q1, 0.25)), 0.25 * 1.1, 1e-12);
  EXPECT_NEAR(segment_parameter(15, 10, 30), 0.25, 1e-15);
  EXPECT_EQ(basic_translation(Vec3(0, 0, 0), Vec3(4, 8, -4), 0.25), Vec3(1, 2, -1));

  // Heading and tilt: q = yaw(h) * tilt with a horizontal tilt axis, h picked near the hint.
  const Quat tilt(Eigen::AngleAxisd(0.45, Vec3(0.6, 0.0, -0.8)));
  const Quat q = quat_axis_angle(Axis::Y, 2.5) * tilt;
  const HeadingTilt split = split_heading(q, 0.0);
  EXPECT_NEAR(split.heading, 2.5, 1e-12);
  EXPECT_NEAR(split.tilt.y(), 0.0, 1e-15);  // swing: no component about Y
  EXPECT_LT(rotation_error(join_heading(split), q), 1e-15);
  EXPECT_NEAR(split_heading(q, 2.5 + 4.0 * kPi).heading, 2.5 + 4.0 * kPi, 1e-12);
  EXPECT_NEAR(split_heading(Quat(-q.coeffs()), 2.0).heading, 2.5, 1e-12);
  EXPECT_LT(rotation_error(join_heading(split_heading(q, 2.5 + 2.0 * kPi)), q), 1e-14);

  // A 270-degree heading difference is interpolated the long way, as an angle.
  const HeadingTilt a{0.0, Quat::Identity()}, b{1.5 * kPi, Quat::Identity()};
  EXPECT_LT(rotation_error(basic_heading_rotation(a, b, 0.5), quat_axis_angle(Axis::Y, 0.75 * kPi)),
            1e-14);
}

TEST(Decomposition, RefusesInvalidBoundaries) {
  Motion m;
  m.skeleton = small_rig();
  m.resize(10, false);
  const BodyMap map = rig_map();
  const auto message = [&](const JointBoundaries& b) {
    Result<Decomposition> d = decompose(m, map, b);
    return d.ok() ? std::string("ok") : d.error().message;
  };
  EXPECT_EQ(message(shared_boundaries({0, 5, 9}, 3)), "ok");
  EXPECT_EQ(message(shared_boundaries({1, 5, 9}, 3)), "boundary list 0 does not start at frame 0");
  EXPECT_EQ(message(shared_boundaries({0, 5, 8}, 3)),
            "boundary list 0 does not end at the last frame (9)");
  EXPECT_EQ(message(shared_boundaries({0, 5, 5, 9}, 3)),
            "boundary list 0 is not strictly increasing at entry 2");
  EXPECT_EQ(message(shared_boundaries({}, 3)), "boundary list 0 is empty");
  EXPECT_EQ(message(shared_boundaries({0, 9}, 2)),
            "the boundaries name a list for 2 joints, the motion has 3");
  JointBoundaries missing = shared_boundaries({0, 9}, 3);
  missing.list_of_joint[2] = 4;
  EXPECT_EQ(message(missing), "joint 2 uses boundary list 4, which does not exist");
  // An unused list is not checked.
  JointBoundaries unused = shared_boundaries({0, 9}, 3);
  unused.lists.push_back({3});
  EXPECT_EQ(message(unused), "ok");
  Motion empty;
  empty.skeleton = small_rig();
  EXPECT_FALSE(decompose(empty, map, shared_boundaries({0}, 3)).ok());
  // A single frame has the single boundary 0.
  Motion one;
  one.skeleton = small_rig();
  one.resize(1, false);
  EXPECT_TRUE(decompose(one, map, shared_boundaries({0}, 3)).ok());
}

TEST(Decomposition, UniformBoundaries) {
  EXPECT_EQ(uniform_boundaries(10, 4), (std::vector<int>{0, 4, 8, 9}));
  EXPECT_EQ(uniform_boundaries(9, 4), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(uniform_boundaries(3, 1), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(uniform_boundaries(1, 5), (std::vector<int>{0}));
}

TEST(Decomposition, PartBoundariesGiveEachLimbItsOwnList) {
  const Skeleton& s = demo_pair()[0].motion.skeleton;
  const BodyMap map = find_body_map(s);
  std::array<std::vector<int>, kBodyPartCount> parts;
  parts[static_cast<int>(BodyPart::Waist)] = {0, 99};
  parts[static_cast<int>(BodyPart::LeftHand)] = {0, 50, 99};
  parts[static_cast<int>(BodyPart::LeftFoot)] = {0, 40, 99};
  parts[static_cast<int>(BodyPart::RightFoot)] = {0, 30, 99};
  const JointBoundaries b = part_boundaries(s, map, parts);
  ASSERT_EQ(b.lists.size(), 4u);
  const auto list_of = [&](int joint) { return b.lists[b.list_of_joint[joint]]; };
  for (int j : {demo::LeftShoulder, demo::LeftArm, demo::LeftHand, demo::LeftHandIndex1})
    EXPECT_EQ(list_of(j), parts[static_cast<int>(BodyPart::LeftHand)]) << s.names[j];
  for (int j : {demo::LHipJoint, demo::LeftUpLeg, demo::LeftFoot, demo::LeftToeBase})
    EXPECT_EQ(list_of(j), parts[static_cast<int>(BodyPart::LeftFoot)]) << s.names[j];
  for (int j : {demo::RHipJoint, demo::RightToeBase})
    EXPECT_EQ(list_of(j), parts[static_cast<int>(BodyPart::RightFoot)]) << s.names[j];
  // No right-hand list: the right arm follows the waist, like the trunk and head.
  for (int j : {demo::Hips, demo::LowerBack, demo::Spine1, demo::Head, demo::RightShoulder,
                demo::RightHandIndex1})
    EXPECT_EQ(list_of(j), parts[static_cast<int>(BodyPart::Waist)]) << s.names[j];
}

TEST(Decomposition, DemoPairRoundTripsExactly) {
  for (const DemoPerformer& p : demo_pair()) {
    expect_round_trips(p.motion, p.name);
    const BodyMap map = find_body_map(p.motion.skeleton);
    expect_exact_round_trip(p.motion, map,
                            part_boundaries(p.motion.skeleton, map, p.truth.stop_frames),
                            p.name + " true stop frames");
  }
}

TEST(Decomposition, SharedCaptureFilesRoundTripExactly) {
  const std::vector<std::string> files = testing::shared_bvh_files();
  if (files.empty()) KOSEI_REQUIRE_FILE(testing::shared_data("cmu-salsa/60_10_scaled.bvh"));
  for (const std::string& path : files) {
    Result<Motion> m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    expect_round_trips(*m, path);
  }
}

TEST(Decomposition, BasicMotionEqualsTheInputAtEveryBoundary) {
  const DemoPerformer& p = demo_pair()[1];
  const Motion& m = p.motion;
  const BodyMap map = find_body_map(m.skeleton);
  Result<Decomposition> d =
      decompose(m, map, part_boundaries(m.skeleton, map, p.truth.stop_frames));
  ASSERT_TRUE(d.ok()) << d.error().what();
  const Motion basic = basic_motion(m, *d);
  ASSERT_EQ(problem_of(validate_motion(basic)), "");
  double inside = 0.0;
  for (int j = 0; j < m.joint_count(); ++j) {
    for (const BoundaryKey& k : d->keys[j]) {
      const int f = static_cast<int>(k.frame);
      ASSERT_LT(rotation_error(basic.rotation(f, j), m.rotation(f, j)), 1e-12) << j << " " << f;
      ASSERT_LT(
          rotation_error(d->style[static_cast<size_t>(f) * m.joint_count() + j], Quat::Identity()),
          1e-12);
    }
    for (int f = 0; f < m.frame_count; ++f)
      inside = std::max(inside, rotation_error(basic.rotation(f, j), m.rotation(f, j)));
  }
  for (const BoundaryKey& k : d->keys[0])
    EXPECT_LT((basic.root_positions[static_cast<int>(k.frame)] -
               m.root_positions[static_cast<int>(k.frame)])
                  .norm(),
              1e-12);
  EXPECT_GT(inside, deg_to_rad(5.0));  // between boundaries the style is real
  // Style gain: 0 is the basic motion, 1 the input.
  EXPECT_LT(compare(recompose(m, *d, 0.0), basic).rotation, 1e-15);
  EXPECT_LT(compare(recompose(m, *d, 1.0), m).rotation, 1e-10);
}

TEST(Decomposition, HalfStyleGainHalvesTheStyleAngle) {
  const Motion& m = demo_pair()[0].motion;
  const BodyMap map = find_body_map(m.skeleton);
  Result<Decomposition> d =
      decompose(m, map, shared_boundaries(uniform_boundaries(m.frame_count, 90), m.joint_count()));
  ASSERT_TRUE(d.ok());
  const Motion basic = basic_motion(m, *d), half = recompose(m, *d, 0.5);
  for (int f = 5; f < m.frame_count; f += 97)
    for (int j = 0; j < m.joint_count(); ++j)
      EXPECT_NEAR(rotation_error(basic.rotation(f, j), half.rotation(f, j)),
                  0.5 * rotation_error(basic.rotation(f, j), m.rotation(f, j)), 1e-9);
}

TEST(Decomposition, ConstantAngularVelocityIsAllBasicMotion) {
  Motion m;
  m.skeleton = small_rig();
  m.resize(200, false);
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  const Quat q0 = quat_axis_angle(Axis::Z, 0.7), tilt = quat_axis_angle(Axis::X, 0.3);
  for (int f = 0; f < m.frame_count; ++f) {
    m.rotation(f, 1) = q0 * quat_exp(axis * (0.02 * f));  // 1.2 rad per 60 frames, any axis
    m.rotation(f, 2) = quat_exp(axis * (-0.035 * f)) * q0;
    m.rotation(f, 0) = quat_axis_angle(Axis::Y, 0.03 * f) * tilt;  // root: turning, fixed tilt
    m.root_positions[f] = Vec3(1.0 + 0.01 * f, 0.9, -0.02 * f);
  }
  Result<Decomposition> d = decompose(m, rig_map(), shared_boundaries({0, 17, 77, 140, 199}, 3));
  ASSERT_TRUE(d.ok()) << d.error().what();
  for (int f = 0; f < m.frame_count; ++f) {
    for (int j = 0; j < 3; ++j)
      ASSERT_LT(rotation_error(d->style[static_cast<size_t>(f) * 3 + j], Quat::Identity()), 1e-12)
          << f << " " << j;
    ASSERT_LT(d->root_style[f].norm(), 1e-12);
  }
  // The root's heading keeps turning through the whole motion: 0.03 * 199 rad at the end.
  EXPECT_NEAR(d->keys[0].back().heading, 0.03 * 199, 1e-12);
}

TEST(Decomposition, A270DegreeTurnStaysInTheBasicHeading) {
  Motion m;
  m.skeleton = small_rig();
  const int frames = 91;
  m.resize(frames, false);
  const double wobble = deg_to_rad(3.0);
  for (int f = 0; f < frames; ++f) {
    const double s = f / 90.0;
    m.rotation(f, 0) = quat_axis_angle(Axis::Y, deg_to_rad(270.0) * s) *
                       quat_axis_angle(Axis::X, wobble * std::sin(2.0 * kPi * s));
  }
  Result<Decomposition> d = decompose(m, rig_map(), shared_boundaries({0, 90}, 3));
  ASSERT_TRUE(d.ok()) << d.error().what();
  double worst = 0.0;
  for (int f = 0; f < frames; ++f)
    worst = std::max(worst, rotation_error(d->style[static_cast<size_t>(f) * 3], Quat::Identity()));
  EXPECT_LE(worst, wobble + 1e-12);  // only the wobble is style
  const Motion basic = basic_motion(m, *d);
  EXPECT_NEAR(rad_to_deg(heading_of_rotation(basic.rotation(45, 0))), 135.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(d->keys[0][1].heading), 270.0, 1e-9);
  // A slerp between the end orientations would have turned the other way, leaving 180 degrees
  // of the turn in the style.
  EXPECT_GT(rad_to_deg(rotation_error(basic_rotation(m.rotation(0, 0), m.rotation(90, 0), 0.5),
                                      m.rotation(45, 0))),
            170.0);
}

TEST(Decomposition, AntipodalBoundaryQuaternionsGiveAConstantBasicRotation) {
  Motion m;
  m.skeleton = small_rig();
  m.resize(30, false);
  const Quat q = quat_axis_angle(Axis::Z, 0.8) * quat_axis_angle(Axis::X, -0.4);
  const Quat root = quat_axis_angle(Axis::Y, deg_to_rad(100.0)) * quat_axis_angle(Axis::X, 0.35);
  for (int f = 0; f < m.frame_count; ++f) {
    const double sign = f < 15 ? 1.0 : -1.0;  // the same rotation, the other quaternion
    m.rotation(f, 0) = Quat(sign * root.coeffs());
    m.rotation(f, 1) = Quat(sign * q.coeffs());
    m.rotation(f, 2) = Quat(-sign * q.coeffs());
  }
  Result<Decomposition> d = decompose(m, rig_map(), shared_boundaries({0, 29}, 3));
  ASSERT_TRUE(d.ok()) << d.error().what();
  const Motion basic = basic_motion(m, *d);
  for (int f = 0; f < m.frame_count; ++f) {
    ASSERT_LT(rotation_error(basic.rotation(f, 0), root), 1e-12) << f;
    ASSERT_LT(rotation_error(basic.rotation(f, 1), q), 1e-12) << f;
    ASSERT_LT(rotation_error(basic.rotation(f, 2), q), 1e-12) << f;
    for (int j = 0; j < 3; ++j)
      ASSERT_LT(rotation_error(d->style[static_cast<size_t>(f) * 3 + j], Quat::Identity()), 1e-12);
  }
  EXPECT_NEAR(d->keys[0][0].heading, d->keys[0][1].heading, 1e-12);
}

TEST(Decomposition, BasicMotionEvaluatesArbitraryFrames) {
  Motion m;
  m.skeleton = small_rig();
  m.resize(21, false);
  for (int f = 0; f < m.frame_count; ++f) {
    m.rotation(f, 1) = quat_axis_angle(Axis::X, 0.05 * f * f / 20.0);
    m.root_positions[f] = Vec3(0.1 * f * f, 1, 0);
  }
  Result<Decomposition> d = decompose(m, rig_map(), shared_boundaries({0, 10, 20}, 3));
  ASSERT_TRUE(d.ok());
  // Half way through the second segment: between q(10) and q(20), and the lerped root.
  EXPECT_LT(rotation_error(basic_rotation_at(*d, 1, 15.0),
                           basic_rotation(m.rotation(10, 1), m.rotation(20, 1), 0.5)),
            1e-15);
  EXPECT_LT((basic_translation_at(*d, 0, 12.5) - Vec3(0.75 * 10.0 + 0.25 * 40.0, 1, 0)).norm(),
            1e-12);
  // Constant outside the keys.
  EXPECT_LT(rotation_error(basic_rotation_at(*d, 1, 25.0), m.rotation(20, 1)), 1e-15);
  EXPECT_LT(rotation_error(basic_rotation_at(*d, 1, -3.0), m.rotation(0, 1)), 1e-15);
}

// True when both hold the same bytes.
template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

TEST(Decomposition, CursorsGiveTheBasicMotionAtBitForBit) {
  // Per-part lists (joints on different boundaries), the heading joints' split, frames before,
  // between and after the keys, and a joint with a single key.
  const DemoPerformer& p = demo_pair()[1];
  const Motion& m = p.motion;
  const BodyMap map = find_body_map(m.skeleton);
  Result<Decomposition> d =
      decompose(m, map, part_boundaries(m.skeleton, map, p.truth.stop_frames));
  ASSERT_TRUE(d.ok()) << d.error().what();
  d->keys[m.joint_count() - 1].resize(1);
  std::vector<BasicCursor> cursors = basic_cursors(*d);
  ASSERT_EQ(cursors.size(), static_cast<size_t>(m.joint_count()));
  int compared = 0;
  for (double t = -2.0; t <= m.frame_count + 1.0; t += 0.5)
    for (int j = 0; j < m.joint_count(); ++j) {
      cursors[j].seek(t);
      ASSERT_TRUE(same_bits(cursors[j].rotation(), basic_rotation_at(*d, j, t))) << j << " " << t;
      ASSERT_TRUE(same_bits(cursors[j].translation(), basic_translation_at(*d, j, t)))
          << j << " " << t;
      ++compared;
    }
  EXPECT_GT(compared, 1000);
  EXPECT_TRUE(std::count(d->heading_joint.begin(), d->heading_joint.end(), 1) > 0);
}

}  // namespace
}  // namespace kosei
