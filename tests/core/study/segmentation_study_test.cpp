// The measurements behind the segmentation's stability figures (core/study/segmentation_study.h).
#include "core/study/segmentation_study.h"

#include <gtest/gtest.h>

#include "core/demo/noise.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

std::vector<NamedMotion> demo_pair() {
  const auto& d = testing::cached_demo_pair();
  return {{"a", d[0].motion}, {"b", d[1].motion}};
}

TEST(SegmentationStudy, StopTimesAreInteriorSecondsOfThePerformer) {
  auto a = analyse(demo_pair());
  ASSERT_TRUE(a.ok()) << a.error().what();
  for (int k = 0; k < 2; ++k) {
    const StopTimes s = performer_stop_times(*a, k, BoundaryMethod::Mixture);
    const std::vector<int>& frames = a->performers[k].segment_frames;
    ASSERT_EQ(s.seconds.size(), frames.size() - 2);
    ASSERT_EQ(s.confidence.size(), s.seconds.size());
    for (size_t b = 0; b < s.seconds.size(); ++b)
      EXPECT_DOUBLE_EQ(s.seconds[b], frames[b + 1] * a->performers[k].motion.frame_time);
    const StopTimes m = performer_stop_times(*a, k, BoundaryMethod::SpeedMinima);
    EXPECT_EQ(m.seconds.size(), a->baseline.performer_frames[k].size() - 2);
  }
}

TEST(SegmentationStudy, ATakeMeetingIdenticalPartnersAgreesWithItself) {
  const auto& d = testing::cached_demo_pair();
  // Take 0 with three identical partners: the same analysis three times.
  const std::vector<NamedMotion> takes = {
      {"take", d[0].motion}, {"p1", d[1].motion}, {"p2", d[1].motion}, {"p3", d[1].motion}};
  auto study = partner_study(takes, {});
  ASSERT_TRUE(study.ok()) << study.error().what();
  EXPECT_EQ(study->analyses, 6);
  ASSERT_EQ(study->mixture.takes.size(), 4u);
  EXPECT_EQ(study->mixture.takes[0].analyses, 3);
  EXPECT_DOUBLE_EQ(study->mixture.takes[0].mean_f1, 1.0);
  EXPECT_DOUBLE_EQ(study->speed_minima.takes[0].mean_f1, 1.0);
  EXPECT_GT(study->mixture.takes[0].boundaries, 5.0);
  EXPECT_FALSE(partner_study({takes[0]}, {}).ok());
}

TEST(SegmentationStudy, VariantsMapBackToOriginalTime) {
  const std::vector<NamedMotion> pair = demo_pair();
  const std::vector<Variant> slow = tempo_variants(pair, {2.0}, true);
  ASSERT_EQ(slow.size(), 1u);
  EXPECT_NEAR(slow[0].inputs[0].motion.duration(), 2.0 * pair[0].motion.duration(), 0.01);
  EXPECT_DOUBLE_EQ(slow[0].to_original[1](3.0), 1.5);
  const std::vector<Variant> one = tempo_variants(pair, {3.0}, false);
  EXPECT_DOUBLE_EQ(one[0].to_original[1](3.0), 3.0);  // the other performer is unchanged
  const std::vector<Variant> warped = warp_variants(pair, 1, {4});
  const TimeWarp w = smooth_time_warp(pair[1].motion.duration(), pair[1].motion.frame_time, 4);
  EXPECT_DOUBLE_EQ(warped[0].to_original[1](2.0), w.source_time(2.0));
  const std::vector<Variant> rates = rate_variants(pair, {30.0});
  EXPECT_NEAR(rates[0].inputs[0].motion.fps(), 30.0, 1e-9);
  const std::vector<Variant> noisy = noise_variants(pair, {2.0}, 1);
  EXPECT_GT(rms_joint_distance(noisy[0].inputs[0].motion, pair[0].motion), 0.001);
}

TEST(SegmentationStudy, TheOriginalAgreesWithItselfAndDtwRecoversAWarp) {
  const std::vector<NamedMotion> pair = demo_pair();
  auto rows = variant_study(pair, warp_variants(pair, 1, {2}), {}, 0.05);
  ASSERT_TRUE(rows.ok()) << rows.error().what();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0].name, "original");
  EXPECT_DOUBLE_EQ((*rows)[0].mixture.total.f1(), 1.0);
  EXPECT_DOUBLE_EQ((*rows)[0].alignment_rms_frames[1], 0.0);
  const Motion& m = pair[1].motion;
  auto rms = warp_recovery_rms_frames(pair[1], smooth_time_warp(m.duration(), m.frame_time, 2), {});
  ASSERT_TRUE(rms.ok());
  EXPECT_LT(*rms, 2.0);
}

}  // namespace
}  // namespace kosei
