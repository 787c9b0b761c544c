// Ratio settings (the CLI's and the Python module's ratio options): every refused setting names
// itself, then masters and overrides land on exactly the entries they name.
#include "core/synthesis/ratio_settings.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kosei {
namespace {

// Two performers, 3 body segments; per-part: limbs with 2, 4, 1 and 3 segments.
RatioShape shape(bool per_part) {
  RatioShape s{2, 3, {}};
  if (per_part) s.limb_segments = {2, 4, 1, 3};
  return s;
}

std::string refusal(const RatioSettings& s, bool per_part = false) {
  auto r = apply_ratio_settings(equal_ratios(shape(per_part)), s);
  return r ? "" : r.error().what();
}

RatioSettings with_override(int list, Aspect aspect, int entry, GivenWeights w) {
  RatioSettings s;
  s.overrides.push_back({list, aspect, entry, std::move(w)});
  return s;
}

TEST(RatioSettingsValidity, RefusesEntriesOutsideTheAnalysis) {
  EXPECT_EQ(refusal(with_override(0, Aspect::Style, 3, {0.5})),
            "style: segment 3 of the body does not exist, it has 3 segments (0 to 2)");
  EXPECT_EQ(refusal(with_override(0, Aspect::StopPose, -1, {0.5})),
            "stop pose: boundary -1 of the body does not exist, it has 4 boundaries (0 to 3)");
  EXPECT_EQ(refusal(with_override(1, Aspect::Style, 0, {0.5})),
            "style: list 1 does not exist; the analysis has only the body's list (0; limbs need "
            "per-part mode)");
  EXPECT_EQ(refusal(with_override(5, Aspect::Style, 0, {0.5}), true),
            "style: list 5 does not exist; the analysis has 5 lists (0 to 4)");
  EXPECT_EQ(refusal(with_override(3, Aspect::StopTime, 2, {0.5}), true),
            "stop time: boundary 2 of the left foot's list does not exist, it has 2 "
            "boundaries (0 to 1)");
}

TEST(RatioSettingsValidity, RefusesWrongWeightCountsAndNonFiniteNumbers) {
  RatioSettings s;
  s.master[static_cast<int>(Aspect::Style)] = GivenWeights{0.2, 0.3, 0.5};
  EXPECT_EQ(refusal(s),
            "style needs one ratio (performer 0's weight) or 2 weights (one per performer), got 3");
  s.master[static_cast<int>(Aspect::Style)] = GivenWeights{};
  EXPECT_EQ(refusal(s),
            "style needs one ratio (performer 0's weight) or 2 weights (one per performer), got 0");
  s.master[static_cast<int>(Aspect::Style)].reset();
  s.master[static_cast<int>(Aspect::StopTime)] = GivenWeights{NAN};
  EXPECT_EQ(refusal(s), "stop time: weight 0 is not a finite number");
  EXPECT_EQ(refusal(with_override(0, Aspect::StopPose, 1, {0.5, INFINITY})),
            "stop pose of boundary 1 of the body: weight 1 is not a finite number");
  RatioSettings g;
  g.style_gain = NAN;
  EXPECT_EQ(refusal(g), "style gain is not a finite number");
}

TEST(RatioSettings, NothingGivenKeepsTheBase) {
  const BlendRatios base = equal_ratios(shape(true));
  auto r = apply_ratio_settings(base, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, base);
}

TEST(RatioSettings, MastersSetEveryListAndOverridesOnlyTheirEntry) {
  RatioSettings s;
  s.master[static_cast<int>(Aspect::StopTime)] = GivenWeights{0.8};
  s.master[static_cast<int>(Aspect::Style)] = GivenWeights{1.5, -0.5};
  s.style_gain = 2.0;
  s.overrides.push_back({0, Aspect::Style, 1, {0.25}});
  s.overrides.push_back({2, Aspect::StopPose, 4, {0.0, 1.0}});
  s.overrides.push_back({0, Aspect::Style, 1, {0.125}});  // a later override wins
  auto r = apply_ratio_settings(equal_ratios(shape(true)), s);
  ASSERT_TRUE(r.ok()) << r.error().what();
  BlendRatios expected = equal_ratios(shape(true));
  set_every_entry(expected, &ListRatios::stop_time, performer_weights(2, 0.8));
  set_every_entry(expected, &ListRatios::style, std::vector<double>{1.5, -0.5});
  expected.style_gain = 2.0;
  expected.body.style[2] = 0.125;
  expected.body.style[3] = 0.875;
  expected.limbs[1].stop_pose[8] = 0.0;
  expected.limbs[1].stop_pose[9] = 1.0;
  EXPECT_EQ(*r, expected);
  EXPECT_EQ(problem_of(validate_ratios(*r, shape(true))), "");
}

TEST(RatioSettings, OneRatioSpreadsOverThreePerformersLikeTheCli) {
  RatioSettings s;
  s.master[static_cast<int>(Aspect::StopPose)] = GivenWeights{0.4};
  auto r = apply_ratio_settings(equal_ratios({3, 2, {}}), s);
  ASSERT_TRUE(r.ok());
  for (int e = 0; e < 3; ++e)
    EXPECT_EQ(std::vector<double>(entry_weights(r->body.stop_pose, e, 3).begin(),
                                  entry_weights(r->body.stop_pose, e, 3).end()),
              performer_weights(3, 0.4));
}

}  // namespace
}  // namespace kosei
