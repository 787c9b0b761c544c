// The analysis pipeline end to end: the properties that fail when the method is wrong.
#include "core/analysis/analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "core/model/timebase.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::load_shared_bvh;

constexpr int kLeftHand = static_cast<int>(BodyPart::LeftHand);

struct Score {
  double precision = 0.0;
  double recall = 0.0;
};

// Interior boundaries matched one to one within `tolerance` frames (greedy in order).
Score match_boundaries(const std::vector<int>& found, const std::vector<int>& truth,
                       int tolerance) {
  std::vector<int> f(found.begin() + 1, found.end() - 1);
  std::vector<int> t(truth.begin() + 1, truth.end() - 1);
  std::vector<bool> used(t.size(), false);
  int matched = 0;
  for (int x : f) {
    int best = -1;
    for (size_t i = 0; i < t.size(); ++i)
      if (!used[i] && std::abs(t[i] - x) <= tolerance &&
          (best < 0 || std::abs(t[i] - x) < std::abs(t[best] - x)))
        best = static_cast<int>(i);
    if (best >= 0) {
      used[best] = true;
      ++matched;
    }
  }
  Score s;
  s.precision = f.empty() ? 0.0 : static_cast<double>(matched) / static_cast<double>(f.size());
  s.recall = t.empty() ? 0.0 : static_cast<double>(matched) / static_cast<double>(t.size());
  return s;
}

std::vector<NamedMotion> demo_inputs(const DemoOptions& o = {}) {
  auto pair = generate_demo_pair(o);
  return {{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}};
}

// `m` time-warped: output frame f shows the input at time warp(f / (F-1)) * duration.
Motion time_warped(const Motion& m, double (*warp)(double)) {
  Motion out = m;
  std::vector<Quat> pose;
  Vec3 root;
  for (int f = 0; f < m.frame_count; ++f) {
    const double u = static_cast<double>(f) / (m.frame_count - 1);
    sample_pose(m, warp(u) * m.duration(), pose, root);
    std::copy(pose.begin(), pose.end(), out.pose(f).begin());
    out.root_positions[f] = root;
  }
  return out;
}

double smooth_warp(double u) {
  return u + 0.08 * std::sin(kPi * u) * std::sin(kPi * u) * (1 - u);
}

TEST(Analysis, RefusesBadInputsWithClearMessages) {
  auto one = demo_inputs();
  one.pop_back();
  auto r = analyse(one);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "analysis needs at least two performances");
  AnalysisOptions o;
  o.mirrored = {2};
  r = analyse(demo_inputs(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(),
            "cannot mirror performer 2: there are 2 performers (counting from 0)");
  o = {};
  o.dtw.alpha = 1.5;
  EXPECT_FALSE(analyse(demo_inputs(), o).ok());
  // alpha = 1 would make every match on the diagonal free (NOTES: alpha < 1).
  o.dtw.alpha = 1.0;
  r = analyse(demo_inputs(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "alpha must lie in [0, 1): at 1 the diagonal would cost nothing");
  o.dtw.alpha = 0.99;
  EXPECT_TRUE(analyse(demo_inputs(), o).ok());
}

TEST(Analysis, AnEmFitStoppedBeforeConvergenceIsAWarning) {
  AnalysisOptions o;
  o.mixture.max_iterations = 3;
  auto r = analyse(demo_inputs(), o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_FALSE(r->body.mixture.converged);
  ASSERT_FALSE(r->warnings.empty());
  EXPECT_NE(r->warnings.back().find("left_hand speed did not converge in"), std::string::npos)
      << r->warnings.back();
  auto fine = analyse(demo_inputs());
  ASSERT_TRUE(fine.ok());
  EXPECT_TRUE(fine->body.mixture.converged);
  EXPECT_TRUE(fine->warnings.empty());
}

TEST(Analysis, IdenticalInputsGiveTheDiagonalPath) {
  auto a = demo_inputs();
  a[1] = a[0];
  auto r = analyse(a);
  ASSERT_TRUE(r.ok()) << r.error().what();
  const auto& path = r->alignments[1].path;
  ASSERT_EQ(path.size(), static_cast<size_t>(a[0].motion.frame_count));
  for (size_t s = 0; s < path.size(); ++s) {
    EXPECT_EQ(path[s].i, static_cast<int>(s));
    EXPECT_EQ(path[s].j, static_cast<int>(s));
  }
  EXPECT_NEAR(r->alignments[1].cost, 0.0, 1e-9);
  EXPECT_EQ(r->performers[0].segment_frames, r->performers[1].segment_frames);
}

TEST(Analysis, RecoversAKnownTimeWarpOfRealCapture) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const Motion m = load_shared_bvh("cmu-salsa/60_10_scaled.bvh");
  const Motion warped = time_warped(m, smooth_warp);
  AnalysisOptions o;
  o.effectors = {kLimbParts.begin(), kLimbParts.end()};
  auto r = analyse({{"a", m}, {"warped", warped}}, o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  // Frame j of the warped copy shows frame warp(j/(F-1)) * (F-1) of the original.
  double sq = 0.0;
  const auto& steps = r->alignments[1].path;
  const double last = m.frame_count - 1;
  for (const DtwStep& s : steps) {
    const double expected_i = smooth_warp(s.j / last) * last;
    sq += (s.i - expected_i) * (s.i - expected_i);
  }
  const double rms = std::sqrt(sq / static_cast<double>(steps.size()));
  EXPECT_LT(rms, 1.0) << "RMS frame error of the recovered warp";
}

TEST(Analysis, DemoBoundariesMatchTheGroundTruthStopTimes) {
  auto pair = generate_demo_pair();
  auto r = analyse({{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}});
  ASSERT_TRUE(r.ok()) << r.error().what();
  for (int k = 0; k < 2; ++k) {
    const Score s =
        match_boundaries(r->performers[k].segment_frames, pair[k].truth.stop_frames[kLeftHand], 5);
    RecordProperty("precision_" + std::to_string(k), std::to_string(s.precision));
    RecordProperty("recall_" + std::to_string(k), std::to_string(s.recall));
    EXPECT_GE(s.precision, 0.9) << pair[k].name;
    EXPECT_GE(s.recall, 0.9) << pair[k].name;
  }
}

TEST(Analysis, EmBoundariesStayPutUnderNoiseWhileTheBaselineOverSegments) {
  DemoOptions quiet;
  quiet.noise_mm = 0.5;
  DemoOptions noisy;
  noisy.noise_mm = 6.0;
  auto a = analyse(demo_inputs(quiet));
  auto b = analyse(demo_inputs(noisy));
  ASSERT_TRUE(a.ok() && b.ok());
  const Score s =
      match_boundaries(b->performers[0].segment_frames, a->performers[0].segment_frames, 5);
  EXPECT_GE(s.precision, 0.9);
  EXPECT_GE(s.recall, 0.9);
  // The speed-minima baseline (0.1 s apart at least) finds twice as many segments as there are
  // movements or more, and more with more noise.
  const int movements = a->body.boundaries.segment_count();
  EXPECT_GT(b->baseline.boundaries.segment_count(), 2 * movements);
  EXPECT_GT(b->baseline.boundaries.segment_count(), a->baseline.boundaries.segment_count());
}

TEST(Analysis, SegmentFramesAreValidForEveryPerformer) {
  auto r = analyse(demo_inputs());
  ASSERT_TRUE(r.ok());
  for (const PerformerAnalysis& p : r->performers) {
    const auto& f = p.segment_frames;
    ASSERT_GE(f.size(), 2u);
    EXPECT_EQ(f.front(), 0);
    EXPECT_EQ(f.back(), p.motion.frame_count - 1);
    EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
    EXPECT_EQ(std::adjacent_find(f.begin(), f.end()), f.end());
  }
}

TEST(Analysis, ThreePerformersShareOneSegmentationWithTheirOwnStopTimes) {
  DemoOptions other;
  other.seed = 7;
  auto pair = generate_demo_pair();
  auto third = generate_demo_pair(other);
  std::vector<NamedMotion> in = {
      {"a", pair[0].motion}, {"b", pair[1].motion}, {"c", third[1].motion}};
  auto r = analyse(in);
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_EQ(r->performers.size(), 3u);
  EXPECT_EQ(r->timeline.performers, 3);
  EXPECT_TRUE(r->alignments[0].path.empty());
  for (int k = 0; k < 3; ++k) {
    const auto& f = r->performers[k].segment_frames;
    EXPECT_EQ(f.size(), r->body.boundaries.index.size()) << k;
    EXPECT_EQ(f.back(), r->performers[k].motion.frame_count - 1);
  }
  // Performer b's stop times recover its ground truth as well as in the pair analysis.
  const Score s =
      match_boundaries(r->performers[1].segment_frames, pair[1].truth.stop_frames[kLeftHand], 5);
  EXPECT_GE(s.recall, 0.8);
  EXPECT_NE(r->performers[1].segment_frames, r->performers[2].segment_frames);
}

TEST(Analysis, MergedTimelineOfTwoIsThePath) {
  std::vector<std::vector<DtwStep>> paths(2);
  paths[1] = {{0, 0}, {0, 1}, {1, 2}, {2, 2}, {3, 3}};
  const Timeline t = merge_paths(paths, 0, 4);
  ASSERT_EQ(t.length(), 5);
  for (int s = 0; s < 5; ++s) {
    EXPECT_EQ(t.frame(s, 0), paths[1][s].i);
    EXPECT_EQ(t.frame(s, 1), paths[1][s].j);
  }
}

TEST(Analysis, SalsaPairWithTheFollowerMirroredReconstructsExactly) {
  const std::string a = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string b = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(a);
  KOSEI_REQUIRE_FILE(b);
  auto r = testing::analyse_salsa_pair();
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_TRUE(r->performers[1].mirrored);
  // About a dozen movements in 10 s, far fewer than the speed minima.
  const int segments = r->body.boundaries.segment_count();
  EXPECT_GE(segments, 6);
  EXPECT_LE(segments, 25);
  EXPECT_GT(r->baseline.boundaries.segment_count(), 2 * segments);
  EXPECT_LE(r->max_reconstruction_error_rad, 1e-5);
  EXPECT_GT(r->alignments[1].cost, 0.0);
}

TEST(Analysis, PerPartModeSegmentsEveryLimb) {
  AnalysisOptions o;
  o.per_part = true;
  auto pair = generate_demo_pair();
  auto r = analyse({{"a", pair[0].motion}, {"b", pair[1].motion}}, o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_EQ(r->limbs.size(), 4u);
  for (BodyPart part : kLimbParts) {
    const auto& f = r->performers[0].part_segment_frames[static_cast<int>(part)];
    EXPECT_GE(f.size(), 5u) << body_part_name(part);
    EXPECT_EQ(f.back(), r->performers[0].motion.frame_count - 1);
  }
  EXPECT_LE(r->max_reconstruction_error_rad, 1e-5);
  // The left hand's own segmentation finds its ground-truth stops.
  const Score s = match_boundaries(r->performers[0].part_segment_frames[kLeftHand],
                                   pair[0].truth.stop_frames[kLeftHand], 5);
  EXPECT_GE(s.recall, 0.8);
}

TEST(Analysis, ReconstructionIsExactOnEverySharedFilePair) {
  const auto files = testing::shared_bvh_files();
  if (files.empty()) KOSEI_REQUIRE_FILE(testing::shared_data("cmu-salsa/60_10_scaled.bvh"));
  for (size_t i = 0; i + 1 < files.size(); ++i) {
    auto x = load_bvh(files[i]);
    auto y = load_bvh(files[i + 1]);
    ASSERT_TRUE(x.ok() && y.ok());
    auto r = analyse({{files[i], *x}, {files[i + 1], *y}});
    ASSERT_TRUE(r.ok()) << files[i] << ": " << r.error().what();
    EXPECT_LE(r->max_reconstruction_error_rad, 1e-5) << files[i];
    for (const PerformerAnalysis& p : r->performers)
      EXPECT_LE(p.max_root_reconstruction_error, 1e-9 * 200.0) << p.name;
  }
}

// True when both vectors hold the same bytes (bit for bit equal doubles, quaternions, vectors).
template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_segmentation(const TimelineSegmentation& a, const TimelineSegmentation& b) {
  EXPECT_TRUE(same_bits(a.speed_curve, b.speed_curve));
  EXPECT_TRUE(same_bits(a.boundaries.position, b.boundaries.position));
  EXPECT_EQ(a.performer_frames, b.performer_frames);
}

TEST(Analysis, ThreadsGiveBitForBitTheSerialResult) {
  DemoOptions other;
  other.seed = 7;
  auto pair = generate_demo_pair();
  auto third = generate_demo_pair(other);
  const std::vector<NamedMotion> in = {
      {"a", pair[0].motion}, {"b", pair[1].motion}, {"c", third[1].motion}};
  AnalysisOptions serial;
  serial.per_part = true;  // five independent segmentations as well
  serial.mirrored = {2};
  serial.threads = 1;
  AnalysisOptions threaded = serial;
  threaded.threads = 3;  // three workers even on a one-core machine
  auto s = analyse(in, serial);
  auto t = analyse(in, threaded);
  ASSERT_TRUE(s.ok() && t.ok());
  ASSERT_EQ(s->performers.size(), t->performers.size());
  for (size_t k = 0; k < s->performers.size(); ++k) {
    const PerformerAnalysis& x = s->performers[k];
    const PerformerAnalysis& y = t->performers[k];
    EXPECT_TRUE(same_bits(x.motion.rotations, y.motion.rotations)) << k;
    EXPECT_TRUE(same_bits(x.motion.root_positions, y.motion.root_positions)) << k;
    EXPECT_TRUE(same_bits(x.velocities.features, y.velocities.features)) << k;
    EXPECT_EQ(x.segment_frames, y.segment_frames) << k;
    EXPECT_EQ(x.part_segment_frames, y.part_segment_frames) << k;
    EXPECT_TRUE(same_bits(x.decomposition.style, y.decomposition.style)) << k;
    EXPECT_TRUE(same_bits(x.decomposition.root_style, y.decomposition.root_style)) << k;
    EXPECT_EQ(x.max_reconstruction_error_rad, y.max_reconstruction_error_rad) << k;
    EXPECT_EQ(s->alignments[k].path, t->alignments[k].path) << k;
    EXPECT_EQ(s->alignments[k].cost, t->alignments[k].cost) << k;
  }
  EXPECT_EQ(s->timeline.frames, t->timeline.frames);
  expect_same_segmentation(s->body, t->body);
  ASSERT_EQ(s->limbs.size(), 4u);
  ASSERT_EQ(t->limbs.size(), 4u);
  for (size_t l = 0; l < 4; ++l) expect_same_segmentation(s->limbs[l], t->limbs[l]);
  EXPECT_TRUE(same_bits(s->baseline.boundaries.position, t->baseline.boundaries.position));
  EXPECT_EQ(s->warnings, t->warnings);
}

TEST(Analysis, ThreadedErrorsNameTheFirstFailingPerformer) {
  auto pair = generate_demo_pair();
  Motion broken = pair[1].motion;
  broken.rotations.pop_back();  // invalid: fewer rotations than frames x joints
  const std::vector<NamedMotion> in = {{"a", pair[0].motion}, {"b.bvh", broken}, {"c.bvh", broken}};
  for (int threads : {1, 3}) {
    AnalysisOptions o;
    o.threads = threads;
    auto r = analyse(in, o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().file, "b.bvh") << threads;
  }
}

TEST(Analysis, ANarrowDtwBandIsReportedAsAWarning) {
  AnalysisOptions o;
  o.dtw.band = 2;  // the demo pair's timing differs by far more than two frames
  auto narrow = analyse(demo_inputs(), o);
  ASSERT_TRUE(narrow.ok()) << narrow.error().what();
  EXPECT_TRUE(narrow->alignments[1].touched_band_edge);
  ASSERT_EQ(narrow->warnings.size(), 1u);
  EXPECT_NE(narrow->warnings[0].find("band"), std::string::npos);
  EXPECT_EQ(narrow->warnings[0].rfind(narrow->performers[1].name, 0), 0u);
  auto automatic = analyse(demo_inputs());
  ASSERT_TRUE(automatic.ok());
  EXPECT_FALSE(automatic->alignments[1].touched_band_edge);
  EXPECT_TRUE(automatic->warnings.empty());
}

TEST(Analysis, ReconstructionErrorIsTheRecomposedMotionsExactly) {
  // analyse() measures the error frame by frame without recompose()'s copy; it must be the same.
  AnalysisOptions o;
  o.per_part = true;
  auto r = analyse(demo_inputs(), o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  for (const PerformerAnalysis& p : r->performers) {
    const Motion back = recompose(p.motion, p.decomposition);
    double angle = 0.0, root = 0.0;
    for (size_t i = 0; i < back.rotations.size(); ++i)
      angle = std::max(angle, quat_angle_between(p.motion.rotations[i], back.rotations[i]));
    for (int f = 0; f < back.frame_count; ++f)
      root = std::max(root, (p.motion.root_positions[f] - back.root_positions[f]).norm());
    EXPECT_EQ(p.max_reconstruction_error_rad, angle) << p.name;
    EXPECT_EQ(p.max_root_reconstruction_error, root) << p.name;
    EXPECT_GT(angle, 0.0) << p.name;  // rounding is there to see: the comparison is not vacuous
  }
}

}  // namespace
}  // namespace kosei

namespace kosei {
namespace {

// The viewer's cursor: the first step at which the reference reaches a frame.
TEST(Analysis, TimelineStepAtIsTheFirstStepReachingTheReferenceFrame) {
  // Reference frames along the timeline 0 0 1 2 2 2 3 (the other performer moving meanwhile).
  Timeline t;
  t.performers = 2;
  const int ref[] = {0, 0, 1, 2, 2, 2, 3};
  for (int s = 0; s < 7; ++s) {
    t.frames.push_back(ref[s]);
    t.frames.push_back(s);
  }
  EXPECT_EQ(timeline_step_at(t, 0, 0), 0);
  EXPECT_EQ(timeline_step_at(t, 0, 1), 2);
  EXPECT_EQ(timeline_step_at(t, 0, 2), 3);
  EXPECT_EQ(timeline_step_at(t, 0, 3), 6);
  EXPECT_EQ(timeline_step_at(t, 0, 9), 6);  // never reached: the last step
  EXPECT_EQ(timeline_step_at(Timeline{}, 0, 5), 0);
}

}  // namespace
}  // namespace kosei
