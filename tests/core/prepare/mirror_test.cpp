#include "core/prepare/mirror.h"

#include <gtest/gtest.h>

#include <random>

#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using Mat3 = Eigen::Matrix3d;

Mat3 reflection(const Vec3& n) {
  return Mat3::Identity() - 2.0 * n * n.transpose();
}

const std::vector<Channel> kRot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
const std::vector<Channel> kAll = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};

// A small T-pose humanoid (Y up, facing +Z, left = +X) in DAZ naming, with End Sites on the
// leaves, the left foot's End Site deliberately different from the right one's.
Skeleton small_humanoid() {
  Skeleton s;
  const int hip = s.add_joint("hip", -1, Vec3(0, 0.95, 0), kAll);
  const int chest = s.add_joint("chest", hip, Vec3(0, 0.25, -0.01), kRot);
  const int head = s.add_joint("head", chest, Vec3(0.002, 0.2, 0.01), kRot);
  s.end_sites[head] = Vec3(0, 0.15, 0);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;
    const std::string p = side == 0 ? "l" : "r";
    const int shldr = s.add_joint(p + "Shldr", chest, Vec3(0.15 * x, 0.1, 0), kRot);
    const int fore = s.add_joint(p + "ForeArm", shldr, Vec3(0.28 * x, 0, 0), kRot);
    const int hand = s.add_joint(p + "Hand", fore, Vec3(0.25 * x, 0.01, 0.02), kRot);
    s.end_sites[hand] = Vec3(0.08 * x, 0, 0);
    const int thigh = s.add_joint(p + "Thigh", hip, Vec3(0.09 * x, -0.06, 0), kRot);
    const int shin = s.add_joint(p + "Shin", thigh, Vec3(0, -0.42, 0.01), kRot);
    const int foot = s.add_joint(p + "Foot", shin, Vec3(0.005 * x, -0.4, -0.02), kRot);
    if (side == 0) s.end_sites[foot] = Vec3(0.01, -0.05, 0.12);
  }
  EXPECT_EQ(problem_of(validate_skeleton(s)), "");
  return s;
}

Quat random_rotation(std::mt19937& rng, double max_angle) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> a(-max_angle, max_angle);
  const Vec3 axis = Vec3(g(rng), g(rng), g(rng)).normalized();
  return Quat(Eigen::AngleAxisd(a(rng), axis));
}

// Random rotations on every joint, a wandering root and animated translations everywhere.
Motion random_motion(const Skeleton& s, int frames, unsigned seed) {
  Motion m;
  m.skeleton = s;
  m.resize(frames, true);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int f = 0; f < frames; ++f) {
    m.root_positions[f] = s.offsets[0] + Vec3(u(rng), u(rng), u(rng)) * 10.0;
    for (int j = 0; j < m.joint_count(); ++j) {
      m.rotation(f, j) = random_rotation(rng, 1.5);
      m.translations[static_cast<size_t>(f) * m.joint_count() + j] =
          s.offsets[j] + Vec3(u(rng), u(rng), u(rng));
    }
  }
  EXPECT_EQ(problem_of(validate_motion(m)), "");
  return m;
}

double max_reflection_error(const Motion& original, const Motion& mirrored,
                            const std::vector<int>& partner, const Vec3& n) {
  const Mat3 M = reflection(n);
  double worst = 0.0;
  for (int f = 0; f < original.frame_count; ++f) {
    const auto a = world_positions(original, f), b = world_positions(mirrored, f);
    const auto ea = end_site_positions(original, f), eb = end_site_positions(mirrored, f);
    for (int j = 0; j < original.joint_count(); ++j) {
      worst = std::max(worst, (b[j] - M * a[partner[j]]).norm());
      worst = std::max(worst, (eb[j] - M * ea[partner[j]]).norm());
    }
  }
  return worst;
}

double max_difference(const Motion& a, const Motion& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.rotations.size(); ++i)
    worst = std::max(worst, (a.rotations[i].coeffs() - b.rotations[i].coeffs()).norm());
  for (size_t i = 0; i < a.translations.size(); ++i)
    worst = std::max(worst, (a.translations[i] - b.translations[i]).norm());
  for (size_t i = 0; i < a.root_positions.size(); ++i)
    worst = std::max(worst, (a.root_positions[i] - b.root_positions[i]).norm());
  for (size_t j = 0; j < a.skeleton.offsets.size(); ++j) {
    worst = std::max(worst, (a.skeleton.offsets[j] - b.skeleton.offsets[j]).norm());
    EXPECT_EQ(a.skeleton.end_sites[j].has_value(), b.skeleton.end_sites[j].has_value());
    if (a.skeleton.end_sites[j] && b.skeleton.end_sites[j])
      worst = std::max(worst, (*a.skeleton.end_sites[j] - *b.skeleton.end_sites[j]).norm());
  }
  return worst;
}

TEST(MirrorMotion, WorldPositionsAreTheReflectedPartners) {
  const Motion m = random_motion(small_humanoid(), 6, 7);
  const BodyMap map = find_body_map(m.skeleton);
  ASSERT_EQ(map.mirror_partner[m.skeleton.find("lHand")], m.skeleton.find("rHand"));
  for (const Vec3& n :
       {Vec3(Vec3::UnitX()), Vec3(0.6, 0.0, 0.8), Vec3(Vec3(1, 2, 3).normalized())}) {
    const Motion mirrored = mirror_motion(m, map, n);
    EXPECT_EQ(problem_of(validate_motion(mirrored)), "");
    EXPECT_LT(max_reflection_error(m, mirrored, map.mirror_partner, n), 1e-12) << n.transpose();
  }
}

TEST(MirrorMotion, TwiceIsTheIdentity) {
  const Motion m = random_motion(small_humanoid(), 5, 11);
  const BodyMap map = find_body_map(m.skeleton);
  // Across a coordinate plane the reflection only flips signs: bit-exact.
  const Motion back = mirror_motion(mirror_motion(m, map, Vec3::UnitX()), map, Vec3::UnitX());
  EXPECT_EQ(max_difference(m, back), 0.0);
  const Vec3 oblique = Vec3(0.3, -0.2, 0.9).normalized();
  EXPECT_LT(max_difference(m, mirror_motion(mirror_motion(m, map, oblique), map, oblique)), 1e-14);
}

TEST(MirrorMotion, RotationsAreConjugatedByTheReflection) {
  Skeleton s;
  s.add_joint("root", -1, Vec3::Zero(), kAll);
  Motion m;
  m.skeleton = s;
  m.resize(1, false);
  std::mt19937 rng(3);
  m.rotation(0, 0) = random_rotation(rng, 2.5);
  const BodyMap map = find_body_map(s);
  const Vec3 n = Vec3(0.2, 0.5, -0.4).normalized();
  const Mat3 M = reflection(n);
  const Mat3 expected = M * m.rotation(0, 0).toRotationMatrix() * M;
  const Mat3 got = mirror_motion(m, map, n).rotation(0, 0).toRotationMatrix();
  EXPECT_LT((got - expected).norm(), 1e-14);
  EXPECT_NEAR(got.determinant(), 1.0, 1e-14);
}

TEST(MirrorMotion, SwapsLeftAndRightDataAndKeepsTheLayout) {
  const Motion m = random_motion(small_humanoid(), 3, 5);
  const BodyMap map = find_body_map(m.skeleton);
  const Motion mirrored = mirror_motion(m, map, Vec3::UnitX());
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(mirrored.skeleton.names, s.names);
  EXPECT_EQ(mirrored.skeleton.parents, s.parents);
  EXPECT_EQ(mirrored.skeleton.channels, s.channels);
  const int lf = s.find("lFoot"), rf = s.find("rFoot"), lh = s.find("lHand"), rh = s.find("rHand");
  // Only the left foot had an End Site; now only the right one has it, reflected.
  EXPECT_FALSE(mirrored.skeleton.end_sites[lf].has_value());
  ASSERT_TRUE(mirrored.skeleton.end_sites[rf].has_value());
  EXPECT_EQ(*mirrored.skeleton.end_sites[rf], Vec3(-0.01, -0.05, 0.12));
  EXPECT_EQ(mirrored.skeleton.offsets[rh], Vec3(-0.25, 0.01, 0.02));
  EXPECT_EQ(mirrored.skeleton.offsets[s.find("head")], Vec3(-0.002, 0.2, 0.01));
  const Vec3 v = m.rotation(2, lh).vec();
  const Quat& q = mirrored.rotation(2, rh);
  EXPECT_EQ(q.w(), m.rotation(2, lh).w());
  EXPECT_EQ(q.vec(), Vec3(v.x(), -v.y(), -v.z()));
}

TEST(MirrorMotion, WithoutAPartnerTableEveryJointKeepsItsOwnData) {
  const Motion m = random_motion(small_humanoid(), 3, 9);
  const BodyMap empty;
  const Motion mirrored = mirror_motion(m, empty, Vec3::UnitX());
  std::vector<int> self(m.joint_count());
  for (int j = 0; j < m.joint_count(); ++j) self[j] = j;
  EXPECT_LT(max_reflection_error(m, mirrored, self, Vec3::UnitX()), 1e-12);
}

// The skeleton with every offset and End Site rotated by `q`.
Skeleton rotated(Skeleton s, const Quat& q) {
  for (Vec3& o : s.offsets) o = q * o;
  for (auto& e : s.end_sites)
    if (e) *e = q * *e;
  return s;
}

Motion rest_motion(const Skeleton& s) {
  Motion m;
  m.skeleton = s;
  m.resize(1, false);
  return m;
}

TEST(SagittalNormal, IsTheBodysLeftRightAxis) {
  const Skeleton s = small_humanoid();
  const BodyMap map = find_body_map(s);
  EXPECT_EQ(sagittal_normal(rest_motion(s), map), Vec3::UnitX());
  // Turned by 30 degrees about the vertical: the normal turns with the body.
  const Quat yaw30 = quat_axis_angle(Axis::Y, deg_to_rad(30.0));
  const Vec3 n30 = sagittal_normal(rest_motion(rotated(s, yaw30)), map);
  EXPECT_LT((n30 - yaw30 * Vec3::UnitX()).norm(), 1e-12);
  EXPECT_NEAR(n30.norm(), 1.0, 1e-12);
  EXPECT_EQ(n30.y(), 0.0);
  // Within 10 degrees of an axis it snaps to the axis.
  const Quat yaw5 = quat_axis_angle(Axis::Y, deg_to_rad(-5.0));
  EXPECT_EQ(sagittal_normal(rest_motion(rotated(s, yaw5)), map), Vec3::UnitX());
}

TEST(SagittalNormal, UsesTheFirstFrameWhenTheRestPoseIsNotUpright) {
  // The rest pose lies on its side (left-right axis vertical); frame 0 stands it up, turned 90
  // degrees, so the body's left is -Z there.
  const Quat tilt = quat_axis_angle(Axis::Z, deg_to_rad(90.0));
  Motion m = rest_motion(rotated(small_humanoid(), tilt));
  const BodyMap map = find_body_map(small_humanoid());
  m.rotation(0, 0) = quat_axis_angle(Axis::Y, deg_to_rad(90.0)) * tilt.inverse();
  m.root_positions[0] = Vec3(0, 0.95, 0);
  EXPECT_EQ(sagittal_normal(m, map), -Vec3::UnitZ());
}

TEST(SagittalNormal, FallsBackToX) {
  Skeleton s;
  s.add_joint("thing", -1, Vec3::Zero(), kAll);
  EXPECT_EQ(sagittal_normal(rest_motion(s), find_body_map(s)), Vec3::UnitX());
  EXPECT_EQ(sagittal_normal(rest_motion(small_humanoid()), BodyMap{}), Vec3::UnitX());
}

TEST(MirrorSharedData, ReflectsEveryFileExactlyAndTwiceIsTheIdentity) {
  KOSEI_REQUIRE_FILE(testing::shared_data("cmu-salsa/60_10_scaled.bvh"));
  KOSEI_REQUIRE_FILE(testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh"));
  for (const std::string& path : testing::shared_bvh_files()) {
    SCOPED_TRACE(path);
    const Result<Motion> m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    const BodyMap map = find_body_map(m->skeleton);
    const double height = skeleton_height(m->skeleton, map);
    const Vec3 n = sagittal_normal(*m, map);
    EXPECT_EQ(n.y(), 0.0);  // a vertical mirror plane keeps the dancer upright
    if (path.find("cmu-salsa") != std::string::npos) {
      EXPECT_EQ(n, Vec3::UnitX());
    }
    for (const Vec3& normal : {n, Vec3(Vec3(1, 0, 1).normalized())}) {
      const Motion mirrored = mirror_motion(*m, map, normal);
      EXPECT_EQ(problem_of(validate_motion(mirrored)), "");
      EXPECT_LT(max_reflection_error(*m, mirrored, map.mirror_partner, normal), 1e-9 * height);
      EXPECT_LT(max_difference(*m, mirror_motion(mirrored, map, normal)), 1e-9 * height);
    }
  }
}

}  // namespace
}  // namespace kosei
