// Numerical corner cases of analysis and synthesis (issue 7, item 4): identical boundary poses,
// segments of one and two frames, antipodal quaternions, performers standing still, lengths 1:3,
// 30 Hz against 120 Hz, and performances of one or two frames. Every case is analysed and
// blended at several ratios (inside and outside [0, 1]) and through Synthesiser::update(), and
// must give finite motions with unit quaternions, an exact decomposition and every performer back
// at its own ratios; where refusing is right, the test says why and checks the message.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/demo/demo.h"
#include "core/demo/skeleton.h"
#include "core/formats/bvh.h"
#include "core/model/timebase.h"
#include "core/synthesis/synthesis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

constexpr double kExact = 1e-9;  // reconstruction and exactness, radians (and root, x height)

// The first `count` frames of `m`.
Motion first_frames(const Motion& m, int count) {
  Motion out = m;
  out.frame_count = count;
  out.rotations.resize(static_cast<size_t>(count) * m.joint_count());
  out.root_positions.resize(count);
  if (!out.translations.empty()) out.translations.resize(out.rotations.size());
  return out;
}

// The first 5 s (600 frames) of demo performer k: long enough for several segments, short enough
// for the many analyses here.
const Motion& demo(int k) {
  static const std::array<Motion, 2> cut = {
      first_frames(testing::cached_demo_pair()[0].motion, 600),
      first_frames(testing::cached_demo_pair()[1].motion, 600)};
  return cut[k];
}

// --- Checks ---

// Every value of `m` finite, every quaternion unit to 1e-9, and validate_motion() empty.
void expect_finite_unit(const Motion& m, const std::string& what) {
  ASSERT_GE(m.frame_count, 1) << what;
  EXPECT_EQ(problem_of(validate_motion(m)), "") << what;
  int bad = 0;
  for (const Quat& q : m.rotations)
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-9) ++bad;
  for (const Vec3& p : m.root_positions)
    if (!p.allFinite()) ++bad;
  for (const Vec3& p : m.translations)
    if (!p.allFinite()) ++bad;
  EXPECT_EQ(bad, 0) << what << ": non-finite or non-unit values";
}

// The largest rotation angle (radians) and root distance between two motions of equal size.
std::pair<double, double> difference(const Motion& a, const Motion& b) {
  if (a.frame_count != b.frame_count || a.rotations.size() != b.rotations.size())
    return {INFINITY, INFINITY};
  double angle = 0.0, root = 0.0;
  for (size_t i = 0; i < a.rotations.size(); ++i)
    angle = std::max(angle, quat_angle_between(a.rotations[i], b.rotations[i]));
  for (int f = 0; f < a.frame_count; ++f)
    root = std::max(root, (a.root_positions[f] - b.root_positions[f]).norm());
  return {angle, root};
}

bool bit_identical(const Motion& a, const Motion& b) {
  if (a.frame_count != b.frame_count || a.rotations.size() != b.rotations.size()) return false;
  for (size_t i = 0; i < a.rotations.size(); ++i)
    if (a.rotations[i].coeffs() != b.rotations[i].coeffs()) return false;
  return a.root_positions == b.root_positions && a.translations == b.translations;
}

double height_of(const Analysis& a) {
  const double h = testing::vertical_extent(a.performers[a.reference].motion);
  return h > 0.0 ? h : 1.0;
}

// The analysis is exact and blends soundly: every performer's decomposition reconstructs it,
// uniform ratios 0, 0.5, 1, 1.5 and -0.5 give finite unit motions, ratios 1 and 0 (all on
// performer 0, all on performer 1) give back that performer's prepared motion, and
// Synthesiser::update() from 0.5 to two extrapolated ratio sets gives the bits synthesise() gives.
void expect_sound(const Analysis& a, const std::string& what) {
  for (const PerformerAnalysis& p : a.performers) {
    EXPECT_LT(p.max_reconstruction_error_rad, kExact) << what << " " << p.name;
    EXPECT_EQ(problem_of(validate_motion(p.motion)), "") << what << " " << p.name;
  }
  auto shape = ratio_shape(a);
  ASSERT_TRUE(shape.ok()) << what << ": " << shape.error().what();
  const double height = height_of(a);
  for (double r : {0.0, 0.5, 1.0, 1.5, -0.5}) {
    auto m = synthesise(a, uniform_ratios(*shape, r, r, r));
    ASSERT_TRUE(m.ok()) << what << " ratio " << r << ": " << m.error().what();
    expect_finite_unit(*m, what + " ratio " + std::to_string(r));
    if (r != 0.0 && r != 1.0) continue;
    // Ratio 1 is all on performer 0, ratio 0 all on performer 1.
    const int k = r == 1.0 ? 0 : 1;
    ASSERT_EQ(uniform_ratios(*shape, r, r, r), performer_ratios(*shape, k));
    const auto [angle, root] = difference(*m, a.performers[k].motion);
    EXPECT_LE(angle, kExact) << what << " all on performer " << k;
    EXPECT_LE(root, kExact * height) << what << " all on performer " << k;
  }
  auto s = Synthesiser::create(a, uniform_ratios(*shape, 0.5, 0.5, 0.5));
  ASSERT_TRUE(s.ok()) << what << ": " << s.error().what();
  for (const BlendRatios& r :
       {uniform_ratios(*shape, 1.5, -0.5, 1.5), uniform_ratios(*shape, -0.5, 0.5, 1.0)}) {
    ASSERT_TRUE(s->update(r).ok()) << what;
    auto full = synthesise(a, r);
    ASSERT_TRUE(full.ok()) << what;
    EXPECT_TRUE(bit_identical(s->motion(), *full)) << what << ": update() differs";
    expect_finite_unit(s->motion(), what + " after update()");
  }
}

Result<Analysis> analyse(const Motion& a, const Motion& b, const AnalysisOptions& o = {}) {
  return analyse({{"a", a}, {"b", b}}, o);
}

// analyse() succeeds and the result is sound.
void expect_analysis_sound(const Motion& a, const Motion& b, const std::string& what,
                           const AnalysisOptions& o = {}) {
  auto r = analyse(a, b, o);
  ASSERT_TRUE(r.ok()) << what << ": " << r.error().what();
  expect_sound(*r, what);
}

// Replaces the body segmentation of a (non-per-part) analysis by explicit stop frames, one list
// per performer (all of one size: no dropped boundaries), and redoes the decompositions.
void set_boundaries(Analysis& a, const std::vector<std::vector<int>>& frames) {
  ASSERT_EQ(frames.size(), a.performers.size());
  ASSERT_TRUE(a.limbs.empty());
  a.body.performer_frames = frames;
  a.body.stop_frames = frames;
  a.body.boundaries.position.assign(frames[a.reference].begin(), frames[a.reference].end());
  a.max_reconstruction_error_rad = 0.0;
  for (size_t k = 0; k < frames.size(); ++k) {
    ASSERT_EQ(frames[k].size(), frames[0].size());
    PerformerAnalysis& p = a.performers[k];
    p.segment_frames = frames[k];
    p.part_segment_frames.fill(frames[k]);
    auto d = decompose(p.motion, p.map,
                       part_boundaries(p.motion.skeleton, p.map, p.part_segment_frames));
    ASSERT_TRUE(d.ok()) << d.error().what();
    p.decomposition = std::move(d.value());
    p.max_reconstruction_error_rad =
        difference(recompose(p.motion, p.decomposition), p.motion).first;
    a.max_reconstruction_error_rad =
        std::max(a.max_reconstruction_error_rad, p.max_reconstruction_error_rad);
  }
}

// --- Hand-built performances on the demo skeleton ---

double minimum_jerk(double u) {
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

// One segment of a hand-built performance: `frames` frames from the previous stop pose of the
// left arm to `to` (minimum jerk), plus, when `loop` > 0, a loop of that many radians away and
// back, so the hand never stops inside the segment. Every other joint holds the rest pose.
struct Move {
  int frames = 0;
  Quat to = Quat::Identity();
  double loop = 0.0;
};

// The performance of `moves` starting from the rest pose, at 120 Hz. Each segment ends exactly on
// its stop pose, and a segment that neither moves nor loops holds every frame bit for bit.
Motion performance(const std::vector<Move>& moves, std::vector<int>* stops = nullptr) {
  Motion m;
  m.skeleton = make_demo_skeleton({});
  int frames = 1;
  for (const Move& mv : moves) frames += mv.frames;
  m.resize(frames, false);
  Quat from = Quat::Identity();
  int f = 0;
  if (stops) stops->assign(1, 0);
  for (const Move& mv : moves) {
    for (int i = 1; i <= mv.frames; ++i) {
      const double s = minimum_jerk(static_cast<double>(i) / mv.frames);
      Quat q = mv.to;
      if (i < mv.frames && (mv.loop > 0.0 || quat_angle_between(from, mv.to) > 0.0)) {
        const Vec3 loop(std::sin(2.0 * kPi * s), 0.0, 1.0 - std::cos(2.0 * kPi * s));
        q = (quat_slerp_shortest(from, mv.to, s) * quat_exp(0.5 * mv.loop * loop)).normalized();
      }
      m.rotation(f + i, demo::LeftArm) = q;
    }
    f += mv.frames;
    if (stops) stops->push_back(f);
    from = mv.to;
  }
  return m;
}

Quat arm(double down_deg, double forward_deg) {
  return quat_axis_angle(Axis::Z, deg_to_rad(-down_deg)) *
         quat_axis_angle(Axis::Y, deg_to_rad(forward_deg));
}

// --- Identical boundary poses ---

TEST(NumericalCorners, SegmentsThatStartAndEndInTheSamePoseBlendWithoutNaN) {
  // A: raise, loop out and back to the same pose, hold frozen, lower, loop again at rest.
  // B: the same with other timings and loop sizes; its third segment is a frozen hold as well.
  std::vector<int> stops_a, stops_b;
  const Quat up = arm(-60, 10), up_b = arm(-50, 20);
  const Motion a = performance(
      {{120, up}, {150, up, 1.0}, {90, up}, {130, Quat::Identity()}, {140, Quat::Identity(), 0.8}},
      &stops_a);
  const Motion b = performance({{100, up_b},
                                {180, up_b, 0.6},
                                {70, up_b},
                                {160, Quat::Identity()},
                                {110, Quat::Identity(), 1.2}},
                               &stops_b);
  // The loops start and end in one pose bit for bit; the hold is frozen.
  EXPECT_EQ(a.rotation(stops_a[1], demo::LeftArm).coeffs(),
            a.rotation(stops_a[2], demo::LeftArm).coeffs());
  for (int f = stops_b[2]; f <= stops_b[3]; ++f)
    ASSERT_EQ(b.rotation(f, demo::LeftArm).coeffs(), up_b.coeffs()) << f;

  auto r = analyse(a, b);
  ASSERT_TRUE(r.ok()) << r.error().what();
  expect_sound(*r, "out and back, analysed");
  // The same at the stop frames the performances were built with: two segments whose stop poses
  // are identical (basic motion constant, style = the loop) and one frozen for both.
  set_boundaries(*r, {stops_a, stops_b});
  expect_sound(*r, "out and back, built stops");
  const Decomposition& d = r->performers[0].decomposition;
  EXPECT_EQ(d.keys[demo::LeftArm][1].rotation.coeffs(), d.keys[demo::LeftArm][2].rotation.coeffs());
}

TEST(NumericalCorners, APerformerFrozenBetweenTwoBoundariesWhileTheOtherMoves) {
  // Segment 1: A loops out and back, B stays frozen at its stop pose.
  std::vector<int> stops_a, stops_b;
  const Quat up = arm(-60, 10);
  const Motion a = performance({{120, up}, {150, up, 1.0}, {130, Quat::Identity()}}, &stops_a);
  const Motion b = performance({{110, up}, {150, up}, {140, Quat::Identity()}}, &stops_b);
  auto r = analyse(a, b);
  ASSERT_TRUE(r.ok()) << r.error().what();
  expect_sound(*r, "one frozen, analysed");
  set_boundaries(*r, {stops_a, stops_b});
  expect_sound(*r, "one frozen, built stops");
}

// --- Segments of one and two frames ---

TEST(NumericalCorners, SegmentsOfOneAndTwoFramesDecomposeAndBlendExactly) {
  auto r = analyse(demo(0), demo(1));
  ASSERT_TRUE(r.ok()) << r.error().what();
  const int last_a = r->performers[0].motion.frame_count - 1;
  const int last_b = r->performers[1].motion.frame_count - 1;
  // One- and two-frame segments at the start, in the middle and at the end, for both.
  set_boundaries(*r, {{0, 1, 3, 4, 200, 202, 203, 400, last_a - 2, last_a - 1, last_a},
                      {0, 2, 3, 5, 210, 211, 213, 420, last_b - 3, last_b - 1, last_b}});
  expect_sound(*r, "short segments");
}

TEST(NumericalCorners, ExtremeStopTimeRatiosPushSegmentsToTheirMinimumLength) {
  auto r = analyse(demo(0), demo(1));
  ASSERT_TRUE(r.ok()) << r.error().what();
  const int last_a = r->performers[0].motion.frame_count - 1;
  const int last_b = r->performers[1].motion.frame_count - 1;
  set_boundaries(*r, {{0, 2, 4, 150, 151, 350, last_a}, {0, 1, 3, 160, 162, 345, last_b}});
  expect_sound(*r, "minimum lengths");
  auto shape = ratio_shape(*r);
  ASSERT_TRUE(shape.ok());
  // Neighbouring stop times pulled as far apart as the weights allow, alternately to either side
  // (the forward and backward minimum-length rules both act), with the most extreme weights.
  BlendRatios ratios = uniform_ratios(*shape, 0.5, 0.5, 0.5);
  const int boundaries = shape->body_segments + 1;
  for (int b = 0; b < boundaries; ++b) {
    ratios.body.stop_time[b * 2] = b % 2 ? kMaxBlendWeight : kMinBlendWeight;
    ratios.body.stop_time[b * 2 + 1] = 1.0 - ratios.body.stop_time[b * 2];
    ratios.body.stop_pose[b * 2] = b % 2 ? kMinBlendWeight : kMaxBlendWeight;
    ratios.body.stop_pose[b * 2 + 1] = 1.0 - ratios.body.stop_pose[b * 2];
  }
  ratios.style_gain = kMaxStyleGain;
  auto s = Synthesiser::create(*r, ratios);
  ASSERT_TRUE(s.ok()) << s.error().what();
  expect_finite_unit(s->motion(), "extreme stop times");
  const std::vector<double>& e = s->boundary_frames(0);
  ASSERT_EQ(static_cast<int>(e.size()), boundaries);
  int at_minimum = 0;
  for (size_t b = 1; b < e.size(); ++b) {
    EXPECT_GE(e[b] - e[b - 1], 1.0) << b;
    at_minimum += e[b] - e[b - 1] == 1.0;
  }
  EXPECT_GE(at_minimum, 1) << "some segment must be pushed to one frame";
  EXPECT_EQ(e.back(), s->motion().frame_count - 1);
  // The same from the other side of every weight, through update().
  for (double& w : ratios.body.stop_time) w = 1.0 - w;
  ASSERT_TRUE(s->update(ratios).ok());
  expect_finite_unit(s->motion(), "extreme stop times, mirrored");
  auto full = synthesise(*r, ratios);
  ASSERT_TRUE(full.ok());
  EXPECT_TRUE(bit_identical(s->motion(), *full));
}

// --- Antipodal quaternions ---

// `m` with every rotation negated on the frames where flip(frame) is true (the same rotations).
Motion negated(Motion m, const std::function<bool(int)>& flip) {
  for (int f = 0; f < m.frame_count; ++f)
    if (flip(f))
      for (Quat& q : m.pose(f)) q.coeffs() = -q.coeffs();
  return m;
}

TEST(NumericalCorners, QAndMinusQInConsecutiveFramesAndBetweenPerformersChangeNothing) {
  const Motion& a = demo(0);
  const Motion& b = demo(1);
  auto plain = analyse(a, b);
  ASSERT_TRUE(plain.ok()) << plain.error().what();
  // A flips sign on every other frame; B stores every rotation as -q (so the performers differ in
  // sign at every even frame).
  auto flipped =
      analyse(negated(a, [](int f) { return f % 2 == 1; }), negated(b, [](int) { return true; }));
  ASSERT_TRUE(flipped.ok()) << flipped.error().what();
  expect_sound(*flipped, "antipodal signs");
  EXPECT_EQ(flipped->body.performer_frames, plain->body.performer_frames);
  auto shape = ratio_shape(*plain);
  ASSERT_TRUE(shape.ok());
  for (double r : {0.0, 0.5, 1.0, 1.5, -0.5}) {
    auto x = synthesise(*plain, uniform_ratios(*shape, r, r, r));
    auto y = synthesise(*flipped, uniform_ratios(*shape, r, r, r));
    ASSERT_TRUE(x.ok() && y.ok());
    const auto [angle, root] = difference(*x, *y);
    EXPECT_LT(angle, 1e-9) << "ratio " << r;
    EXPECT_LT(root, 1e-9) << "ratio " << r;
  }
}

TEST(NumericalCorners, StopPosesHalfATurnApartBlendToADefinedPose) {
  // B's head and right arm are turned by exactly 180 degrees from A's at every frame: the two
  // quaternions of each stop pose are orthogonal (dot 0), the slerp's ambiguous case.
  const Motion& a = demo(0);
  Motion b = a;
  const Quat half_y(0.0, 0.0, 1.0, 0.0), half_x(0.0, 1.0, 0.0, 0.0);
  for (int f = 0; f < b.frame_count; ++f) {
    b.rotation(f, demo::Head) = half_y * b.rotation(f, demo::Head);
    b.rotation(f, demo::RightArm) = b.rotation(f, demo::RightArm) * half_x;
  }
  auto r = analyse(a, b);
  ASSERT_TRUE(r.ok()) << r.error().what();
  expect_sound(*r, "half turn apart");
  auto shape = ratio_shape(*r);
  ASSERT_TRUE(shape.ok());
  auto m = synthesise(*r, uniform_ratios(*shape, 0.5, 0.5, 0.5));
  ASSERT_TRUE(m.ok());
  // Half way, the head (turned on the left: B's styles equal A's) is a quarter turn from both
  // performers on every frame; the right arm (turned on the right: B's styles are A's conjugated)
  // at every stop (equal stop times: the same frames).
  const std::vector<int>& stops = r->performers[0].segment_frames;
  ASSERT_EQ(stops, r->performers[1].segment_frames);
  for (int f = 0; f < m->frame_count; ++f)
    for (int j : {static_cast<int>(demo::Head), static_cast<int>(demo::RightArm)}) {
      if (j == demo::RightArm && std::find(stops.begin(), stops.end(), f) == stops.end()) continue;
      for (int k = 0; k < 2; ++k)
        ASSERT_NEAR(quat_angle_between(m->rotation(f, j), r->performers[k].motion.rotation(f, j)),
                    kPi / 2, 1e-9)
            << "frame " << f << " joint " << j << " performer " << k;
    }
}

TEST(NumericalCorners, SlerpBetweenOppositeRotationsIsDefined) {
  const Quat q = quat_axis_angle(Axis::X, 0.3);
  const Quat opposite = q * Quat(0.0, 0.0, 0.0, 1.0);  // 180 degrees about z from q
  for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0}) {
    const Quat s = quat_slerp_shortest(q, opposite, t);
    EXPECT_TRUE(s.coeffs().allFinite()) << t;
    EXPECT_NEAR(quat_angle_between(s, q), std::abs(std::remainder(t * kPi, 2 * kPi)), 1e-9) << t;
    const Quat antipode(-q.coeffs());
    EXPECT_LT(quat_angle_between(quat_slerp_shortest(q, antipode, t), q), 1e-12) << t;
    const Quat qs[] = {q, opposite}, anti[] = {q, antipode};
    const double w[] = {1.0 - t, t};
    EXPECT_TRUE(blend_rotations(qs, w).coeffs().allFinite()) << t;
    EXPECT_LT(quat_angle_between(blend_rotations(anti, w), q), 1e-12) << t;
    const Quat basic = basic_rotation(q, opposite, std::clamp(t, 0.0, 1.0));
    EXPECT_TRUE(basic.coeffs().allFinite()) << t;
  }
  // The heading split of a half turn about a horizontal axis (no defined twist) is finite.
  const HeadingTilt h = split_heading(Quat(0.0, 1.0, 0.0, 0.0), 0.25);
  EXPECT_EQ(h.heading, 0.25);
  EXPECT_TRUE(h.tilt.coeffs().allFinite());
}

// --- Standing still ---

// Every frame of `m` equal to its frame `frame`, bit for bit.
Motion frozen(Motion m, int frame) {
  const std::vector<Quat> pose(m.pose(frame).begin(), m.pose(frame).end());
  const Vec3 root = m.root_positions[frame];
  for (int f = 0; f < m.frame_count; ++f) {
    std::copy(pose.begin(), pose.end(), m.pose(f).begin());
    m.root_positions[f] = root;
  }
  return m;
}

TEST(NumericalCorners, APerformerStandingStillAgainstAMovingOne) {
  const Motion& a = demo(0);
  const Motion& b = demo(1);
  expect_analysis_sound(frozen(a, 0), b, "still against moving");
  expect_analysis_sound(a, frozen(b, 300), "moving against still");
}

TEST(NumericalCorners, BothPerformersStandingStill) {
  const Motion& a = demo(0);
  const Motion& b = demo(1);
  auto r = analyse(frozen(a, 0), frozen(b, 0));
  ASSERT_TRUE(r.ok()) << r.error().what();
  expect_sound(*r, "both still");
  for (double v : r->body.speed_curve) EXPECT_EQ(v, 0.0);
  // Nothing moves, so there is nothing to segment: one segment from the first frame to the last.
  EXPECT_EQ(r->performers[0].segment_frames, (std::vector<int>{0, a.frame_count - 1}));
  // Both still and identical; and per part, where every limb's speed is zero.
  expect_analysis_sound(frozen(a, 0), frozen(a, 0), "both still, identical");
  AnalysisOptions per_part;
  per_part.per_part = true;
  expect_analysis_sound(frozen(a, 0), frozen(b, 0), "both still, per part", per_part);
}

// --- Very different lengths and frame rates ---

// The same choreography danced `factor` times faster (fewer frames at the same frame rate).
Motion faster(const Motion& m, double factor) {
  Motion out = resample(m, m.fps() / factor);
  out.frame_time = m.frame_time;
  return out;
}

TEST(NumericalCorners, PerformancesOfLengthsOneToThree) {
  const Motion& a = demo(0);
  const Motion& b = demo(1);
  const Motion short_a = faster(a, 3.0);
  ASSERT_NEAR(short_a.frame_count * 3.0, a.frame_count, 3.0);
  expect_analysis_sound(short_a, a, "1:3, same dancer");
  expect_analysis_sound(a, short_a, "3:1, same dancer");
  expect_analysis_sound(short_a, b, "1:3, other dancer");
}

TEST(NumericalCorners, ThirtyHertzAgainstOneHundredTwentyHertz) {
  DemoOptions slow;
  slow.fps = 30.0;
  const auto pair30 = generate_demo_pair(slow);
  const Motion a30 = first_frames(pair30[0].motion, 150), b30 = first_frames(pair30[1].motion, 150);
  auto r = analyse(a30, demo(1));
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->fps, 30.0);
  EXPECT_EQ(r->performers[1].motion.frame_count, 150);  // 599 / 120 s at 30 Hz
  expect_sound(*r, "30 Hz reference against 120 Hz");
  r = analyse(demo(0), b30);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->fps, 120.0);
  EXPECT_EQ(r->performers[1].motion.frame_count, 597);  // 149 / 30 s at 120 Hz
  expect_sound(*r, "120 Hz reference against 30 Hz");
}

TEST(NumericalCorners, BandaiWalksAtThirtyHertzAgainstAOneHundredTwentyHertzResampling) {
  const std::string normal = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  const std::string feminine =
      testing::shared_data("bandai-styles/dataset-2_walk_feminine_001.bvh");
  KOSEI_REQUIRE_FILE(normal);
  KOSEI_REQUIRE_FILE(feminine);
  auto a = load_bvh(normal);
  auto b = load_bvh(feminine);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->fps(), 30.0);
  const Motion b120 = resample(*b, 120.0);
  expect_analysis_sound(*a, b120, "bandai 30 Hz against 120 Hz");
  expect_analysis_sound(b120, *a, "bandai 120 Hz against 30 Hz");
  expect_analysis_sound(*a, resample(*a, 120.0), "bandai against itself at 120 Hz");
}

// --- Performances of one and two frames ---

TEST(NumericalCorners, OneFramePerformancesAreRefusedWithAClearMessage) {
  // One frame has no velocity and no duration: nothing to align or segment.
  const Motion& a = demo(0);
  auto r = analyse(a, first_frames(a, 1));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "b: needs at least two frames");
  r = analyse(first_frames(a, 1), first_frames(a, 1));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "a: needs at least two frames");
}

TEST(NumericalCorners, TwoFramePerformancesAnalyseAndBlend) {
  const Motion& a = demo(0);
  const Motion& b = demo(1);
  expect_analysis_sound(first_frames(a, 2), first_frames(b, 2), "two frames each");
  expect_analysis_sound(a, first_frames(b, 2), "long against two frames");
  expect_analysis_sound(first_frames(a, 2), b, "two frames against long");
  expect_analysis_sound(first_frames(a, 3), first_frames(b, 5), "three against five frames");
  AnalysisOptions per_part;
  per_part.per_part = true;
  expect_analysis_sound(first_frames(a, 2), first_frames(b, 2), "two frames, per part", per_part);
}

}  // namespace
}  // namespace kosei
