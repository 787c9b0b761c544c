#include "core/prepare/link_normalisation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::load_shared_bvh;

const std::vector<Channel>& kRot = testing::kRotationChannels;
const std::vector<Channel>& kAll = testing::kAllChannels;
const auto& demo_pair = testing::cached_demo_pair;

bool is_below(const Skeleton& s, int ancestor, int j) {
  for (int k = j; k >= 0; k = s.parents[k])
    if (k == ancestor) return true;
  return false;
}

// The lowest point (joints and End Sites) of both legs at `frame`.
double lowest_foot_point(const Motion& m, const BodyMap& map, int frame) {
  const std::vector<Vec3> joints = world_positions(m, frame), sites = end_site_positions(m, frame);
  double lowest = std::numeric_limits<double>::infinity();
  for (BodyPart foot : {BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const int first = map.chains[static_cast<int>(foot)].front();
    for (int j = 0; j < m.joint_count(); ++j)
      if (is_below(m.skeleton, first, j)) lowest = std::min({lowest, joints[j].y(), sites[j].y()});
  }
  return lowest;
}

void expect_same_motion_bits(const Motion& a, const Motion& b) {
  ASSERT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.skeleton.offsets, b.skeleton.offsets);
  EXPECT_EQ(a.skeleton.end_sites, b.skeleton.end_sites);
  EXPECT_EQ(a.root_positions, b.root_positions);
  EXPECT_EQ(a.translations, b.translations);
  ASSERT_EQ(a.rotations.size(), b.rotations.size());
  for (size_t i = 0; i < a.rotations.size(); ++i)
    ASSERT_EQ(a.rotations[i].coeffs(), b.rotations[i].coeffs()) << i;
}

// A small humanoid with Bandai-like structure: a root that stays at the origin and a translated
// Hips below it; every joint has six channels.
Skeleton small_bandai_like() {
  Skeleton s;
  const int root = s.add_joint("joint_Root", -1, Vec3::Zero(), kAll);
  const int hips = s.add_joint("Hips", root, Vec3(0, 90, 0), kAll);
  const int spine = s.add_joint("Spine", hips, Vec3(0, 20, 0), kAll);
  s.end_sites[spine] = Vec3(0, 10, 0);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;
    const std::string sfx = side == 0 ? "_L" : "_R";
    const int up = s.add_joint("UpperLeg" + sfx, hips, Vec3(9 * x, -5, 0), kAll);
    const int low = s.add_joint("LowerLeg" + sfx, up, Vec3(0, -40, 1), kAll);
    const int foot = s.add_joint("Foot" + sfx, low, Vec3(0, -40, -1), kAll);
    s.end_sites[foot] = Vec3(0, -5, 10);
    const int arm = s.add_joint("UpperArm" + sfx, spine, Vec3(15 * x, 5, 0), kAll);
    s.add_joint("Hand" + sfx, arm, Vec3(50 * x, 0, 0), kAll);
  }
  EXPECT_EQ(problem_of(validate_skeleton(s)), "");
  return s;
}

TEST(LinkNormalisation, RootToWaistPathAndLegLength) {
  const Skeleton s = small_bandai_like();
  const BodyMap map = find_body_map(s);
  ASSERT_EQ(map.joint(BodyPart::Waist), s.find("Hips"));
  EXPECT_EQ(root_to_waist(s, map), (std::vector<int>{0, 1}));
  // Leg: UpperLeg (sqrt(81+25)) + LowerLeg (sqrt(1601)) + Foot (sqrt(1601)), both sides equal.
  EXPECT_NEAR(leg_length(s, map), std::sqrt(106.0) + 2.0 * std::sqrt(1601.0), 1e-12);
  EXPECT_EQ(root_to_waist(s, BodyMap{}), (std::vector<int>{0}));
  EXPECT_EQ(leg_length(s, BodyMap{}), 0.0);
}

TEST(LinkNormalisation, OwnSkeletonIsTheIdentity) {
  const Motion& a = demo_pair()[0].motion;
  const BodyMap map = find_body_map(a.skeleton);
  Result<Motion> same = normalise_link_lengths(a, map, a.skeleton, map);
  ASSERT_TRUE(same.ok()) << same.error().what();
  expect_same_motion_bits(*same, a);
}

TEST(LinkNormalisation, BandaiOwnSkeletonIsTheIdentity) {
  const std::string path = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  KOSEI_REQUIRE_FILE(path);
  const Motion m = load_shared_bvh("bandai-styles/dataset-2_walk_normal_001.bvh");
  ASSERT_FALSE(m.translations.empty());
  const BodyMap map = find_body_map(m.skeleton);
  Result<Motion> same = normalise_link_lengths(m, map, m.skeleton, map);
  ASSERT_TRUE(same.ok()) << same.error().what();
  expect_same_motion_bits(*same, m);
}

TEST(LinkNormalisation, DemoPerformerBTakesTheBoneLengthsOfA) {
  const Motion& a = demo_pair()[0].motion;
  const Motion& b = demo_pair()[1].motion;
  const BodyMap map_a = find_body_map(a.skeleton), map_b = find_body_map(b.skeleton);
  Result<Motion> n = normalise_link_lengths(b, map_b, a.skeleton, map_a);
  ASSERT_TRUE(n.ok()) << n.error().what();
  const Skeleton& s = n->skeleton;
  EXPECT_EQ(s.names, b.skeleton.names);
  EXPECT_EQ(s.channels, b.skeleton.channels);
  int differing = 0;
  for (int j = 1; j < s.joint_count(); ++j) {
    EXPECT_NEAR(s.offsets[j].norm(), a.skeleton.offsets[j].norm(), 1e-12) << s.names[j];
    // Own direction kept.
    EXPECT_LT(s.offsets[j].normalized().cross(b.skeleton.offsets[j].normalized()).norm(), 1e-12);
    if (std::abs(a.skeleton.offsets[j].norm() - b.skeleton.offsets[j].norm()) > 1e-3) ++differing;
    if (s.end_sites[j]) {
      EXPECT_NEAR(s.end_sites[j]->norm(), a.skeleton.end_sites[j]->norm(), 1e-12) << s.names[j];
    }
  }
  EXPECT_GT(differing, 10);  // the performers really differ in size
  // The demo's bones point the same way in both performers, so the result is A's skeleton, the
  // root's rest offset (the hip height, on the trajectory) included.
  for (int j = 0; j < s.joint_count(); ++j)
    EXPECT_LT((s.offsets[j] - a.skeleton.offsets[j]).norm(), 1e-12) << s.names[j];
  // Same local rotations, trajectory scaled by the leg ratio.
  EXPECT_EQ(n->rotations.size(), b.rotations.size());
  for (size_t i = 0; i < b.rotations.size(); ++i)
    ASSERT_EQ(n->rotations[i].coeffs(), b.rotations[i].coeffs());
  const double ratio = leg_length(a.skeleton, map_a) / leg_length(b.skeleton, map_b);
  EXPECT_LT(ratio, 0.95);
  for (int f = 0; f < b.frame_count; ++f)
    ASSERT_LT((n->root_positions[f] - ratio * b.root_positions[f]).norm(), 1e-12);
}

TEST(LinkNormalisation, DemoFeetStayOnTheFloor) {
  const Motion& a = demo_pair()[0].motion;
  const Motion& b = demo_pair()[1].motion;
  const BodyMap map_a = find_body_map(a.skeleton), map_b = find_body_map(b.skeleton);
  Result<Motion> n = normalise_link_lengths(b, map_b, a.skeleton, map_a);
  ASSERT_TRUE(n.ok()) << n.error().what();
  double worst = 0.0, waist_change = 0.0;
  for (int f = 0; f < b.frame_count; ++f) {
    worst =
        std::max(worst, std::abs(lowest_foot_point(*n, map_b, f) - lowest_foot_point(b, map_b, f)));
    waist_change =
        std::max(waist_change, std::abs(n->root_positions[f].y() - b.root_positions[f].y()));
  }
  EXPECT_LT(worst, 0.01);         // < 1 cm
  EXPECT_GT(waist_change, 0.05);  // while the hips came down by several centimetres
}

// Uniformly scaling every bone of a Bandai-like motion's skeleton must scale the whole motion:
// the trajectory on Hips by the leg ratio, the per-joint position channels by their new lengths.
TEST(LinkNormalisation, UniformlySmallerReferenceScalesTheWholeMotion) {
  const Skeleton s = small_bandai_like();
  Motion m;
  m.skeleton = s;
  m.resize(40, true);
  const int hips = s.find("Hips"), knee = s.find("LowerLeg_L"), hand = s.find("Hand_R");
  for (int f = 0; f < m.frame_count; ++f) {
    const double t = f / 40.0;
    m.root_positions[f] = Vec3::Zero();
    m.translations[static_cast<size_t>(f) * m.joint_count() + hips] =
        Vec3(100 * t, 90 + 3 * std::sin(6 * t), 20 * t);
    m.rotation(f, hips) = quat_axis_angle(Axis::Y, 2.0 * t);
    m.rotation(f, knee) = quat_axis_angle(Axis::X, 0.8 * std::sin(5 * t));
    m.rotation(f, hand) = quat_axis_angle(Axis::Z, 0.5 * t);
  }
  Skeleton small = s;
  for (Vec3& o : small.offsets) o *= 0.8;
  for (auto& e : small.end_sites)
    if (e) *e *= 0.8;
  const BodyMap map = find_body_map(s);
  Result<Motion> n = normalise_link_lengths(m, map, small, find_body_map(small));
  ASSERT_TRUE(n.ok()) << n.error().what();
  for (int f = 0; f < m.frame_count; ++f) {
    const auto before = world_positions(m, f), after = world_positions(*n, f);
    const auto sites_before = end_site_positions(m, f), sites_after = end_site_positions(*n, f);
    for (int j = 0; j < m.joint_count(); ++j) {
      ASSERT_LT((after[j] - 0.8 * before[j]).norm(), 1e-9) << s.names[j] << " frame " << f;
      ASSERT_LT((sites_after[j] - 0.8 * sites_before[j]).norm(), 1e-9) << s.names[j];
    }
    EXPECT_EQ(n->root_positions[f], Vec3::Zero());  // joint_Root stays at the origin
  }
}

TEST(LinkNormalisation, ZeroLengthBonesStayZero) {
  Skeleton s = small_bandai_like();
  const int spine = s.find("Spine");
  Skeleton ref = s;
  s.offsets[spine] = Vec3::Zero();
  s.end_sites[spine] = Vec3::Zero();
  Motion m;
  m.skeleton = s;
  m.resize(3, true);
  const BodyMap map = find_body_map(s);
  Result<Motion> n = normalise_link_lengths(m, map, ref, find_body_map(ref));
  ASSERT_TRUE(n.ok()) << n.error().what();
  EXPECT_EQ(n->skeleton.offsets[spine], Vec3::Zero());
  EXPECT_EQ(*n->skeleton.end_sites[spine], Vec3::Zero());
  for (int f = 0; f < 3; ++f)
    EXPECT_EQ(n->translations[static_cast<size_t>(f) * s.joint_count() + spine], Vec3::Zero());
  // A bone the reference makes zero becomes zero.
  Skeleton zero_ref = small_bandai_like();
  zero_ref.offsets[s.find("Hand_L")] = Vec3::Zero();
  Result<Motion> z = normalise_link_lengths(m, map, zero_ref, find_body_map(zero_ref));
  ASSERT_TRUE(z.ok()) << z.error().what();
  EXPECT_EQ(z->skeleton.offsets[s.find("Hand_L")], Vec3::Zero());
}

TEST(LinkNormalisation, RefusesSkeletonsThatDoNotMatch) {
  const Skeleton s = small_bandai_like();
  Motion m;
  m.skeleton = s;
  m.resize(2, false);
  const BodyMap map = find_body_map(s);

  Skeleton renamed = s;
  renamed.names[s.find("Hand_L")] = "LeftHand";
  Result<Motion> r = normalise_link_lengths(m, map, renamed, find_body_map(renamed));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "joint 'Hand_L' of the motion has no counterpart in the reference skeleton");

  Skeleton reparented = s;
  reparented.parents[s.find("Hand_L")] = s.find("Spine");
  r = normalise_link_lengths(m, map, reparented, find_body_map(reparented));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "joint 'Hand_L' has parent 'UpperArm_L' in the motion but parent 'Spine' in the "
            "reference skeleton");

  Skeleton larger = s;
  larger.add_joint("Extra", 0, Vec3(1, 0, 0), kRot);
  r = normalise_link_lengths(m, map, larger, find_body_map(larger));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("has 14 joints, the motion 13"), std::string::npos)
      << r.error().message;

  r = normalise_link_lengths(m, BodyMap{}, s, map);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no legs"), std::string::npos);
  r = normalise_link_lengths(m, map, s, BodyMap{});
  ASSERT_FALSE(r.ok());
}

TEST(LinkNormalisation, Salsa61To60) {
  const std::string lead = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string follow = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(lead);
  KOSEI_REQUIRE_FILE(follow);
  const Motion a = load_shared_bvh("cmu-salsa/60_10_scaled.bvh");
  const Motion b = load_shared_bvh("cmu-salsa/61_10_scaled.bvh");
  const BodyMap map_a = find_body_map(a.skeleton), map_b = find_body_map(b.skeleton);
  Result<Motion> n = normalise_link_lengths(b, map_b, a.skeleton, map_a);
  ASSERT_TRUE(n.ok()) << n.error().what();
  for (int j = 1; j < a.joint_count(); ++j)
    EXPECT_NEAR(n->skeleton.offsets[j].norm(), a.skeleton.offsets[j].norm(), 1e-12);
  for (size_t i = 0; i < b.rotations.size(); ++i)
    ASSERT_EQ(n->rotations[i].coeffs(), b.rotations[i].coeffs());
  // The two conversions share one skeleton, so the leg ratio is 1 and the feet do not move.
  EXPECT_NEAR(leg_length(a.skeleton, map_a) / leg_length(b.skeleton, map_b), 1.0, 1e-12);
  for (int f = 0; f < b.frame_count; f += 50)
    EXPECT_NEAR(lowest_foot_point(*n, map_b, f), lowest_foot_point(b, map_b, f), 1e-9);
}

}  // namespace
}  // namespace kosei
