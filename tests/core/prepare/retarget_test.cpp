// Retargeting onto another skeleton (issue 7, "different skeletons"): bone directions, hand and
// foot placement relative to the waist, the identity on the own skeleton, analysis and synthesis
// of CMU-style against Bandai-style performers, and skeletons that lack the needed parts.
#include "core/prepare/retarget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/analysis/analysis.h"
#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "core/prepare/link_normalisation.h"
#include "core/synthesis/synthesis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::load_shared_bvh;

constexpr const char* kWalk = "bandai-styles/dataset-2_walk_normal_001.bvh";
constexpr const char* kSalsa = "cmu-salsa/60_10_scaled.bvh";

const Motion& demo_a() {
  return testing::cached_demo_pair()[0].motion;
}

Motion retargeted(const Motion& source, const Skeleton& reference) {
  auto m = retarget(source, find_body_map(source.skeleton), reference, find_body_map(reference));
  EXPECT_TRUE(m.ok()) << m.error().what();
  return m.ok() ? std::move(m.value()) : Motion{};
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The largest angle, over all frames, between every bone of bone_end() (and the waist's bone up
// to the first matched spine joint) in `out` and its source bone in `source`; `bones` counts them.
double largest_bone_angle(const Motion& source, const Motion& out, int& bones) {
  const BodyMap ref_map = find_body_map(out.skeleton);
  auto c =
      correspond_joints(source.skeleton, find_body_map(source.skeleton), out.skeleton, ref_map);
  EXPECT_TRUE(c.ok());
  if (!c.ok()) return 1e9;
  std::vector<std::pair<int, int>> pairs;
  for (int r = 0; r < out.joint_count(); ++r)
    if (c->bone_end[r] >= 0) pairs.emplace_back(r, c->bone_end[r]);
  const int waist = ref_map.joint(BodyPart::Waist);
  for (int j : ref_map.chains[static_cast<int>(BodyPart::Head)])
    if (c->source[j] >= 0) {
      pairs.emplace_back(waist, j);
      break;
    }
  bones = static_cast<int>(pairs.size());
  double worst = 0.0;
  for (int f = 0; f < out.frame_count; ++f) {
    const std::vector<Vec3> po = world_positions(out, f), ps = world_positions(source, f);
    for (const auto& [a, b] : pairs)
      worst = std::max(worst, angle_between(po[b] - po[a], ps[c->source[b]] - ps[c->source[a]]));
  }
  return worst;
}

// The largest difference, over all frames and the four limbs, between the hand's or foot's
// position relative to the waist divided by the leg length, in `out` and in `source`.
double largest_limb_difference(const Motion& source, const Motion& out) {
  const BodyMap sm = find_body_map(source.skeleton), om = find_body_map(out.skeleton);
  const double sl = leg_length(source.skeleton, sm), ol = leg_length(out.skeleton, om);
  double worst = 0.0;
  for (int f = 0; f < out.frame_count; ++f) {
    const std::vector<Vec3> po = world_positions(out, f), ps = world_positions(source, f);
    for (BodyPart part :
         {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot, BodyPart::RightFoot}) {
      const Vec3 o = (po[om.joint(part)] - po[om.joint(BodyPart::Waist)]) / ol;
      const Vec3 s = (ps[sm.joint(part)] - ps[sm.joint(BodyPart::Waist)]) / sl;
      worst = std::max(worst, (o - s).norm());
    }
  }
  return worst;
}

void expect_reference_layout(const Motion& out, const Motion& source, const Skeleton& reference) {
  EXPECT_EQ(problem_of(validate_motion(out)), "");
  EXPECT_EQ(out.skeleton.names, reference.names);
  EXPECT_EQ(out.skeleton.parents, reference.parents);
  EXPECT_EQ(out.skeleton.offsets, reference.offsets);
  EXPECT_EQ(out.skeleton.channels, reference.channels);
  EXPECT_EQ(out.frame_count, source.frame_count);
  EXPECT_EQ(out.frame_time, source.frame_time);
}

TEST(Retarget, BandaiWalkOnTheDemoSkeletonKeepsEveryMatchedBoneDirection) {
  KOSEI_REQUIRE_FILE(testing::shared_data(kWalk));
  const Motion walk = load_shared_bvh(kWalk);
  const Motion out = retargeted(walk, demo_a().skeleton);
  expect_reference_layout(out, walk, demo_a().skeleton);
  int bones = 0;
  EXPECT_LT(largest_bone_angle(walk, out, bones), 1e-9);
  // Spine 2 + neck 2 + per arm 4 (collar, upper arm, forearm, hand->none: 3) + per leg 3.
  EXPECT_GE(bones, 14);
}

TEST(Retarget, SalsaOnTheBandaiSkeletonKeepsEveryMatchedBoneDirection) {
  KOSEI_REQUIRE_FILE(testing::shared_data(kWalk));
  KOSEI_REQUIRE_FILE(testing::shared_data(kSalsa));
  const Motion walk = load_shared_bvh(kWalk), salsa = load_shared_bvh(kSalsa);
  const Motion out = retargeted(salsa, walk.skeleton);
  expect_reference_layout(out, salsa, walk.skeleton);
  int bones = 0;
  EXPECT_LT(largest_bone_angle(salsa, out, bones), 1e-9);
  EXPECT_GE(bones, 14);
}

TEST(Retarget, HandsAndFeetRelativeToTheWaistFollowTheSourceInLegLengths) {
  KOSEI_REQUIRE_FILE(testing::shared_data(kWalk));
  KOSEI_REQUIRE_FILE(testing::shared_data(kSalsa));
  const Motion walk = load_shared_bvh(kWalk), salsa = load_shared_bvh(kSalsa);
  // What analysis reads: the effectors relative to the waist, in leg lengths. The skeletons'
  // proportions differ (arm to leg, spine to leg, where the waist joint sits above the hip
  // sockets), so they agree to about a tenth of a leg (at most 0.12 measured); wrong bones or a
  // wrong waist orientation would be off by most of a leg.
  EXPECT_LT(largest_limb_difference(walk, retargeted(walk, demo_a().skeleton)), 0.15);
  EXPECT_LT(largest_limb_difference(salsa, retargeted(salsa, walk.skeleton)), 0.15);
  EXPECT_LT(largest_limb_difference(demo_a(), retargeted(demo_a(), walk.skeleton)), 0.15);
}

TEST(Retarget, OntoItsOwnSkeletonGivesTheMotionBack) {
  KOSEI_REQUIRE_FILE(testing::shared_data(kWalk));
  KOSEI_REQUIRE_FILE(testing::shared_data(kSalsa));
  for (const Motion& m : {load_shared_bvh(kWalk), load_shared_bvh(kSalsa), demo_a()}) {
    SCOPED_TRACE(m.skeleton.names[0]);
    const BodyMap map = find_body_map(m.skeleton);
    auto c = correspond_joints(m.skeleton, map, m.skeleton, map);
    ASSERT_TRUE(c.ok());
    for (int j = 0; j < m.joint_count(); ++j) EXPECT_EQ(c->source[j], j) << m.skeleton.names[j];
    const Motion out = retargeted(m, m.skeleton);
    expect_reference_layout(out, m, m.skeleton);
    const double scale = testing::vertical_extent(m);
    double angle = 0.0, offset = 0.0;
    for (size_t i = 0; i < m.rotations.size(); ++i)
      angle = std::max(angle, quat_angle_between(m.rotations[i], out.rotations[i]));
    for (int f = 0; f < m.frame_count; ++f)
      offset = std::max(offset, (m.root_positions[f] - out.root_positions[f]).norm());
    ASSERT_EQ(out.translations.size(), m.translations.size());
    for (size_t i = 0; i < m.translations.size(); ++i)
      offset = std::max(offset, (m.translations[i] - out.translations[i]).norm());
    EXPECT_LT(angle, 1e-12);
    EXPECT_LT(offset, 1e-12 * scale);
  }
}

bool finite(const Motion& m) {
  for (const Quat& q : m.rotations)
    if (!q.coeffs().allFinite()) return false;
  for (const Vec3& p : m.root_positions)
    if (!p.allFinite()) return false;
  for (const Vec3& t : m.translations)
    if (!t.allFinite()) return false;
  return true;
}

// Analyses `a` against `b` (a the reference), checks the retargeting warning, and blends at
// ratios 0, 0.5 and 1.
void analyse_and_blend(const NamedMotion& a, const NamedMotion& b) {
  SCOPED_TRACE(a.name + " against " + b.name);
  auto analysis = analyse({a, b});
  ASSERT_TRUE(analysis.ok()) << analysis.error().what();
  const bool warned =
      std::any_of(analysis->warnings.begin(), analysis->warnings.end(),
                  [&](const std::string& w) { return w.rfind(b.name + ": retargeted", 0) == 0; });
  EXPECT_TRUE(warned);
  for (const PerformerAnalysis& p : analysis->performers) {
    EXPECT_EQ(p.motion.skeleton.names, a.motion.skeleton.names);
    EXPECT_TRUE(finite(p.motion));
    EXPECT_LE(p.max_reconstruction_error_rad, 1e-5);
  }
  auto shape = ratio_shape(*analysis);
  ASSERT_TRUE(shape.ok()) << shape.error().what();
  const int frames_a = analysis->performers[0].motion.frame_count;
  const int frames_b = analysis->performers[1].motion.frame_count;
  for (double r : {0.0, 0.5, 1.0}) {
    SCOPED_TRACE(r);
    auto m = synthesise(*analysis, uniform_ratios(*shape, r, r, r));
    ASSERT_TRUE(m.ok()) << m.error().what();
    EXPECT_EQ(problem_of(validate_motion(*m)), "");
    EXPECT_TRUE(finite(*m));
    EXPECT_EQ(m->skeleton.names, a.motion.skeleton.names);
    EXPECT_GE(m->frame_count, std::min(frames_a, frames_b));
    EXPECT_LE(m->frame_count, std::max(frames_a, frames_b));
    if (r == 1.0) {
      EXPECT_EQ(m->frame_count, frames_a);
    }
    if (r == 0.0) {
      EXPECT_EQ(m->frame_count, frames_b);
    }
  }
}

TEST(RetargetAnalysis, BandaiWalkAndCmuDemoPerformerAnalyseAndBlendInBothOrders) {
  KOSEI_REQUIRE_FILE(testing::shared_data(kWalk));
  const NamedMotion walk{kWalk, load_shared_bvh(kWalk)};
  const NamedMotion demo{"performer-a", demo_a()};
  analyse_and_blend(walk, demo);
  analyse_and_blend(demo, walk);
}

TEST(RetargetAnalysis, SalsaAndBandaiWalkAnalyseAndBlendInBothOrders) {
  KOSEI_REQUIRE_FILE(testing::shared_data(kWalk));
  KOSEI_REQUIRE_FILE(testing::shared_data(kSalsa));
  const NamedMotion walk{kWalk, load_shared_bvh(kWalk)};
  const NamedMotion salsa{kSalsa, load_shared_bvh(kSalsa)};
  analyse_and_blend(walk, salsa);
  analyse_and_blend(salsa, walk);
}

TEST(RetargetAnalysis, SameSkeletonsAreNotRetargeted) {
  const auto& pair = testing::cached_demo_pair();
  auto a = analyse({{"a", pair[0].motion}, {"b", pair[1].motion}});
  ASSERT_TRUE(a.ok()) << a.error().what();
  for (const std::string& w : a->warnings) EXPECT_EQ(w.find("retargeted"), std::string::npos) << w;
}

// A root with one child: no waist, hands, feet or head to map.
Motion two_joint_motion() {
  Motion m;
  m.skeleton.add_joint("root", -1, Vec3(0.0, 1.0, 0.0), testing::kAllChannels);
  m.skeleton.add_joint("tip", 0, Vec3(0.0, 0.5, 0.0), testing::kRotationChannels);
  m.resize(3, false);
  return m;
}

TEST(Retarget, RefusesSkeletonsWithoutTheNeededParts) {
  const Motion tiny = two_joint_motion();
  const Skeleton& demo = demo_a().skeleton;
  auto m = retarget(tiny, find_body_map(tiny.skeleton), demo, find_body_map(demo));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what(), "cannot retarget: the source skeleton has no waist");
  m = retarget(demo_a(), find_body_map(demo), tiny.skeleton, find_body_map(tiny.skeleton));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what(), "cannot retarget: the reference skeleton has no waist");
  // A skeleton without a head: the demo's with the neck and head cut off.
  Skeleton headless;
  for (int j = 0; j < demo.joint_count(); ++j) {
    const int p = demo.parents[j];
    const std::string& name = demo.names[j];
    if (name.rfind("Neck", 0) == 0 || name == "Head") continue;
    headless.add_joint(name, p < 0 ? -1 : headless.find(demo.names[p]), demo.offsets[j],
                       demo.channels[j]);
  }
  m = retarget(demo_a(), find_body_map(demo), headless, find_body_map(headless));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what(), "cannot retarget: the reference skeleton has no head");
}

}  // namespace
}  // namespace kosei
