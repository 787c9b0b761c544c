// Continuity of the exported blend in its ratios (core/contacts/blend_cleanup.h,
// core/synthesis/synthesis.h): on the salsa pair (follower mirrored), the Bandai walks and the demo
// pair, the blend at every ratio 1 (or 0) and at 1 - eps (eps) differ by a displacement that goes
// to zero with eps, for each aspect alone and all three together, with and without the foot
// clean-up; a ratio on one performer gives that performer back with the clean-up on, and the
// clean-up is whole from kCleanupFadeDistance away from every performer.
#include "core/contacts/blend_cleanup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/formats/bvh.h"
#include "core/model/motion_height.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// An analysis, its performers' contacts and the reference's standing height, made once.
struct Case {
  Analysis analysis;
  std::vector<GroundContacts> contacts;
  double height = 0.0;
};

std::vector<std::string> case_files(const std::string& name) {
  if (name == "salsa") return {"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"};
  if (name == "walks")
    return {"bandai-styles/dataset-2_walk_normal_001.bvh",
            "bandai-styles/dataset-2_walk_feminine_001.bvh"};
  return {};
}

const Case& analysed(const std::string& name) {
  static std::map<std::string, Case> cases;
  if (auto it = cases.find(name); it != cases.end()) return it->second;
  std::vector<NamedMotion> in;
  AnalysisOptions o;
  if (name == "demo" || name == "demo per part") {
    const auto& pair = testing::cached_demo_pair();
    in = {{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}};
    o.per_part = name == "demo per part";
  } else {
    for (const std::string& f : case_files(name))
      in.push_back({f, load_bvh(testing::shared_data(f)).value()});
    if (name == "salsa") o.mirrored = {1};  // the follower mirrors the leader
  }
  Case c{analyse(std::move(in), o).value(), {}, 0.0};
  c.contacts = performer_contacts(c.analysis).value();
  const PerformerAnalysis& ref = c.analysis.performers[static_cast<size_t>(c.analysis.reference)];
  c.height = motion_height(ref.motion, ref.map);
  return cases.emplace(name, std::move(c)).first->second;
}

// Skips (or fails in CI) when a case's data is missing.
#define REQUIRE_CASE(name)                                                                     \
  do {                                                                                         \
    for (const std::string& f : case_files(name)) KOSEI_REQUIRE_FILE(testing::shared_data(f)); \
  } while (0)

enum class Aspect { StopTime, StopPose, Style, All };
constexpr Aspect kAspects[] = {Aspect::StopTime, Aspect::StopPose, Aspect::Style, Aspect::All};

const char* aspect_name(Aspect a) {
  switch (a) {
    case Aspect::StopTime:
      return "stop time";
    case Aspect::StopPose:
      return "stop pose";
    case Aspect::Style:
      return "style";
    case Aspect::All:
      return "all";
  }
  return "";
}

// Every ratio of performer A at `end`, those of `aspect` at r instead.
BlendRatios ratios_near(const Case& c, Aspect aspect, double end, double r) {
  const RatioShape shape = ratio_shape(c.analysis).value();
  auto pick = [&](Aspect a) { return aspect == a || aspect == Aspect::All ? r : end; };
  return uniform_ratios(shape, pick(Aspect::StopTime), pick(Aspect::StopPose), pick(Aspect::Style));
}

// The exported blend: the synthesis, cleaned by clean_blend() when `cleanup`.
Motion exported(const Case& c, const BlendRatios& r, bool cleanup) {
  const Synthesiser s = Synthesiser::create(c.analysis, r).value();
  if (!cleanup) return s.motion();
  return clean_blend(c.analysis, s, c.contacts).value().motion;
}

// The largest distance between the world positions of the same joint on the same frame (frames
// both motions have), in units of the case's standing height.
double displacement(const Case& c, const Motion& a, const Motion& b) {
  double d = 0.0;
  for (int f = 0; f < std::min(a.frame_count, b.frame_count); ++f) {
    const std::vector<Vec3> pa = world_positions(a, f), pb = world_positions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) d = std::max(d, (pa[j] - pb[j]).norm());
  }
  return d / c.height;
}

// Both ends (every ratio 1, every ratio 0) against eps away, per aspect, with and without the
// clean-up: the displacement at eps = 1e-4 is below `bound` (standing heights), and from one eps
// to the next smaller it shrinks at least about in proportion (at most twice the linear rate:
// a jump at the end would leave it where it is).
void expect_continuous_ends(const std::string& name, double bound) {
  const Case& c = analysed(name);
  const double steps[] = {1e-2, 1e-3, 1e-4, 1e-6};
  for (double end : {1.0, 0.0})
    for (bool cleanup : {false, true})
      for (Aspect aspect : kAspects) {
        const std::string what = name + " at " + std::to_string(static_cast<int>(end)) + ", " +
                                 aspect_name(aspect) + (cleanup ? ", cleaned" : ", raw");
        SCOPED_TRACE(what);
        const Motion at_end = exported(c, ratios_near(c, aspect, end, end), cleanup);
        std::printf("%-34s", what.c_str());
        double previous = -1.0, previous_eps = 0.0;
        for (double eps : steps) {
          const Motion m =
              exported(c, ratios_near(c, aspect, end, end == 1.0 ? 1.0 - eps : eps), cleanup);
          // The end's frame may come or go (the last boundary is real: synthesis.h).
          EXPECT_LE(std::abs(m.frame_count - at_end.frame_count), 1) << "eps " << eps;
          const double d = displacement(c, at_end, m);
          std::printf("  %g: %.5f%%", eps, 100.0 * d);
          if (eps == 1e-4) {
            EXPECT_LT(d, bound);
          }
          if (previous >= 0.0) {
            EXPECT_LE(d, 2.0 * eps / previous_eps * previous + 1e-12) << eps;
          }
          previous = d;
          previous_eps = eps;
        }
        std::printf("\n");
      }
}

TEST(BlendContinuity, SalsaPairLeavesBothEndsContinuously) {
  REQUIRE_CASE("salsa");
  // 0.14% at 1e-4 for the stop times: the salsa blend moves 14 standing heights per unit of the
  // stop-time ratio near the ends (linearly: it is continuous), because the dancers' stop times
  // differ by up to 0.3 s around the fast hand movements of the segmentation's ~17 boundaries.
  expect_continuous_ends("salsa", 1.5e-3);
}

TEST(BlendContinuity, BandaiWalksLeaveBothEndsContinuously) {
  REQUIRE_CASE("walks");
  // 0.14% at 1e-4 for the stop poses: the walks' blend moves 14 standing heights per unit of the
  // stop-pose ratio near the ends (linearly: it is continuous), because the second walk's floor
  // alignment turns its static joint_Root by 172 degrees while its Hips carry the walk, and the
  // two are blended separately. That slope is the blend's, not a jump.
  expect_continuous_ends("walks", 1.5e-3);
}

TEST(BlendContinuity, DemoPairLeavesBothEndsContinuously) {
  expect_continuous_ends("demo", 1e-3);
}

TEST(BlendContinuity, DemoPairPerPartLeavesBothEndsContinuously) {
  expect_continuous_ends("demo per part", 1e-3);
}

// True when a and b hold the same bits.
bool same_motion(const Motion& a, const Motion& b) {
  if (a.frame_count != b.frame_count || a.root_positions != b.root_positions ||
      a.translations != b.translations)
    return false;
  for (size_t i = 0; i < a.rotations.size(); ++i)
    if (a.rotations[i].coeffs() != b.rotations[i].coeffs()) return false;
  return true;
}

// The decided end: every ratio on performer k exports k's prepared motion, the clean-up on.
void expect_performers_back(const std::string& name) {
  const Case& c = analysed(name);
  const RatioShape shape = ratio_shape(c.analysis).value();
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(name + " performer " + std::to_string(k));
    const BlendRatios r = performer_ratios(shape, k);
    EXPECT_EQ(blend_distance_from_performer(r), 0.0);
    EXPECT_EQ(blend_cleanup_strength(r), 0.0);
    const Synthesiser s = Synthesiser::create(c.analysis, r).value();
    const CleanedBlend cleaned = clean_blend(c.analysis, s, c.contacts).value();
    EXPECT_TRUE(same_motion(cleaned.motion, s.motion()));
    EXPECT_EQ(cleaned.stats.frames_changed, 0);
    // Its contacts are still the blend's: the performer's own.
    for (int side = 0; side < 2; ++side)
      EXPECT_EQ(cleaned.contacts.feet[side].planted,
                c.contacts[static_cast<size_t>(k)].feet[side].planted);
    // The prepared motion's joint rotations and root (on its own skeleton: the blend has the
    // reference's offsets, so world positions of the other performer differ by its bones' rest
    // directions).
    const Motion& prepared = c.analysis.performers[static_cast<size_t>(k)].motion;
    ASSERT_EQ(cleaned.motion.frame_count, prepared.frame_count);
    double angle = 0.0, root = 0.0;
    for (size_t i = 0; i < prepared.rotations.size(); ++i)
      angle =
          std::max(angle, quat_angle_between(prepared.rotations[i], cleaned.motion.rotations[i]));
    for (int f = 0; f < prepared.frame_count; ++f)
      root = std::max(root, (prepared.root_positions[f] - cleaned.motion.root_positions[f]).norm());
    EXPECT_LT(angle, 1e-12);
    EXPECT_LT(root, 1e-12 * c.height);
  }
}

TEST(BlendContinuity, EveryRatioOnAPerformerGivesItBackWithTheCleanUpOn) {
  expect_performers_back("demo");
  REQUIRE_CASE("salsa");
  expect_performers_back("salsa");
  REQUIRE_CASE("walks");
  expect_performers_back("walks");
}

// Away from the performers the clean-up is whole: clean_blend() is clean_foot_contacts() with the
// default options, bit for bit.
TEST(BlendContinuity, TheCleanUpIsWholeFromTheFadeDistanceOn) {
  REQUIRE_CASE("salsa");
  const Case& c = analysed("salsa");
  const RatioShape shape = ratio_shape(c.analysis).value();
  const BodyMap& map = c.analysis.performers[static_cast<size_t>(c.analysis.reference)].map;
  for (const BlendRatios& r :
       {uniform_ratios(shape, 0.95, 0.95, 0.95), uniform_ratios(shape, 0.5, 0.5, 0.5),
        uniform_ratios(shape, 0.02, 0.3, 0.7), style_transfer(shape, 0, 1)}) {
    EXPECT_EQ(blend_cleanup_strength(r), 1.0);
    const Synthesiser s = Synthesiser::create(c.analysis, r).value();
    const CleanedBlend cleaned = clean_blend(c.analysis, s, c.contacts).value();
    Motion full = s.motion();
    ASSERT_TRUE(clean_foot_contacts(full, map, cleaned.contacts).ok());
    EXPECT_TRUE(same_motion(cleaned.motion, full));
    EXPECT_GT(cleaned.stats.frames_changed, 0);
  }
}

// Between, the clean-up's own change of the blend (cleaned against raw, same ratios) grows
// continuously from nothing at the performer to the whole clean-up at the fade distance.
TEST(BlendContinuity, TheCleanUpFadesInAsTheBlendLeavesAPerformer) {
  REQUIRE_CASE("salsa");
  const Case& c = analysed("salsa");
  const BodyMap& map = c.analysis.performers[static_cast<size_t>(c.analysis.reference)].map;
  double previous = 0.0;
  for (double d : {1e-6, 1e-4, 1e-3, 1e-2, 0.02, 0.035, 0.05}) {
    SCOPED_TRACE("distance " + std::to_string(d));
    const BlendRatios r = ratios_near(c, Aspect::All, 1.0, 1.0 - d);
    EXPECT_NEAR(blend_distance_from_performer(r), d, 1e-12);
    const double strength = blend_cleanup_strength(r);
    const Synthesiser s = Synthesiser::create(c.analysis, r).value();
    const CleanedBlend cleaned = clean_blend(c.analysis, s, c.contacts).value();
    Motion full = s.motion();
    ASSERT_TRUE(clean_foot_contacts(full, map, cleaned.contacts).ok());
    const double share = displacement(c, s.motion(), cleaned.motion);
    const double whole = displacement(c, s.motion(), full);
    std::printf("salsa 1 - %g: strength %.6f, clean-up moves %.5f%% of %.5f%%\n", d, strength,
                100.0 * share, 100.0 * whole);
    // Partial rotations move a chain by at most about their share of the whole rotation's move.
    EXPECT_LE(share, 1.1 * strength * whole + 1e-12);
    EXPECT_GE(share, previous);
    previous = share;
  }
  EXPECT_GT(previous, 0.01);  // the whole clean-up moves the salsa blend's joints by centimetres
}

TEST(BlendContinuity, DistanceFromAPerformerCountsOnlyWeightsThatMoveTheBlend) {
  const Case& c = analysed("demo per part");
  const RatioShape shape = ratio_shape(c.analysis).value();
  BlendRatios r = performer_ratios(shape, 1);
  EXPECT_EQ(blend_distance_from_performer(r), 0.0);
  // Boundary 0's stop time and a limb's last stop time have no effect (blend_ratios.h).
  r.body.stop_time[0] = 0.5;
  r.body.stop_time[1] = 0.5;
  r.limbs[0].stop_time[r.limbs[0].stop_time.size() - 2] = 0.5;
  r.limbs[0].stop_time.back() = 0.5;
  EXPECT_EQ(blend_distance_from_performer(r), 0.0);
  // Any other weight counts, in any list; so does the style gain.
  BlendRatios limb = r;
  limb.limbs[1].style[0] = 0.01;
  limb.limbs[1].style[1] = 0.99;
  EXPECT_NEAR(blend_distance_from_performer(limb), 0.01, 1e-15);
  BlendRatios last = r;
  last.body.stop_time[last.body.stop_time.size() - 2] = 0.03;
  last.body.stop_time.back() = 0.97;
  EXPECT_NEAR(blend_distance_from_performer(last), 0.03, 1e-15);
  BlendRatios gain = r;
  gain.style_gain = 1.02;
  EXPECT_NEAR(blend_distance_from_performer(gain), 0.02, 1e-15);
  // Extrapolation beyond a performer is as far from it as the same weight short of it.
  const BlendRatios beyond = uniform_ratios(shape, -0.04, 0.0, 0.0);
  EXPECT_NEAR(blend_distance_from_performer(beyond), 0.04, 1e-15);
  // Style transfer is as far from both as ratios go; the even blend half-way.
  EXPECT_EQ(blend_distance_from_performer(style_transfer(shape, 0, 1)), 1.0);
  EXPECT_EQ(blend_distance_from_performer(uniform_ratios(shape, 0.5, 0.5, 0.5)), 0.5);
  // The strength: 0 at a performer, smooth, whole from the fade distance on.
  EXPECT_NEAR(blend_cleanup_strength(uniform_ratios(shape, 0.0, 0.0, 0.5 * kCleanupFadeDistance)),
              0.5, 1e-12);
  EXPECT_EQ(blend_cleanup_strength(uniform_ratios(shape, 0.0, 0.0, kCleanupFadeDistance)), 1.0);
}

}  // namespace
}  // namespace kosei
