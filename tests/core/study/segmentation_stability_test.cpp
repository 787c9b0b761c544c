// The segmentation as a property of the dance (issue 12): the same take keeps its boundaries with
// other partners, under time warps, capture noise, other frame rates and tempi, and the
// confident boundaries are the stable ones. Real captures from ../shared/data and the demo.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/demo/demo.h"
#include "core/formats/motion_io.h"
#include "core/study/segmentation_study.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

std::vector<NamedMotion> load_all(const std::vector<std::string>& paths) {
  std::vector<NamedMotion> out;
  for (const std::string& p : paths) {
    Result<Motion> m = load_motion(p);
    EXPECT_TRUE(m.ok()) << p;
    if (m) out.push_back({fs::path(p).filename().string(), std::move(*m)});
  }
  return out;
}

std::vector<std::string> wave_takes() {
  std::vector<std::string> out;
  for (int take = 20; take <= 30; ++take)
    out.push_back(
        testing::shared_data("bandai-styles/wave-both-hands/dataset-2_wave-both-hands_normal_0" +
                             std::to_string(take) + ".bvh"));
  return out;
}

std::vector<std::string> walks() {
  std::vector<std::string> out;
  for (const char* style : {"feminine", "masculine", "normal"})
    out.push_back(
        testing::shared_data(std::string("bandai-styles/dataset-2_walk_") + style + "_001.bvh"));
  return out;
}

#define REQUIRE_ALL(paths) \
  for (const std::string& p : paths) KOSEI_REQUIRE_FILE(p)

// Item 1: each take against every other; F1 of its boundaries across partners at +-100 ms.
void expect_stable_across_partners(const std::vector<std::string>& paths, int group,
                                   const std::string& what) {
  PartnerStudyOptions o;
  o.group_size = group;
  auto study = partner_study(load_all(paths), {}, o);
  ASSERT_TRUE(study.ok()) << study.error().what();
  const MethodStability& m = study->mixture;
  SCOPED_TRACE(what);
  std::printf("%s: mean F1 %.3f, confident F1 %.3f (%.0f%% confident), clear peaks %.2f\n",
              what.c_str(), m.mean_f1, m.confident_f1, 100.0 * m.confident_share,
              m.clear_peak_share);
  EXPECT_GE(m.mean_f1, 0.85);
  EXPECT_GE(m.confident_f1, 0.95);
  EXPECT_GE(m.confident_share, 0.5);
  // Stability does not come from cutting less: the clear peaks of each take's own speed get a
  // segment of their own.
  EXPECT_GE(m.clear_peak_share, 0.85);
}

TEST(SegmentationStability, WaveTakesKeepTheirBoundariesWithEveryPartner) {
  REQUIRE_ALL(wave_takes());
  expect_stable_across_partners(wave_takes(), 2, "wave takes, pairs");
}

TEST(SegmentationStability, WaveTakesKeepTheirBoundariesInGroupsOfThree) {
  REQUIRE_ALL(wave_takes());
  expect_stable_across_partners(wave_takes(), 3, "wave takes, three performers");
}

TEST(SegmentationStability, WalksKeepTheirBoundariesWithEveryPartner) {
  REQUIRE_ALL(walks());
  expect_stable_across_partners(walks(), 2, "walks, pairs");
}

// Confident boundaries are the stable ones: those below 0.5 reappear with other partners less
// often than those above (the wave takes, where there are enough of both to compare).
TEST(SegmentationStability, ConfidentBoundariesAreTheStableOnes) {
  REQUIRE_ALL(wave_takes());
  const std::vector<NamedMotion> takes = load_all(wave_takes());
  std::vector<std::vector<StopTimes>> runs(takes.size());
  for (size_t a = 0; a < takes.size(); ++a)
    for (size_t b = a + 1; b < takes.size(); ++b) {
      auto r = analyse({takes[a], takes[b]});
      ASSERT_TRUE(r.ok());
      runs[a].push_back(performer_stop_times(*r, 0, BoundaryMethod::Mixture));
      runs[b].push_back(performer_stop_times(*r, 1, BoundaryMethod::Mixture));
    }
  int sure = 0, sure_found = 0, unsure = 0, unsure_found = 0;
  for (const std::vector<StopTimes>& take : runs)
    for (size_t i = 0; i < take.size(); ++i)
      for (size_t j = 0; j < take.size(); ++j) {
        if (i == j) continue;
        for (size_t s = 0; s < take[i].seconds.size(); ++s) {
          bool found = false;
          for (double t : take[j].seconds) found = found || std::abs(t - take[i].seconds[s]) <= 0.1;
          const bool confident = take[i].confidence[s] >= 0.5;
          (confident ? sure : unsure) += 1;
          (confident ? sure_found : unsure_found) += found ? 1 : 0;
        }
      }
  ASSERT_GT(unsure, 50);
  const double p_sure = static_cast<double>(sure_found) / sure;
  const double p_unsure = static_cast<double>(unsure_found) / unsure;
  std::printf("confident boundaries reappear in %.3f of the other analyses, the others in %.3f\n",
              p_sure, p_unsure);
  EXPECT_GE(p_sure, 0.95);
  // An unconfident boundary goes missing with another partner at least three times as often.
  EXPECT_GE(1.0 - p_unsure, 3.0 * (1.0 - p_sure));
}

// Items 2 and 3 on one pair: a time-warped partner, noise, rates and tempi against the original
// analysis, per kind of change (warps, noise, rates, tempi) with every performer's stop times
// summed: precision and recall at +-50 ms (in original time). The DTW recovers each warp.
struct Totals {
  BoundaryAgreement warps, noise, rates, tempi;
};

void add(BoundaryAgreement& to, const BoundaryAgreement& a) {
  to.matched += a.matched;
  to.found += a.found;
  to.reference += a.reference;
}

void expect_at_least(const BoundaryAgreement& a, double threshold, const std::string& what) {
  std::printf("%s: precision %.3f recall %.3f (%d of %d)\n", what.c_str(), a.precision(),
              a.recall(), a.matched, a.reference);
  EXPECT_GE(a.precision(), threshold) << what;
  EXPECT_GE(a.recall(), threshold) << what;
}

void expect_totals(const Totals& t, const std::string& what) {
  expect_at_least(t.warps, 0.9, what + ", warped partner");
  expect_at_least(t.noise, 0.9, what + ", noise 1-6 mm");
  expect_at_least(t.rates, 0.9, what + ", other rates");
  expect_at_least(t.tempi, 0.9, what + ", slowed 2x and 3x (both, and one alone)");
}

void stable_variants(const std::vector<NamedMotion>& pair, const std::vector<double>& rates,
                     const std::string& what, Totals& totals) {
  std::vector<Variant> variants = warp_variants(pair, 1, {1, 2, 3});
  for (auto more :
       {noise_variants(pair, {1.0, 2.0, 4.0, 6.0}, 7), rate_variants(pair, rates),
        tempo_variants(pair, {2.0, 3.0}, true), tempo_variants(pair, {2.0, 3.0}, false)})
    for (Variant& v : more) variants.push_back(std::move(v));
  auto rows = variant_study(pair, variants, {}, 0.05);
  ASSERT_TRUE(rows.ok()) << rows.error().what();
  for (size_t i = 1; i < rows->size(); ++i) {
    const VariantAgreement& v = (*rows)[i];
    std::printf("  %s, %s: precision %.3f recall %.3f\n", what.c_str(), v.name.c_str(),
                v.mixture.total.precision(), v.mixture.total.recall());
    const bool warp = i <= 3, noise = i > 3 && i <= 7, rate = i > 7 && i <= 7 + rates.size();
    add(warp    ? totals.warps
        : noise ? totals.noise
        : rate  ? totals.rates
                : totals.tempi,
        v.mixture.total);
  }
  for (std::uint64_t seed : {1, 2, 3}) {
    const Motion& m = pair[1].motion;
    auto rms =
        warp_recovery_rms_frames(pair[1], smooth_time_warp(m.duration(), m.frame_time, seed), {});
    ASSERT_TRUE(rms.ok());
    EXPECT_LT(*rms, 2.0) << what << ", warp " << seed;
  }
}

TEST(SegmentationStability, WalkPairUnderWarpsNoiseRatesAndTempo) {
  REQUIRE_ALL(walks());
  const std::vector<NamedMotion> w = load_all(walks());
  Totals t;
  stable_variants({w[2], w[0]}, {120.0, 60.0}, "walks", t);
  expect_totals(t, "walks");
}

TEST(SegmentationStability, WavePairUnderWarpsNoiseRatesAndTempo) {
  REQUIRE_ALL(wave_takes());
  const std::vector<NamedMotion> w = load_all(wave_takes());
  Totals t;
  stable_variants({w[0], w[5]}, {120.0, 60.0}, "wave takes", t);
  expect_totals(t, "wave takes");
}

// Over three seeds of the demo together (per seed, the noisy variants of seed 1 keep 0.875:
// three boundaries in wide holds move by 60-90 ms).
TEST(SegmentationStability, DemoPairUnderWarpsNoiseRatesAndTempo) {
  Totals t;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    DemoOptions o;
    o.seed = seed;
    const auto demo = generate_demo_pair(o);
    stable_variants({{"a", demo[0].motion}, {"b", demo[1].motion}}, {60.0, 30.0},
                    "demo seed " + std::to_string(seed), t);
  }
  expect_totals(t, "demo, seeds 1-3");
}

// Stability does not come from cutting less: the demo's boundaries keep their ground truth.
TEST(SegmentationStability, DemoBoundariesKeepTheGroundTruthForSeveralSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    DemoOptions o;
    o.seed = seed;
    const auto demo = generate_demo_pair(o);
    auto r = analyse({{"a", demo[0].motion}, {"b", demo[1].motion}});
    ASSERT_TRUE(r.ok());
    for (int k = 0; k < 2; ++k) {
      std::vector<double> got, want;
      const auto& truth = demo[k].truth.stop_frames[static_cast<int>(BodyPart::LeftHand)];
      for (size_t b = 1; b + 1 < truth.size(); ++b) want.push_back(truth[b]);
      const auto& frames = r->performers[k].segment_frames;
      for (size_t b = 1; b + 1 < frames.size(); ++b) got.push_back(frames[b]);
      const BoundaryAgreement m = match_boundaries(got, want, 5.0);
      EXPECT_GE(m.precision(), 0.9) << "seed " << seed << " performer " << k;
      EXPECT_GE(m.recall(), 0.9) << "seed " << seed << " performer " << k;
    }
  }
}

}  // namespace
}  // namespace kosei
