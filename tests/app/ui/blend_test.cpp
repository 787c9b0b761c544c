// The blend panel's row model and edit helpers (app/ui/blend.h), without a window.
#include "app/ui/blend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/analysis/analysis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// Two performers; the body with 3 segments, in per-part mode four limbs of 2, 4, 1, 3 segments.
BlendRatios per_part_ratios() {
  RatioShape shape;
  shape.performers = 2;
  shape.body_segments = 3;
  shape.limb_segments = {2, 4, 1, 3};
  return uniform_ratios(shape, 0.3, 0.7, 0.9);
}

std::shared_ptr<const Analysis> demo_analysis() {
  static const std::shared_ptr<const Analysis> analysis = [] {
    const auto& pair = testing::cached_demo_pair();
    auto r = analyse({{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}});
    EXPECT_TRUE(r.ok()) << r.error().what();
    return std::make_shared<const Analysis>(std::move(r.value()));
  }();
  return analysis;
}

// An app state with two performers and the demo pair's blend adopted.
AppState ready_state() {
  AppState state;
  state.performers.resize(2);
  state.analysis.result = demo_analysis();
  EXPECT_TRUE(state.blend.adopt(demo_analysis()).ok());
  return state;
}

TEST(BlendRows, StartRowThenOneRowPerSegment) {
  const BlendRatios r = per_part_ratios();
  EXPECT_EQ(blend_row_count(r, 0), 4);
  EXPECT_EQ(blend_row_count(r, 2), 5);  // right hand: 4 segments
  EXPECT_EQ(blend_row_count(r, 3), 2);
  EXPECT_EQ(row_segment(0), -1);
  EXPECT_EQ(row_segment(3), 2);
  EXPECT_EQ(segment_row(r, 0, 2), 3);
  EXPECT_EQ(segment_row(r, 0, 3), -1);  // the body has segments 0..2
  EXPECT_EQ(segment_row(r, 0, -1), -1);
  EXPECT_EQ(segment_row(r, 2, 3), 4);
}

TEST(BlendRows, StartRowHasOnlyTheFirstStopPose) {
  const BlendRatios r = per_part_ratios();
  for (int list = 0; list < list_count(r); ++list) {
    EXPECT_EQ(row_entry(r, list, 0, Aspect::StopPose), 0);
    EXPECT_EQ(row_entry(r, list, 0, Aspect::StopTime), -1);
    EXPECT_EQ(row_entry(r, list, 0, Aspect::Style), -1);
  }
}

TEST(BlendRows, SegmentRowEditsItsStyleAndItsEndBoundary) {
  const BlendRatios r = per_part_ratios();
  EXPECT_EQ(row_entry(r, 0, 2, Aspect::Style), 1);
  EXPECT_EQ(row_entry(r, 0, 2, Aspect::StopTime), 2);
  EXPECT_EQ(row_entry(r, 0, 2, Aspect::StopPose), 2);
  // The body's last stop time sets the blend's length; a limb's last one has no effect.
  EXPECT_EQ(row_entry(r, 0, 3, Aspect::StopTime), 3);
  EXPECT_EQ(row_entry(r, 1, 2, Aspect::StopTime), -1);
  EXPECT_EQ(row_entry(r, 1, 2, Aspect::StopPose), 2);
  EXPECT_EQ(row_entry(r, 1, 2, Aspect::Style), 1);
}

TEST(BlendRows, ResetRowTouchesOnlyItsEntries) {
  BlendRatios r = per_part_ratios();
  reset_row(r, 2, 3);
  EXPECT_DOUBLE_EQ(ratio_value(r, 2, Aspect::Style, 2), 0.5);
  EXPECT_DOUBLE_EQ(ratio_value(r, 2, Aspect::StopTime, 3), 0.5);
  EXPECT_DOUBLE_EQ(ratio_value(r, 2, Aspect::StopPose, 3), 0.5);
  EXPECT_DOUBLE_EQ(ratio_value(r, 2, Aspect::Style, 1), 0.9);
  EXPECT_DOUBLE_EQ(ratio_value(r, 2, Aspect::StopTime, 2), 0.3);
  EXPECT_DOUBLE_EQ(ratio_value(r, 2, Aspect::StopPose, 4), 0.7);
  EXPECT_DOUBLE_EQ(ratio_value(r, 0, Aspect::Style, 2), 0.9);  // other lists untouched
  EXPECT_DOUBLE_EQ(list_ratios(r, 2).style[5], 0.5);           // performer 1 gets 1 - 0.5
  BlendRatios start = per_part_ratios();
  reset_row(start, 0, 0);
  EXPECT_DOUBLE_EQ(ratio_value(start, 0, Aspect::StopPose, 0), 0.5);
  EXPECT_DOUBLE_EQ(ratio_value(start, 0, Aspect::StopTime, 0), 0.3);  // no effect: kept
}

TEST(BlendPanel, WeightRangeAndWidth) {
  EXPECT_EQ(weight_range(false).lo, 0.0);
  EXPECT_EQ(weight_range(false).hi, 1.0);
  EXPECT_EQ(weight_range(true).lo, kMinBlendWeight);
  EXPECT_EQ(weight_range(true).hi, kMaxBlendWeight);
  for (float w : {640.0f, 1280.0f, 1920.0f, 3840.0f}) {
    EXPECT_GE(blend_panel_width(w), 330.0f);
    EXPECT_LE(blend_panel_width(w), 360.0f);
  }
}

TEST(BlendPanel, CaptionNamesBothEnds) {
  const WeightCaption two = weight_caption({"Ana", "Ben"});
  EXPECT_EQ(two.high, "Ana");  // weight 1 = performer 0
  EXPECT_EQ(two.low, "Ben");
  const WeightCaption three = weight_caption({"Ana", "Ben", "Cy"});
  EXPECT_EQ(three.high, "Ana");
  EXPECT_EQ(three.low, "the others");
}

TEST(BlendPanel, NotReadyReasons) {
  AppState state;
  state.performers.resize(1);
  EXPECT_NE(blend_not_ready_reason(state).find("two performers"), std::string::npos);
  state.performers.resize(2);
  state.analysis.status.running = true;
  EXPECT_NE(blend_not_ready_reason(state).find("analysing"), std::string::npos);
  state.analysis.status.running = false;
  state.analysis.status.error = "DTW exploded";
  EXPECT_NE(blend_not_ready_reason(state).find("DTW exploded"), std::string::npos);
  EXPECT_EQ(blend_not_ready_reason(ready_state()), "");
}

TEST(BlendPanel, EditIsOneUndoStepAndFailuresAreReported) {
  AppState state = ready_state();
  const BlendRatios even = state.blend.ratios();
  BlendRatios edited = even;
  set_aspect_value(edited, Aspect::Style, 1.0);
  ASSERT_TRUE(apply_blend_edit(state, edited));
  EXPECT_EQ(state.blend.ratios(), edited);
  EXPECT_TRUE(state.blend.can_undo());
  ASSERT_TRUE(undo_blend_edit(state));
  EXPECT_EQ(state.blend.ratios(), even);
  EXPECT_FALSE(state.blend.can_undo());
  ASSERT_TRUE(redo_blend_edit(state));
  EXPECT_EQ(state.blend.ratios(), edited);
  EXPECT_FALSE(redo_blend_edit(state));

  // An edit that changes nothing leaves no step behind.
  ASSERT_TRUE(undo_blend_edit(state));
  ASSERT_TRUE(apply_blend_edit(state, even));
  EXPECT_FALSE(state.blend.can_undo());

  // Out of bounds: refused, the blend and the history unchanged, the error kept.
  BlendRatios bad = even;
  set_aspect_value(bad, Aspect::StopPose, kMaxBlendWeight + 1.0);
  EXPECT_FALSE(apply_blend_edit(state, bad));
  EXPECT_EQ(state.blend.ratios(), even);
  EXPECT_FALSE(state.blend.can_undo());
  EXPECT_FALSE(state.blend_view.error.empty());
  ASSERT_TRUE(apply_blend_ratios(state, edited));
  EXPECT_TRUE(state.blend_view.error.empty());
}

}  // namespace
}  // namespace kosei
