// Capture-glitch repair of the effector tracks (issue 12 item 6): it repairs the real glitches of
// the salsa lead and the start-up transients, cannot erase the movement of a limb that moves in a
// few per cent of the frames, repairs the same times in a slowed copy, and is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/analysis/effector_velocity.h"
#include "core/analysis/time_warp.h"
#include "core/base/quantile.h"
#include "core/base/demo_random.h"
#include "core/base/min_jerk.h"
#include "core/demo/demo.h"
#include "core/demo/skeleton.h"
#include "core/formats/bvh.h"
#include "core/session/analysis_json.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::load_shared_bvh;

constexpr BodyPart kFour[] = {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot,
                              BodyPart::RightFoot};

// The largest step |p(f) - p(f-1)| of `track` over frames first..last.
double largest_step(const std::vector<Vec3>& track, int first, int last) {
  double best = 0.0;
  for (int f = std::max(first, 1); f <= last; ++f)
    best = std::max(best, (track[f] - track[f - 1]).norm());
  return best;
}

// The `p`-th percentile of the step lengths of `track`.
double step_percentile(const std::vector<Vec3>& track, double p) {
  std::vector<double> steps;
  for (size_t f = 1; f < track.size(); ++f) steps.push_back((track[f] - track[f - 1]).norm());
  return quantile(steps, p / 100.0);
}

// A hand held still for `seconds` at `fps` with 0.5 mm of jitter, except for one minimum-jerk
// reach of 40 cm out (from 40% of the take, lasting `reach_s`) and back (from 60%).
std::vector<Vec3> still_hand_with_one_reach(double fps, double seconds, double reach_s) {
  DemoRandom random(12);
  const Vec3 rest(0.2, 0.1, 0.1), out(0.2, 0.3, 0.45);
  std::vector<Vec3> track;
  for (int f = 0; f < static_cast<int>(seconds * fps); ++f) {
    const double t = f / fps;
    const double reach =
        min_jerk((t - 0.4 * seconds) / reach_s) - min_jerk((t - 0.6 * seconds) / reach_s);
    const Vec3 jitter(random.normal(), random.normal(), random.normal());
    track.push_back(rest + reach * (out - rest) + 0.0005 * jitter);
  }
  return track;
}

TEST(GlitchRepair, ALimbStillNearlyAlwaysKeepsItsOneReach) {
  // Worst case for the scale: this limb is the whole body (glitch_scale() of it alone, its
  // jitter). The reach moves in 4% (120 Hz) and 6% (30 fps) of the frames.
  for (const double fps : {120.0, 30.0}) {
    std::vector<Vec3> track = still_hand_with_one_reach(fps, 10.0, 0.2);
    const std::vector<Vec3> captured = track;
    const double scale = glitch_scale(std::vector<std::vector<Vec3>>{track});
    // The reach stands far above this limb's own 95th percentile step: the earlier criterion (a
    // step above 6 times it) flattened it.
    const int frames = static_cast<int>(track.size());
    EXPECT_GT(largest_step(track, 0, frames - 1), 6.0 * step_percentile(track, 95.0)) << fps;
    EXPECT_TRUE(repair_glitches(track, scale, 6.0).empty()) << fps;
    EXPECT_EQ(track, captured) << fps;
    // The same track with a real glitch (a 10 cm spike at 25% of the take) is repaired there.
    std::vector<Vec3> spiked = captured;
    spiked[frames / 4].y() += 0.1;
    const std::vector<FrameInterval> found = repair_glitches(spiked, scale, 6.0);
    ASSERT_EQ(found.size(), 1u) << fps;
    EXPECT_EQ(found[0].first, frames / 4 - 1) << fps;
    EXPECT_EQ(found[0].last, frames / 4 + 1) << fps;
    EXPECT_LT((spiked[frames / 4] - captured[frames / 4]).norm(), 0.005) << fps;
  }
}

TEST(GlitchRepair, ARunAtTheEndIsHeldAndAnAllGlitchTrackIsLeftAlone) {
  std::vector<Vec3> track;
  for (int f = 0; f < 200; ++f) track.emplace_back(0.01 * f, 0.0, 0.0);
  const std::vector<Vec3> clean = track;
  for (int f = 197; f < 200; ++f) track[f].y() += 0.5 * (f - 196);  // flies off at the end
  const std::vector<FrameInterval> r = repair_glitches(track, 0.01, 6.0);
  ASSERT_EQ(r, (std::vector<FrameInterval>{{196, 199}}));
  for (int f = 0; f <= 196; ++f) EXPECT_EQ(track[f], clean[f]) << f;
  for (int f = 197; f < 200; ++f) EXPECT_EQ(track[f], clean[196]) << f;
  // Every step a jump: nothing good to repair from.
  std::vector<Vec3> wild;
  for (int f = 0; f < 20; ++f) wild.emplace_back(f % 2 == 0 ? 1.0 : -1.0, 0.0, 0.0);
  const std::vector<Vec3> kept = wild;
  EXPECT_EQ(find_glitches(wild, 0.01, 6.0), (std::vector<FrameInterval>{{0, 19}}));
  EXPECT_TRUE(repair_glitches(wild, 0.01, 6.0).empty());
  EXPECT_EQ(wild, kept);
}

TEST(GlitchRepair, OneEffectorsRepairDoesNotDependOnTheOthersAskedFor) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const Motion m = load_shared_bvh("cmu-salsa/60_10_scaled.bvh");
  const BodyMap map = find_body_map(m.skeleton);
  const EffectorVelocities all = effector_velocities(m, map, kFour);
  for (int e = 0; e < 4; ++e) {
    const EffectorVelocities alone = effector_velocities(m, map, std::span(kFour + e, 1));
    const int subset[] = {e};
    EXPECT_EQ(subset_speed(all, subset), alone.speed) << e;
    EXPECT_GT(alone.repaired_frames, 0) << e;
  }
}

// `m` with the joints of the left arm (the left hand's chain below the part it shares with the
// right hand's) held at their frame-`first` pose before it and their frame-`last` pose after it.
Motion freeze_left_arm_outside(const Motion& m, const BodyMap& map, int first, int last) {
  const std::vector<int>& left = map.chains[static_cast<int>(BodyPart::LeftHand)];
  const std::vector<int>& right = map.chains[static_cast<int>(BodyPart::RightHand)];
  Motion out = m;
  for (int j : left) {
    if (std::find(right.begin(), right.end(), j) != right.end()) continue;
    for (int f = 0; f < m.frame_count; ++f)
      out.rotation(f, j) = m.rotation(std::clamp(f, first, last), j);
  }
  return out;
}

TEST(GlitchRepair, AFrozenArmKeepsItsOneRealExcerpt) {
  const std::string file = "bandai-styles/wave-both-hands/dataset-2_wave-both-hands_normal_020.bvh";
  KOSEI_REQUIRE_FILE(testing::shared_data(file));
  const Motion m = load_shared_bvh(file);
  const BodyMap map = find_body_map(m.skeleton);
  // Frames 79-87 (30 fps) are one wave stroke of the left hand, from one stop to the next (8 cm
  // in 8 frames): the left arm moves in 4% of the frames, the rest of the body as captured.
  const int first = 79, last = 87;
  const Motion frozen = freeze_left_arm_outside(m, map, first, last);
  std::vector<Vec3> hand = body_frame_positions(frozen, map, map.joint(BodyPart::LeftHand));
  // The earlier criterion (a step above 6 times the track's own 95th percentile) flattened it.
  EXPECT_GT(largest_step(hand, first, last), 6.0 * step_percentile(hand, 95.0));
  // Kept with the body's scale...
  const EffectorVelocities v = effector_velocities(frozen, map, kFour);
  EXPECT_EQ(v.repaired_frames, 0);
  // ... and with the worst scale, the frozen hand's own (as if the whole body were still: 2 mm
  // per frame), even with half the factor: the stroke's largest jump then exceeds the limit (it
  // reaches 1.0 K S at K = 6) but is 0.43 of its longest step, under the 3/4 of condition (2).
  const std::vector<Vec3> captured = hand;
  const double own = glitch_scale(std::vector<std::vector<Vec3>>{hand});
  for (const double factor : {6.0, 3.0}) EXPECT_TRUE(repair_glitches(hand, own, factor).empty());
  EXPECT_EQ(hand, captured);
}

TEST(GlitchRepair, SalsaLeadGlitchesAndStartupTransientsAreRepaired) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const Motion m = load_shared_bvh("cmu-salsa/60_10_scaled.bvh");
  const BodyMap map = find_body_map(m.skeleton);
  // The start-up transient (hands 18 cm per frame), the root's glitch around 305-320 (the
  // heading jumps by -24, -15, -35 degrees at 315-317, the root turns by 57 degrees at 317) and
  // the one at 352-366.
  const EffectorVelocities v = effector_velocities(m, map, kFour);
  EXPECT_EQ(v.repaired, (std::vector<FrameInterval>{{0, 4}, {304, 320}, {351, 366}}));
  EXPECT_EQ(v.repaired_frames, 5 + 17 + 16);
  // The same repair on each limb's body-frame track, step by step.
  std::vector<std::vector<Vec3>> tracks;
  for (BodyPart part : kFour) tracks.push_back(body_frame_positions(m, map, map.joint(part)));
  const double scale = glitch_scale(tracks);
  for (int e = 0; e < 4; ++e) {
    std::vector<Vec3> track = tracks[e];
    repair_glitches(track, scale, 6.0);
    const double typical = step_percentile(tracks[e], 95.0);
    // Every limb jumps with the root (the left hand 14 cm at frame 317, the left foot 31 cm).
    EXPECT_GT(largest_step(tracks[e], 305, 320), 5.0 * typical) << e;
    EXPECT_LT(largest_step(track, 300, 330), 2.0 * typical) << e;
    // At 352-366 single steps of 4-6 cm stay: their jumps (0.5-1.0 K S) are below the limit.
    EXPECT_GT(largest_step(tracks[e], 350, 370), 5.0 * typical) << e;
    EXPECT_LT(largest_step(track, 350, 370), 4.0 * typical) << e;
    if (e >= 2) continue;
    EXPECT_GT(largest_step(tracks[e], 1, 4), 6.0 * typical) << e;  // the hands' start-up
    EXPECT_LT(largest_step(track, 1, 5), typical) << e;
  }
}

TEST(GlitchRepair, CleanMotionsHaveNoRepairedFrames) {
  for (const DemoPerformer& p : testing::cached_demo_pair()) {
    const BodyMap map = find_body_map(p.motion.skeleton);
    EXPECT_EQ(effector_velocities(p.motion, map, kFour).repaired_frames, 0) << p.name;
  }
  const std::string walk = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  KOSEI_REQUIRE_FILE(walk);
  for (const std::string& file : testing::shared_bvh_files()) {
    if (file.find("bandai-styles") == std::string::npos) continue;
    Result<Motion> m = load_bvh(file);
    ASSERT_TRUE(m.ok()) << m.error().what();
    const BodyMap map = find_body_map(m->skeleton);
    EXPECT_EQ(effector_velocities(*m, map, kFour).repaired_frames, 0) << file;
  }
}

// Whether frame time t (in frames of the original) lies within `tolerance` frames of `intervals`
// scaled by 1 / factor.
bool near_intervals(const std::vector<FrameInterval>& intervals, double factor, double t,
                    double tolerance) {
  for (const FrameInterval& i : intervals)
    if (t >= i.first / factor - tolerance && t <= i.last / factor + tolerance) return true;
  return false;
}

TEST(GlitchRepair, ASlowedCopyRepairsTheSameTimes) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const Motion m = load_shared_bvh("cmu-salsa/60_10_scaled.bvh");
  const BodyMap map = find_body_map(m.skeleton);
  const EffectorVelocities v = effector_velocities(m, map, kFour);
  ASSERT_GT(v.repaired_frames, 0);
  for (const double factor : {2.0, 3.0}) {
    const Motion slow = apply_time_warp(m, slow_down_warp(m.duration(), m.frame_time, factor));
    const EffectorVelocities s = effector_velocities(slow, map, kFour);
    // Every repaired frame of either lies within one original frame of the other's repairs, and
    // the repaired durations agree within a frame per interval.
    for (const FrameInterval& i : s.repaired)
      for (int f = i.first; f <= i.last; ++f)
        ASSERT_TRUE(near_intervals(v.repaired, 1.0, f / factor, 1.0)) << factor << " " << f;
    for (const FrameInterval& i : v.repaired)
      for (int f = i.first; f <= i.last; ++f)
        ASSERT_TRUE(near_intervals(s.repaired, factor, f, 1.0)) << factor << " " << f;
    const double seconds = v.repaired_frames * m.frame_time;
    const double slow_seconds = s.repaired_frames * m.frame_time / factor;
    EXPECT_NEAR(slow_seconds, seconds, static_cast<double>(v.repaired.size()) * m.frame_time)
        << factor;
  }
}

// The demo pair with performer B's left arm thrown 40 degrees out of its path for one frame.
std::vector<NamedMotion> demo_with_one_glitch(int frame) {
  const auto& pair = testing::cached_demo_pair();
  Motion b = pair[1].motion;
  b.rotation(frame, demo::LeftArm) =
      b.rotation(frame, demo::LeftArm) * quat_axis_angle(Axis::Z, deg_to_rad(40.0));
  return {{pair[0].name, pair[0].motion}, {pair[1].name, b}};
}

TEST(GlitchRepair, TheAnalysisReportsRepairedFramesInItsJsonAndWarnings) {
  auto r = analyse(demo_with_one_glitch(600));
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->performers[0].velocities.repaired_frames, 0);
  EXPECT_EQ(r->performers[1].velocities.repaired, (std::vector<FrameInterval>{{599, 601}}));
  const std::string expected = "performer-b: repaired 3 capture-glitch frames (frames 599-601)";
  EXPECT_NE(std::find(r->warnings.begin(), r->warnings.end(), expected), r->warnings.end());
  for (const std::string& w : r->warnings) EXPECT_EQ(w.find("performer-a"), std::string::npos) << w;
  const nlohmann::ordered_json j = analysis_json(*r);
  EXPECT_EQ(j["performers"][0]["repaired_frames"], 0);
  EXPECT_EQ(j["performers"][0]["repaired_intervals"], nlohmann::ordered_json::array());
  EXPECT_EQ(j["performers"][1]["repaired_frames"], 3);
  EXPECT_EQ(j["performers"][1]["repaired_intervals"],
            nlohmann::ordered_json::parse("[[599, 601]]"));
}

TEST(GlitchRepair, TheSalsaAnalysisWarnsOfTheLeadsGlitches) {
  const std::string a = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string b = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(a);
  KOSEI_REQUIRE_FILE(b);
  auto r = testing::analyse_salsa_pair();
  ASSERT_TRUE(r.ok()) << r.error().what();
  const std::vector<std::string> expected = {
      a + ": repaired 38 capture-glitch frames (frames 0-4, 304-320, 351-366)",
      b + ": repaired 5 capture-glitch frames (frames 0-4)"};
  for (const std::string& w : expected)
    EXPECT_NE(std::find(r->warnings.begin(), r->warnings.end(), w), r->warnings.end()) << w;
  const nlohmann::ordered_json j = analysis_json(*r);
  EXPECT_EQ(j["performers"][0]["repaired_frames"], 38);
  EXPECT_EQ(j["performers"][0]["repaired_intervals"],
            nlohmann::ordered_json::parse("[[0, 4], [304, 320], [351, 366]]"));
}

}  // namespace
}  // namespace kosei
