// The blend as the CLI and the Python module write it: the same motion as the synthesiser or
// the clean-up alone, the report of every stage, and errors passed on.
#include "core/contacts/blend_output.h"

#include <gtest/gtest.h>

#include "core/contacts/blend_contacts.h"
#include "core/synthesis/synthesis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

const Analysis& demo_analysis() {
  static const Analysis a = [] {
    const auto& pair = testing::cached_demo_pair();
    std::vector<NamedMotion> in;
    for (const DemoPerformer& p : pair) in.push_back({p.name, p.motion});
    return analyse(std::move(in), {}).value();
  }();
  return a;
}

TEST(BlendOutput, IsTheSynthesiserOrTheCleanUpWithEveryStageMeasured) {
  const Analysis& a = demo_analysis();
  const BlendRatios r = uniform_ratios(ratio_shape(a).value(), 0.7, 0.4, 0.5);
  const Synthesiser s = Synthesiser::create(a, r).value();
  const auto contacts = performer_contacts(a).value();
  const CleanedBlend cleaned = clean_blend(a, s, contacts).value();

  auto raw = blend_output(a, r, false);
  ASSERT_TRUE(raw.ok()) << raw.error().what();
  EXPECT_EQ(raw->motion.rotations, s.motion().rotations);
  EXPECT_EQ(raw->motion.root_positions, s.motion().root_positions);
  EXPECT_FALSE(raw->cleanup);
  EXPECT_EQ(raw->cleanup_strength, 0.0);

  auto clean = blend_output(a, r, true);
  ASSERT_TRUE(clean.ok()) << clean.error().what();
  EXPECT_EQ(clean->motion.rotations, cleaned.motion.rotations);
  EXPECT_EQ(clean->motion.root_positions, cleaned.motion.root_positions);
  EXPECT_NE(clean->motion.rotations, raw->motion.rotations);  // the feet were pinned
  EXPECT_TRUE(clean->cleanup);
  EXPECT_EQ(clean->cleanup_strength, blend_cleanup_strength(r));
  EXPECT_GT(clean->cleanup_strength, 0.0);

  // Both measure every stage alike, whether or not the output is cleaned.
  const BlendContactReport report = blend_contact_report(a, s, contacts, cleaned);
  for (const BlendOutput* out : {&*raw, &*clean}) {
    ASSERT_EQ(out->report.inputs.size(), 2u);
    EXPECT_EQ(out->report.raw.sliding_cm_per_s, report.raw.sliding_cm_per_s);
    EXPECT_EQ(out->report.cleaned.sliding_cm_per_s, report.cleaned.sliding_cm_per_s);
    EXPECT_EQ(out->report.cleaned.penetration_max_cm, report.cleaned.penetration_max_cm);
    EXPECT_EQ(out->report.inputs[1].sliding_cm_per_s, report.inputs[1].sliding_cm_per_s);
    for (int foot = 0; foot < 2; ++foot)
      EXPECT_EQ(out->contact_counts[foot],
                static_cast<int>(cleaned.contacts.feet[foot].intervals.size()));
  }
  EXPECT_GT(clean->contact_counts[0], 0);
}

TEST(BlendOutput, PassesOnTheSynthesisErrors) {
  const Analysis& a = demo_analysis();
  BlendRatios r = uniform_ratios(ratio_shape(a).value(), 0.5, 0.5, 0.5);
  r.style_gain = 5.0;
  auto out = blend_output(a, r, true);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().what().find("style gain 5"), std::string::npos) << out.error().what();
}

}  // namespace
}  // namespace kosei
