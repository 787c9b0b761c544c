// Synthesis (section 4.4): blending analysed performers by stop time, stop pose and style.
// Validity first, then the blending formulas, then the properties on real capture and the demo
// pair: exact at both ends, continuous, monotone in between, extrapolation, style gain, style
// transfer, per-part ratios, three performers, and the incremental path against the pure one.
#include "core/synthesis/synthesis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "core/formats/motion_io.h"
#include "core/model/timebase.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::max_displacement;

constexpr const char* kSalsaA = "cmu-salsa/60_10_scaled.bvh";
constexpr const char* kSalsaB = "cmu-salsa/61_10_scaled.bvh";

// --- Fixtures: each analysis is computed once per test run (about 0.2 s each). ---

std::optional<Analysis> analyse_salsa(bool per_part) {
  auto a = load_bvh(testing::shared_data(kSalsaA));
  auto b = load_bvh(testing::shared_data(kSalsaB));
  if (!a.ok() || !b.ok()) return std::nullopt;
  AnalysisOptions o;
  o.mirrored = {1};  // the follower mirrors the leader
  o.per_part = per_part;
  auto r = analyse({{kSalsaA, *a}, {kSalsaB, *b}}, o);
  EXPECT_TRUE(r.ok()) << r.error().what();
  if (!r.ok()) return std::nullopt;
  return std::move(r.value());
}

const Analysis& salsa() {
  static const std::optional<Analysis> a = analyse_salsa(false);
  return *a;
}

const Analysis& salsa_per_part() {
  static const std::optional<Analysis> a = analyse_salsa(true);
  return *a;
}

Analysis analyse_demo(bool per_part) {
  auto pair = generate_demo_pair();
  AnalysisOptions o;
  o.per_part = per_part;
  auto r = analyse({{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}}, o);
  EXPECT_TRUE(r.ok()) << r.error().what();
  return std::move(r.value());
}

const Analysis& demo() {
  static const Analysis a = analyse_demo(false);
  return a;
}

const Analysis& demo_per_part() {
  static const Analysis a = analyse_demo(true);
  return a;
}

// Skips (locally) or fails (CI) a test on the salsa pair when the files are missing.
#define REQUIRE_SALSA()                                \
  do {                                                 \
    KOSEI_REQUIRE_FILE(testing::shared_data(kSalsaA)); \
    KOSEI_REQUIRE_FILE(testing::shared_data(kSalsaB)); \
  } while (0)

RatioShape shape_of(const Analysis& a) {
  auto s = ratio_shape(a);
  EXPECT_TRUE(s.ok()) << s.error().what();
  return s.ok() ? *s : RatioShape{};
}

Motion blend(const Analysis& a, const BlendRatios& r) {
  auto m = synthesise(a, r);
  EXPECT_TRUE(m.ok()) << m.error().what();
  return m.ok() ? std::move(m.value()) : Motion{};
}

Motion blend(const Analysis& a, double r) {
  return blend(a, uniform_ratios(shape_of(a), r, r, r));
}

// --- Measures ---

struct Difference {
  double angle = 0.0;  // largest joint rotation difference, radians
  double root = 0.0;   // largest root position difference
};

Difference difference(const Motion& a, const Motion& b) {
  Difference d;
  if (a.frame_count != b.frame_count || a.joint_count() != b.joint_count())
    return {INFINITY, INFINITY};
  for (size_t i = 0; i < a.rotations.size(); ++i)
    d.angle = std::max(d.angle, quat_angle_between(a.rotations[i], b.rotations[i]));
  for (int f = 0; f < a.frame_count; ++f)
    d.root = std::max(d.root, (a.root_positions[f] - b.root_positions[f]).norm());
  return d;
}

bool bit_identical(const Motion& a, const Motion& b) {
  if (a.frame_count != b.frame_count || a.rotations.size() != b.rotations.size()) return false;
  for (size_t i = 0; i < a.rotations.size(); ++i)
    if (a.rotations[i].coeffs() != b.rotations[i].coeffs()) return false;
  for (int f = 0; f < a.frame_count; ++f)
    if (a.root_positions[f] != b.root_positions[f]) return false;
  return a.translations == b.translations;
}

// The largest frame-to-frame rotation change of joint j over frames [first, last].
double max_step(const Motion& m, int j, int first = 1, int last = -1) {
  if (last < 0) last = m.frame_count - 1;
  double s = 0.0;
  for (int f = std::max(first, 1); f <= std::min(last, m.frame_count - 1); ++f)
    s = std::max(s, quat_angle_between(m.rotation(f - 1, j), m.rotation(f, j)));
  return s;
}

double skeleton_height_of(const Analysis& a) {
  const PerformerAnalysis& p = a.performers[a.reference];
  return skeleton_height(p.motion.skeleton, p.map);
}

// The mean joint rotation difference between x and y compared segment by segment in normalised
// time: segment s of x (between its boundaries ex[s], ex[s+1]) against segment s of y, at 16
// points per segment. Boundary frames are real; poses between frames by sample_pose().
double segment_distance(const Motion& x, const std::vector<double>& ex, const Motion& y,
                        const std::vector<double>& ey) {
  std::vector<Quat> px, py;
  Vec3 rx, ry;
  double sum = 0.0;
  int n = 0;
  for (size_t s = 0; s + 1 < ex.size(); ++s)
    for (int i = 0; i < 16; ++i) {
      const double u = i / 16.0;
      sample_pose(x, (ex[s] + u * (ex[s + 1] - ex[s])) * x.frame_time, px, rx);
      sample_pose(y, (ey[s] + u * (ey[s + 1] - ey[s])) * y.frame_time, py, ry);
      for (size_t j = 0; j < px.size(); ++j) sum += quat_angle_between(px[j], py[j]);
      n += static_cast<int>(px.size());
    }
  return sum / n;
}

// A performer's body boundary frames in the synthesiser's correspondence.
std::vector<double> performer_frames(const Synthesiser& s, int k) {
  const CorrespondingBoundaries& c = s.setup().lists[0];
  std::vector<double> out;
  for (int b = 0; b < c.boundary_count(); ++b) out.push_back(c.frames[b * c.performers + k]);
  return out;
}

Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// --- Validity ---

TEST(SynthesisValidity, RefusesRatiosThatDoNotFitTheAnalysis) {
  const Analysis& a = demo();
  const RatioShape shape = shape_of(a);
  ASSERT_GE(shape.body_segments, 5);

  BlendRatios r = uniform_ratios(shape, 0.5, 0.5, 0.5);
  r.body.style.pop_back();
  auto m = synthesise(a, r);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().what().find("body style"), std::string::npos) << m.error().what();

  r = uniform_ratios(shape, 0.5, 0.5, 0.5);
  r.body.stop_pose[6] = 0.7;  // boundary 3 now sums to 1.2
  m = synthesise(a, r);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what(), "body stop_pose 3: weights sum to 1.2, not 1");

  r = uniform_ratios(shape, 0.5, 0.5, 0.5);
  r.body.stop_time[2] = NAN;
  EXPECT_FALSE(synthesise(a, r).ok());
  r = uniform_ratios(shape, 3.0, 0.5, 0.5);  // {3, -2}: beyond the exaggeration bounds
  m = synthesise(a, r);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().what().find("weight 3 is not a number in [-1, 2]"), std::string::npos);

  r = uniform_ratios(shape, 0.5, 0.5, 0.5);
  r.style_gain = -0.1;
  EXPECT_FALSE(synthesise(a, r).ok());
  r.style_gain = INFINITY;
  EXPECT_FALSE(synthesise(a, r).ok());

  RatioShape three = shape;
  three.performers = 3;
  m = synthesise(a, uniform_ratios(three, 0.5, 0.5, 0.5));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().what(), "the ratios are for 3 performers, the analysis has 2");

  RatioShape limbs = shape;
  limbs.limb_segments = {3, 3, 3, 3};
  m = synthesise(a, uniform_ratios(limbs, 0.5, 0.5, 0.5));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().what().find("not in per-part mode"), std::string::npos);

  // A refused update leaves the synthesiser as it was.
  auto s = Synthesiser::create(a, uniform_ratios(shape, 0.5, 0.5, 0.5));
  ASSERT_TRUE(s.ok());
  const Motion before = s->motion();
  r = uniform_ratios(shape, 0.2, 0.2, 0.2);
  r.body.style[0] = 5.0;
  EXPECT_FALSE(s->update(r).ok());
  EXPECT_TRUE(bit_identical(before, s->motion()));
  EXPECT_EQ(s->ratios(), uniform_ratios(shape, 0.5, 0.5, 0.5));
}

TEST(SynthesisValidity, RatioPresetsHaveTheAnalysisShape) {
  const RatioShape shape{2, 4, {3, 5, 2, 6}};
  for (const BlendRatios& r : {uniform_ratios(shape, 0.3, 0.6, 0.9), performer_ratios(shape, 1),
                               style_transfer(shape, 0, 1)}) {
    EXPECT_EQ(problem_of(validate_ratios(r, shape)), "");
    EXPECT_EQ(ratio_shape_of(r), shape);
  }
  const BlendRatios t = style_transfer(shape, 0, 1);
  EXPECT_EQ(t.body.stop_time[0], 0.0);
  EXPECT_EQ(t.body.stop_time[1], 1.0);
  EXPECT_EQ(t.limbs[3].style[0], 1.0);
  EXPECT_EQ(t.limbs[3].style[1], 0.0);
  const std::vector<double> two = performer_weights(2, 0.8);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], 0.8);
  EXPECT_DOUBLE_EQ(two[1], 0.2);
  EXPECT_EQ(performer_weights(3, 0.5), (std::vector<double>{0.5, 0.25, 0.25}));
}

// --- Blending formulas ---

TEST(BlendRotations, TwoWeightsAreSlerpOnTheShorterArcIncludingExtrapolation) {
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Quat a = random_rotation(rng), b = random_rotation(rng);
    for (double t : {-0.5, 0.0, 0.25, 0.5, 0.8, 1.0, 1.5}) {
      const std::array<Quat, 2> q{a, b};
      const std::array<double, 2> w{1.0 - t, t};
      const Quat expected = quat_slerp_shortest(a, b, t);
      EXPECT_LT(quat_angle_between(blend_rotations(q, w), expected), 1e-12);
      // The sign of an input does not matter (the hemisphere flip).
      const std::array<Quat, 2> flipped{a, Quat(-b.coeffs())};
      EXPECT_LT(quat_angle_between(blend_rotations(flipped, w), expected), 1e-12);
    }
    const std::array<Quat, 2> q{a, b};
    EXPECT_EQ(blend_rotations(q, std::array<double, 2>{1.0, 0.0}).coeffs(), a.coeffs());
    EXPECT_EQ(blend_rotations(q, std::array<double, 2>{0.0, 1.0}).coeffs(), b.coeffs());
  }
}

TEST(BlendRotations, ThreeWeightsReduceToSlerpAndDoNotDependOnTheOrder) {
  std::mt19937 rng(11);
  for (int i = 0; i < 100; ++i) {
    // Rotations within about 60 degrees of each other (blends of poses, not arbitrary ones).
    const Quat c = random_rotation(rng);
    auto near = [&] {
      std::normal_distribution<double> n(0.0, 0.3);
      return Quat((c * quat_exp(Vec3(n(rng), n(rng), n(rng)))).normalized());
    };
    const Quat a = near(), b = near(), d = near();
    const std::array<Quat, 3> q{a, b, d};
    EXPECT_LT(quat_angle_between(blend_rotations(q, std::array<double, 3>{0.7, 0.3, 0.0}),
                                 quat_slerp_shortest(a, b, 0.3)),
              1e-12);
    const std::array<double, 3> w{0.2, 0.5, 0.3};
    const std::array<Quat, 3> permuted{d, a, b};
    const std::array<double, 3> wp{0.3, 0.2, 0.5};
    const Quat m = blend_rotations(q, w);
    EXPECT_LT(quat_angle_between(m, blend_rotations(permuted, wp)), 1e-11);
    // The weighted mean: the weighted sum of logs around it vanishes.
    Vec3 v = Vec3::Zero();
    for (int k = 0; k < 3; ++k) v += w[k] * quat_log(m.conjugate() * q[k]);
    EXPECT_LT(v.norm(), 1e-11);
  }
}

TEST(BlendRotations, TrackedBlendStaysContinuousWhereTheShorterArcJumps) {
  // Two style-like sequences that start at the identity and rotate in opposite directions about
  // one axis until they are more than half a turn apart: the shorter-arc midpoint jumps by half
  // a turn when they pass 180 degrees apart, the tracked one does not.
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  std::array<Quat, 2> previous{Quat::Identity(), Quat::Identity()};
  const std::array<double, 2> w{0.5, 0.5};
  Quat last_tracked = Quat::Identity(), last_plain = Quat::Identity();
  double tracked_step = 0.0, plain_step = 0.0;
  for (int f = 0; f <= 100; ++f) {
    const double angle = 2.0 * f / 100.0;  // each to 2 rad: 4 rad apart at the end
    const std::array<Quat, 2> q{quat_exp(angle * axis), quat_exp(-angle * axis)};
    const Quat tracked = blend_rotations_tracked(q, w, previous);
    const Quat plain = blend_rotations(q, w);
    tracked_step = std::max(tracked_step, quat_angle_between(tracked, last_tracked));
    plain_step = std::max(plain_step, quat_angle_between(plain, last_plain));
    last_tracked = tracked;
    last_plain = plain;
  }
  EXPECT_LT(tracked_step, 1e-9);  // the midpoint of opposite rotations stays the identity
  EXPECT_GT(plain_step, 3.0);     // the shorter arc flips to the other side
  // Weight 1 returns the input unchanged, bit for bit.
  std::array<Quat, 2> state{Quat::Identity(), Quat::Identity()};
  const std::array<Quat, 2> q{quat_exp(Vec3(0.1, 0.2, 0.3)), quat_exp(Vec3(-1, 0, 0))};
  EXPECT_EQ(blend_rotations_tracked(q, std::array<double, 2>{1.0, 0.0}, state).coeffs(),
            q[0].coeffs());
}

TEST(BlendBoundaryFrames, BlendsRealFramesAndKeepsSegmentsAtLeastOneFrameLong) {
  // Three boundaries x two performers: A at {0, 40, 100}, B at {0, 60, 90}.
  const std::vector<int> frames{0, 0, 40, 60, 100, 90};
  std::vector<double> w{0.5, 0.5, 0.25, 0.75, 0.5, 0.5};
  std::vector<double> e = blend_boundary_frames(frames, w, 2, 95);
  EXPECT_EQ(e, (std::vector<double>{0.0, 55.0, 95.0}));
  EXPECT_EQ(blended_last_frame(frames, w, 2, 2), 95.0);
  // The last boundary is real, not rounded; the output has a frame at every integer up to it.
  EXPECT_EQ(blended_last_frame(frames, std::vector<double>{1, 0, 1, 0, 0.75, 0.25}, 2, 2), 97.5);
  EXPECT_EQ(blend_frame_count(97.5), 98);
  EXPECT_EQ(blend_frame_count(97.0), 98);
  EXPECT_EQ(blend_frame_count(97.0 - 1e-12), 98);  // rounding of a weighted sum of equal frames
  EXPECT_EQ(blend_frame_count(97.0 - 1e-6), 97);
  w = {1, 0, 1, 0, 1, 0};
  EXPECT_EQ(blend_boundary_frames(frames, w, 2, blended_last_frame(frames, w, 2, 2)),
            (std::vector<double>{0.0, 40.0, 100.0}));
  w = {0.5, 0.5, 0.3, 0.7, 0.5, 0.5};
  EXPECT_DOUBLE_EQ(blend_boundary_frames(frames, w, 2, 95)[1], 54.0);

  // Extrapolated or crossing boundaries are pushed apart: strictly increasing by >= 1 frame,
  // 0 first, the given last frame last.
  const std::vector<int> f5{0, 0, 10, 30, 11, 12, 40, 13, 50, 50};
  const std::vector<double> wild{0, 1, 2, -1, -1, 2, 2, -1, 1, 0};
  e = blend_boundary_frames(f5, wild, 2, 4);
  EXPECT_EQ(e.front(), 0.0);
  EXPECT_EQ(e.back(), 4.0);
  for (size_t b = 1; b < e.size(); ++b) EXPECT_GE(e[b] - e[b - 1], 1.0) << b;
  // The output is at least as long as the list has segments.
  EXPECT_EQ(blended_last_frame(f5, std::vector<double>{0, 1, 0, 1, 0, 1, 0, 1, 2, -1}, 2, 4), 50.0);
  EXPECT_EQ(blended_last_frame(f5, std::vector<double>{0, 1, 0, 1, 0, 1, 0, 1, -1, 2}, 2, 4), 50.0);
  const std::vector<int> short_b{0, 0, 1, 1, 10, 2};
  EXPECT_EQ(blended_last_frame(short_b, std::vector<double>{0, 1, 0, 1, -1, 2}, 2, 2), 2.0);
}

// --- Properties on real capture and the demo pair ---

void expect_exact_ends(const Analysis& a, const char* what) {
  const RatioShape shape = shape_of(a);
  const double height = skeleton_height_of(a);
  for (int k = 0; k < static_cast<int>(a.performers.size()); ++k) {
    const Motion m = blend(a, performer_ratios(shape, k));
    const Difference d = difference(m, a.performers[k].motion);
    EXPECT_LE(d.angle, 1e-12) << what << " performer " << k;
    EXPECT_LE(d.root, 1e-12 * height) << what << " performer " << k;
    EXPECT_EQ(m.skeleton.names, a.performers[a.reference].motion.skeleton.names);
    EXPECT_EQ(m.frame_time, a.performers[a.reference].motion.frame_time);
  }
}

TEST(Synthesis, AllRatiosOnOnePerformerGiveItBackOnTheSalsaPair) {
  REQUIRE_SALSA();
  expect_exact_ends(salsa(), "salsa");
  expect_exact_ends(salsa_per_part(), "salsa per part");
}

TEST(Synthesis, AllRatiosOnOnePerformerGiveItBackOnTheDemoPair) {
  expect_exact_ends(demo(), "demo");
  expect_exact_ends(demo_per_part(), "demo per part");
}

void expect_continuous(const Analysis& a, const Motion& m, double factor, const char* what) {
  auto s = Synthesiser::create(a, uniform_ratios(shape_of(a), 0.5, 0.5, 0.5));
  ASSERT_TRUE(s.ok());
  const Motion& in_a = a.performers[0].motion;
  const Motion& in_b = a.performers[1].motion;
  for (int j = 0; j < m.joint_count(); ++j) {
    const double input = std::max(max_step(in_a, j), max_step(in_b, j));
    EXPECT_LE(max_step(m, j), factor * input + 1e-9) << what << " joint " << m.skeleton.names[j];
  }
}

TEST(Synthesis, HalfBlendHasNoPopsOnTheSalsaPair) {
  REQUIRE_SALSA();
  for (const Analysis* a : {&salsa(), &salsa_per_part()}) {
    auto s = Synthesiser::create(*a, uniform_ratios(shape_of(*a), 0.5, 0.5, 0.5));
    ASSERT_TRUE(s.ok());
    const Motion& m = s->motion();
    expect_continuous(*a, m, 1.5, "salsa 0.5");
    // No spikes at the boundaries: around every blended boundary the largest step is not larger
    // than 1.5 times the inputs' largest steps around their own stop frames.
    const SynthesisSetup& setup = s->setup();
    for (size_t l = 0; l < setup.lists.size(); ++l) {
      const std::vector<double>& e = s->boundary_frames(static_cast<int>(l));
      const CorrespondingBoundaries& c = setup.lists[l];
      for (int b = 1; b + 1 < c.boundary_count(); ++b)
        for (int j : setup.joints_of_list[l]) {
          const int fa = c.frames[b * 2], fb = c.frames[b * 2 + 1];
          const double input = std::max(max_step(a->performers[0].motion, j, fa - 2, fa + 3),
                                        max_step(a->performers[1].motion, j, fb - 2, fb + 3));
          const int f = static_cast<int>(std::floor(e[b]));
          EXPECT_LE(max_step(m, j, f - 1, f + 2), 1.5 * input + 1e-6)
              << "list " << l << " boundary " << b << " joint " << m.skeleton.names[j];
        }
    }
  }
}

TEST(Synthesis, HalfBlendHasNoPopsOnTheDemoPair) {
  expect_continuous(demo(), blend(demo(), 0.5), 1.5, "demo 0.5");
}

TEST(Synthesis, MovesMonotonicallyFromBToA) {
  REQUIRE_SALSA();
  for (const Analysis* a : {&salsa(), &demo()}) {
    auto s = Synthesiser::create(*a, performer_ratios(shape_of(*a), 1));
    ASSERT_TRUE(s.ok());
    const std::vector<double> fa = performer_frames(*s, 0), fb = performer_frames(*s, 1);
    double last_to_a = INFINITY, last_to_b = -1.0;
    std::vector<double> last_frames = fb;
    for (double r : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      ASSERT_TRUE(s->update(uniform_ratios(shape_of(*a), r, r, r)).ok());
      const std::vector<double>& e = s->boundary_frames(0);
      const double to_a = segment_distance(s->motion(), e, a->performers[0].motion, fa);
      const double to_b = segment_distance(s->motion(), e, a->performers[1].motion, fb);
      EXPECT_LT(to_a, last_to_a) << "r = " << r;
      EXPECT_GT(to_b, last_to_b) << "r = " << r;
      // Every boundary moves from B's stop frame towards A's, never back.
      for (size_t b = 0; b < e.size(); ++b) {
        EXPECT_GE((e[b] - last_frames[b]) * (fa[b] - fb[b]), 0.0) << "boundary " << b;
        // Every boundary is the weighted frame, the last one too (it is not rounded: see
        // Synthesis.TheLastStopTimeMovesTheEndWithoutResamplingTheLastSegment).
        EXPECT_NEAR(e[b], r * fa[b] + (1 - r) * fb[b], 1e-9) << "boundary " << b;
      }
      last_to_a = to_a;
      last_to_b = to_b;
      last_frames = e;
    }
    EXPECT_LT(last_to_a, 1e-12);
  }
}

// The body's last stop time moves the end continuously: the output gains or loses its final
// frame where the blended last stop time crosses an integer, and every other frame moves with the
// ratio. Rounding the last boundary resampled the whole last segment wherever the rounded frame
// changed (at a half frame): 0.9% of the standing height on the demo pair (1,201 and 1,243
// frames), 8% on the Bandai walks.
TEST(Synthesis, TheLastStopTimeMovesTheEndWithoutResamplingTheLastSegment) {
  const Analysis& a = demo();
  const RatioShape shape = shape_of(a);
  const SynthesisSetup setup = synthesis_setup(a).value();
  const CorrespondingBoundaries& body = setup.lists[0];
  const size_t last = static_cast<size_t>(body.boundary_count() - 1) * 2;
  const double fa = body.frames[last], fb = body.frames[last + 1];
  ASSERT_NE(fa, fb);
  const double height = skeleton_height_of(a);
  // The blend with every ratio 0.5 but the last stop time, whose end is then at `end`.
  auto ending_at = [&](double end) {
    BlendRatios r = uniform_ratios(shape, 0.5, 0.5, 0.5);
    const double w = (end - fb) / (fa - fb);
    r.body.stop_time[last] = w;
    r.body.stop_time[last + 1] = 1.0 - w;
    auto s = Synthesiser::create(a, r);
    EXPECT_TRUE(s.ok());
    EXPECT_NEAR(s->boundary_frames(0).back(), end, 1e-9);
    return s->motion();
  };
  const int n = static_cast<int>(std::floor(0.5 * (fa + fb)));
  for (double end : {n + 0.5, static_cast<double>(n)}) {
    SCOPED_TRACE("end " + std::to_string(end));
    const Motion before = ending_at(end - 1e-6), after = ending_at(end + 1e-6);
    EXPECT_EQ(before.frame_count, end == n ? n : n + 1);
    EXPECT_EQ(after.frame_count, n + 1);
    EXPECT_LT(max_displacement(before, after), 1e-6 * height);
  }
}

TEST(Synthesis, ExtrapolationIsFiniteAndContinuous) {
  REQUIRE_SALSA();
  for (const Analysis* a : {&salsa(), &demo()})
    for (double r : {-0.5, 1.5}) {
      auto s = Synthesiser::create(*a, uniform_ratios(shape_of(*a), r, r, r));
      ASSERT_TRUE(s.ok());
      const Motion& m = s->motion();
      EXPECT_EQ(problem_of(validate_motion(m)), "") << "r = " << r;
      // 1.5 A - 0.5 B moves at most about twice as fast as the inputs (with a margin).
      expect_continuous(*a, m, 2.5, r < 0 ? "-0.5" : "1.5");
      // Exaggeration: the blend lies beyond the nearer performer, further from the other one
      // than the nearer performer is.
      const int nearer = r > 1 ? 0 : 1, other = 1 - nearer;
      const std::vector<double> fn = performer_frames(*s, nearer), fo = performer_frames(*s, other);
      const Motion& mn = a->performers[nearer].motion;
      const Motion& mo = a->performers[other].motion;
      EXPECT_GT(segment_distance(m, s->boundary_frames(0), mo, fo),
                1.2 * segment_distance(mn, fn, mo, fo))
          << "r = " << r;
    }
}

TEST(Synthesis, StyleGainZeroIsTheBasicMotionOfTheBlendedStopPoses) {
  for (const Analysis* a : {&demo(), &demo_per_part()}) {
    BlendRatios r = uniform_ratios(shape_of(*a), 0.3, 0.6, 0.4);
    r.style_gain = 0.0;
    auto s = Synthesiser::create(*a, r);
    ASSERT_TRUE(s.ok());
    // The basic motion of a decomposition whose keys are the blended stop poses (decomposition.h
    // computes it independently), with no style.
    Decomposition d;
    d.frame_count = s->motion().frame_count;
    d.joint_count = s->motion().joint_count();
    d.heading_joint = s->setup().heading_joint;
    d.keys = s->keys();
    d.style.assign(static_cast<size_t>(d.frame_count) * d.joint_count, Quat::Identity());
    d.root_style.assign(d.frame_count, Vec3::Zero());
    ASSERT_EQ(problem_of(validate_decomposition(d)), "");
    const Difference diff = difference(s->motion(), basic_motion(s->motion(), d));
    EXPECT_LE(diff.angle, 1e-12);
    EXPECT_LE(diff.root, 1e-12);
    // The basic motion is not the blend: gain 1 adds the style back.
    r.style_gain = 1.0;
    EXPECT_GT(difference(s->motion(), blend(*a, r)).angle, 0.1);

    // Gain 2 doubles the style: the rotation from the basic motion is twice as large.
    const Motion basic = s->motion();
    const Motion one = blend(*a, r);
    r.style_gain = 2.0;
    const Motion two = blend(*a, r);
    for (int f = 10; f < basic.frame_count; f += 97)
      for (int j = 0; j < basic.joint_count(); ++j) {
        const double a1 = quat_angle_between(basic.rotation(f, j), one.rotation(f, j));
        if (a1 < 1e-3 || a1 > 1.0) continue;
        const double a2 = quat_angle_between(basic.rotation(f, j), two.rotation(f, j));
        EXPECT_NEAR(a2, 2.0 * a1, 1e-9) << "frame " << f << " joint " << j;
      }
  }
}

// Performer k's style of joint j at real frame x, between its frames by slerp.
Quat style_at(const Decomposition& d, int j, double x) {
  const int i0 = static_cast<int>(std::floor(x));
  const double a = x - i0;
  const Quat& q0 = d.style[static_cast<size_t>(i0) * d.joint_count + j];
  if (a == 0.0) return q0;
  return quat_slerp_shortest(q0, d.style[static_cast<size_t>(i0 + 1) * d.joint_count + j], a);
}

TEST(Synthesis, StyleTransferDancesBsTimingAndPosesInAsStyle) {
  for (const Analysis* a : {&demo(), &demo_per_part()}) {
    const RatioShape shape = shape_of(*a);
    auto s = Synthesiser::create(*a, style_transfer(shape, 0, 1));
    ASSERT_TRUE(s.ok());
    const Motion& m = s->motion();
    const PerformerAnalysis& pa = a->performers[0];
    const PerformerAnalysis& pb = a->performers[1];
    ASSERT_EQ(m.frame_count, pb.motion.frame_count);
    // B's stop times and stop poses: its own key frames and key rotations.
    for (int j = 0; j < m.joint_count(); ++j)
      for (const BoundaryKey& key : pb.decomposition.keys[j])
        EXPECT_LT(quat_angle_between(m.rotation(static_cast<int>(key.frame), j), key.rotation),
                  1e-9);
    // Decomposed at B's stop frames, the output's style is A's style resampled onto B's segments.
    const JointBoundaries boundaries = part_boundaries(m.skeleton, pb.map, pb.part_segment_frames);
    auto d = decompose(m, pb.map, boundaries);
    ASSERT_TRUE(d.ok());
    const SynthesisSetup& setup = s->setup();
    double worst = 0.0;
    for (size_t l = 0; l < setup.lists.size(); ++l) {
      const CorrespondingBoundaries& c = setup.lists[l];
      for (int seg = 0; seg < c.segment_count(); ++seg) {
        const int a0 = c.frames[seg * 2], a1 = c.frames[seg * 2 + 2];
        const int b0 = c.frames[seg * 2 + 1], b1 = c.frames[seg * 2 + 3];
        for (int t = b0; t < b1; ++t)
          for (int j : setup.joints_of_list[l]) {
            const double x = a0 + (t - b0) * (static_cast<double>(a1 - a0) / (b1 - b0));
            const Quat expected = style_at(pa.decomposition, j, x);
            worst =
                std::max(worst, quat_angle_between(d->style[t * m.joint_count() + j], expected));
          }
      }
    }
    EXPECT_LT(worst, 1e-9);
    // And it is neither performer.
    EXPECT_GT(difference(m, pb.motion).angle, 0.1);
  }
}

TEST(Synthesis, ALimbsRatiosChangeOnlyThatLimb) {
  const Analysis& a = demo_per_part();
  const RatioShape shape = shape_of(a);
  ASSERT_EQ(shape.limb_segments.size(), 4u);
  auto s = Synthesiser::create(a, uniform_ratios(shape, 0.5, 0.5, 0.5));
  ASSERT_TRUE(s.ok());
  const Motion before = s->motion();
  BlendRatios r = s->ratios();
  const int limb = 0;  // left hand
  set_every_entry(r, &ListRatios::style, std::vector<double>{1.0, 0.0});
  r.body = s->ratios().body;
  for (size_t l = 0; l < r.limbs.size(); ++l)
    if (static_cast<int>(l) != limb) r.limbs[l] = s->ratios().limbs[l];
  r.limbs[limb].stop_pose[2] = 0.9;
  r.limbs[limb].stop_pose[3] = 0.1;
  ASSERT_TRUE(s->update(r).ok());
  const std::vector<int>& hand = s->setup().joints_of_list[limb + 1];
  ASSERT_FALSE(hand.empty());
  EXPECT_EQ(s->setup().list_of_joint[a.performers[0].map.joint(BodyPart::LeftHand)], limb + 1);
  const Motion& after = s->motion();
  double changed = 0.0;
  for (int f = 0; f < after.frame_count; ++f)
    for (int j = 0; j < after.joint_count(); ++j) {
      const double d = quat_angle_between(before.rotation(f, j), after.rotation(f, j));
      if (s->setup().list_of_joint[j] == limb + 1)
        changed = std::max(changed, d);
      else
        EXPECT_EQ(d, 0.0) << "joint " << after.skeleton.names[j] << " frame " << f;
    }
  EXPECT_GT(changed, 0.01);
  EXPECT_EQ(before.root_positions, after.root_positions);
}

TEST(Synthesis, IncrementalUpdatesGiveTheSameBitsAsTheFullSynthesis) {
  std::vector<const Analysis*> analyses = {&demo(), &demo_per_part()};
  if (std::filesystem::exists(testing::shared_data(kSalsaA))) analyses.push_back(&salsa_per_part());
  for (const Analysis* a : analyses) {
    const RatioShape shape = shape_of(*a);
    auto s = Synthesiser::create(*a, uniform_ratios(shape, 0.5, 0.5, 0.5));
    ASSERT_TRUE(s.ok());
    const long long full = s->last_work().evaluated;
    EXPECT_EQ(full, static_cast<long long>(s->motion().frame_count) * s->motion().joint_count());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ratio(-0.5, 1.5);
    BlendRatios r = s->ratios();
    for (int step = 0; step < 40; ++step) {
      ListRatios& lr = r.body;
      ListRatios& changed = step % 2 == 0     ? lr
                            : r.limbs.empty() ? lr
                                              : r.limbs[step / 2 % r.limbs.size()];
      const int boundaries = static_cast<int>(changed.stop_time.size()) / 2;
      auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
      const double x = ratio(rng);
      switch (step % 5) {
        case 0: {  // a stop pose
          const int b = pick(boundaries);
          changed.stop_pose[b * 2] = x, changed.stop_pose[b * 2 + 1] = 1.0 - x;
          break;
        }
        case 1: {  // a style
          const int seg = pick(boundaries - 1);
          changed.style[seg * 2] = x, changed.style[seg * 2 + 1] = 1.0 - x;
          break;
        }
        case 2: {  // an interior stop time
          const int b = 1 + pick(boundaries - 2);
          changed.stop_time[b * 2] = x, changed.stop_time[b * 2 + 1] = 1.0 - x;
          break;
        }
        case 3:  // the gain
          r.style_gain = std::uniform_real_distribution<double>(0.0, 2.0)(rng);
          break;
        default: {  // the body's last stop time: the length changes
          const int b = static_cast<int>(r.body.stop_time.size()) / 2 - 1;
          r.body.stop_time[b * 2] = x, r.body.stop_time[b * 2 + 1] = 1.0 - x;
        }
      }
      ASSERT_TRUE(s->update(r).ok());
      ASSERT_TRUE(bit_identical(s->motion(), blend(*a, r))) << "step " << step;
      const long long all =
          static_cast<long long>(s->motion().frame_count) * s->motion().joint_count();
      if (step % 5 == 3)
        EXPECT_EQ(s->last_work().styles_blended, all) << "a new gain changes every style";
      else
        EXPECT_LT(s->last_work().evaluated, all) << "step " << step;
    }
    // One stop pose change recomputes only the two segments around it, in its list's joints.
    BlendRatios one = r;
    one.style_gain = 1.0;
    ASSERT_TRUE(s->update(one).ok());
    one.body.stop_pose[4] = 0.9;
    one.body.stop_pose[5] = 0.1;
    ASSERT_TRUE(s->update(one).ok());
    const std::vector<double>& e = s->boundary_frames(0);
    const long long frames = static_cast<long long>(std::ceil(e[3]) - std::ceil(e[1]));
    EXPECT_EQ(s->last_work().evaluated,
              frames * static_cast<long long>(s->setup().joints_of_list[0].size()));
    EXPECT_EQ(s->last_work().styles_blended, 0);
    EXPECT_FALSE(s->last_work().resized);
    EXPECT_TRUE(bit_identical(s->motion(), blend(*a, one)));
  }
}

TEST(Synthesis, ThreePerformersAreExactAtEveryEndAndBlendInBetween) {
  auto pair = generate_demo_pair();
  DemoOptions other;
  other.seed = 99;
  auto third = generate_demo_pair(other);
  auto r = analyse({{"a", pair[0].motion}, {"b", pair[1].motion}, {"c", third[1].motion}});
  ASSERT_TRUE(r.ok()) << r.error().what();
  expect_exact_ends(*r, "three performers");
  const RatioShape shape = shape_of(*r);
  const Motion m = blend(*r, uniform_ratios(shape, 1.0 / 3, 1.0 / 3, 1.0 / 3));
  EXPECT_EQ(problem_of(validate_motion(m)), "");
  for (int k = 0; k < 3; ++k) EXPECT_GT(difference(m, r->performers[k].motion).angle, 0.01);
}

TEST(Synthesis, RestoresABoundaryOnePerformerDroppedAsAZeroLengthSegment) {
  // Make performer 1 hold still over the timeline between two boundaries, so that the analysis's
  // stop frames repeat at one boundary (dropped from its own list), and redo its decomposition at
  // the shorter list.
  Analysis a = demo();
  const SegmentBoundaries& sb = a.body.boundaries;
  ASSERT_GE(sb.position.size(), 6u);
  const int b = 3;
  const int from = static_cast<int>(std::floor(sb.position[b - 1])),
            to = static_cast<int>(std::ceil(sb.position[b])) + 1;
  const int held = a.timeline.frame(from, 1);
  for (int step = from; step <= to; ++step) a.timeline.frames[step * 2 + 1] = held;
  std::vector<int> counts{a.performers[0].motion.frame_count, a.performers[1].motion.frame_count};
  a.body.stop_frames = timeline_stop_frames(a.timeline, sb, counts);
  for (int k = 0; k < 2; ++k)
    a.body.performer_frames[k] = unique_stop_frames(a.body.stop_frames[k], counts[k] - 1);
  ASSERT_EQ(a.body.performer_frames[1].size() + 1, a.body.performer_frames[0].size());
  PerformerAnalysis& p = a.performers[1];
  p.segment_frames = a.body.performer_frames[1];
  p.part_segment_frames.fill(p.segment_frames);
  auto d =
      decompose(p.motion, p.map, part_boundaries(p.motion.skeleton, p.map, p.part_segment_frames));
  ASSERT_TRUE(d.ok());
  p.decomposition = std::move(d.value());

  auto setup = synthesis_setup(a);
  ASSERT_TRUE(setup.ok()) << setup.error().what();
  const CorrespondingBoundaries& c = setup->lists[0];
  ASSERT_EQ(c.boundary_count(), static_cast<int>(a.body.performer_frames[0].size()));
  EXPECT_EQ(c.frames[b * 2 + 1], c.frames[(b - 1) * 2 + 1]);  // zero length for performer 1
  expect_exact_ends(a, "dropped boundary");
  const Motion m = blend(a, 0.5);
  EXPECT_EQ(problem_of(validate_motion(m)), "");
  expect_continuous(a, m, 1.5, "dropped boundary 0.5");
}

TEST(Synthesis, BlendExportsAsBvhWithTheReferenceLayout) {
  REQUIRE_SALSA();
  const Motion m = blend(salsa(), 0.5);
  const auto dir = testing::temp_dir("synthesis-bvh");
  const std::string path = (dir / "blend.bvh").string();
  ASSERT_TRUE(save_motion(m, path, {testing::shared_data(kSalsaA)}).ok());
  auto back = load_bvh(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->skeleton.names, salsa().performers[0].motion.skeleton.names);
  EXPECT_EQ(back->skeleton.channels, salsa().performers[0].motion.skeleton.channels);
  const Difference d = difference(*back, m);
  EXPECT_LT(d.angle, 1e-9);
  EXPECT_LT(d.root, 1e-9);
}

}  // namespace
}  // namespace kosei
