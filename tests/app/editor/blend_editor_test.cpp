// The editor's blend (app/editor/blend_editor.h, core/synthesis/ratio_edit.h,
// app/editor/actors.h): adoption of an analysis, live edits through the incremental synthesiser
// giving what synthesise() gives, the time warp that lets the originals follow the blend, and
// undo/redo of edits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "app/editor/actors.h"
#include "app/editor/blend_editor.h"
#include "app/editor/performers.h"
#include "core/analysis/analysis.h"
#include "core/synthesis/ratio_edit.h"
#include "core/synthesis/synthesis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

std::shared_ptr<const Analysis> demo_analysis(bool per_part = false) {
  std::vector<NamedMotion> inputs;
  for (const DemoPerformer& p : testing::cached_demo_pair()) inputs.push_back({p.name, p.motion});
  AnalysisOptions options;
  if (per_part) {
    options.per_part = true;
    options.effectors.assign(kLimbParts.begin(), kLimbParts.end());
  }
  Result<Analysis> a = analyse(std::move(inputs), options);
  EXPECT_TRUE(a.ok()) << (a ? "" : a.error().what());
  return std::make_shared<const Analysis>(std::move(a).value());
}

const std::shared_ptr<const Analysis>& cached_analysis() {
  static const std::shared_ptr<const Analysis> a = demo_analysis();
  return a;
}

// Largest rotation difference (radians) between two motions of the same shape.
double max_rotation_difference(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.rotations.size(), b.rotations.size());
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.rotations.size(), b.rotations.size()); ++i)
    worst = std::max(worst, quat_angle_between(a.rotations[i], b.rotations[i]));
  return worst;
}

TEST(BlendEditor, AdoptsTheEvenBlendAndMatchesSynthesise) {
  BlendEditor editor;
  EXPECT_FALSE(editor.ready());
  ASSERT_TRUE(editor.adopt(cached_analysis()).ok());
  ASSERT_TRUE(editor.ready());
  const RatioShape shape = *ratio_shape(*cached_analysis());
  EXPECT_EQ(editor.ratios(), even_ratios(shape));
  Result<Motion> pure = synthesise(*cached_analysis(), even_ratios(shape));
  ASSERT_TRUE(pure.ok());
  EXPECT_EQ(max_rotation_difference(editor.raw_motion(), *pure), 0.0);
  // The ghost is the same blend without style: the basic motion.
  BlendRatios basic = even_ratios(shape);
  basic.style_gain = 0.0;
  EXPECT_EQ(max_rotation_difference(editor.ghost(), *synthesise(*cached_analysis(), basic)), 0.0);
}

TEST(BlendEditor, AdoptsWantedRatiosOnlyWhenTheyFit) {
  const RatioShape shape = *ratio_shape(*cached_analysis());
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(cached_analysis(), performer_ratios(shape, 1)).ok());
  EXPECT_EQ(editor.ratios(), performer_ratios(shape, 1));
  RatioShape other = shape;
  other.body_segments += 1;
  ASSERT_TRUE(editor.adopt(cached_analysis(), even_ratios(other)).ok());
  // Not the wanted ratios (wrong shape): the current ones are kept.
  EXPECT_EQ(editor.ratios(), performer_ratios(shape, 1));
}

TEST(BlendEditor, SliderEditsEqualAPureSynthesisAndAreUndoable) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(cached_analysis()).ok());
  const BlendRatios start = editor.ratios();
  const long revision = editor.revision();
  // One drag: checkpoint on grab, several values while dragging.
  editor.checkpoint();
  for (double r : {0.6, 0.8, 1.0}) {
    BlendRatios next = editor.ratios();
    set_ratio_value(next, 0, Aspect::Style, 2, r);
    ASSERT_TRUE(editor.set_ratios(next).ok());
  }
  EXPECT_GT(editor.revision(), revision);
  EXPECT_DOUBLE_EQ(ratio_value(editor.ratios(), 0, Aspect::Style, 2), 1.0);
  Result<Motion> pure = synthesise(*cached_analysis(), editor.ratios());
  ASSERT_TRUE(pure.ok());
  EXPECT_EQ(max_rotation_difference(editor.raw_motion(), *pure), 0.0);
  const Motion edited = editor.motion();
  EXPECT_GT(max_rotation_difference(edited, *synthesise(*cached_analysis(), start)), 1e-3);

  ASSERT_TRUE(editor.undo());  // the whole drag is one step
  EXPECT_EQ(editor.ratios(), start);
  EXPECT_FALSE(editor.can_undo());
  EXPECT_EQ(max_rotation_difference(editor.raw_motion(), *synthesise(*cached_analysis(), start)),
            0.0);
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(max_rotation_difference(editor.motion(), edited), 0.0);
  EXPECT_FALSE(editor.redo());
}

TEST(BlendEditor, InvalidRatiosLeaveTheBlendUnchanged) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(cached_analysis()).ok());
  const BlendRatios before = editor.ratios();
  BlendRatios bad = before;
  set_ratio_value(bad, 0, Aspect::StopPose, 1, 5.0);  // beyond kMaxBlendWeight
  const Status s = editor.set_ratios(bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().what().find("stop_pose 1"), std::string::npos) << s.error().what();
  EXPECT_EQ(editor.ratios(), before);
}

TEST(BlendEditor, AGrabWithoutChangeLeavesNoUndoStep) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(cached_analysis()).ok());
  editor.checkpoint();
  editor.discard_unchanged_checkpoint();
  EXPECT_FALSE(editor.can_undo());
}

TEST(BlendEditor, TheOriginalsFollowTheBlendThroughTheTimeWarp) {
  const std::shared_ptr<const Analysis>& a = cached_analysis();
  const RatioShape shape = *ratio_shape(*a);
  BlendEditor editor;
  // With every ratio on performer k, blend frame t is performer k's frame t.
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(editor.adopt(a, performer_ratios(shape, k)).ok());
    for (double t : {0.0, 10.0, 123.5, 400.0})
      EXPECT_NEAR(editor.performer_frame(k, t), t, 1e-9) << "k=" << k << " t=" << t;
  }
  // Even blend: every body boundary of the blend maps onto each performer's own stop frame.
  ASSERT_TRUE(editor.adopt(a).ok());
  const std::vector<double>& e = editor.synthesiser().boundary_frames(0);
  const CorrespondingBoundaries& list = editor.synthesiser().setup().lists[0];
  for (int b = 0; b < list.boundary_count(); ++b)
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(editor.performer_frame(k, e[static_cast<size_t>(b)]),
                  list.frames[static_cast<size_t>(b * 2 + k)], 1e-9);
  // Monotonic: the originals never run backwards.
  double previous = -1.0;
  for (double t = 0.0; t <= e.back(); t += 0.5) {
    const double x = editor.performer_frame(1, t);
    EXPECT_GE(x, previous);
    previous = x;
  }
}

TEST(BlendEditor, PerPartAnalysesGiveOneSliderListPerLimb) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(demo_analysis(true)).ok());
  ASSERT_EQ(list_count(editor.ratios()), 5);
  EXPECT_EQ(list_label(0), "body");
  EXPECT_EQ(list_label(1), "left hand");
  // Master sliders move every list.
  BlendRatios r = editor.ratios();
  set_aspect_value(r, Aspect::Style, 0.25);
  EXPECT_DOUBLE_EQ(aspect_value(r, Aspect::Style), 0.25);
  for (int list = 0; list < 5; ++list)
    for (int e = 0; e < entry_count(r, list, Aspect::Style); ++e)
      EXPECT_DOUBLE_EQ(ratio_value(r, list, Aspect::Style, e), 0.25);
  set_ratio_value(r, 3, Aspect::Style, 0, 0.5);
  EXPECT_TRUE(std::isnan(aspect_value(r, Aspect::Style)));  // mixed
  ASSERT_TRUE(editor.set_ratios(r).ok());
  // The limbs' last stop time has no effect; the body's has.
  EXPECT_FALSE(entry_has_effect(r, 1, Aspect::StopTime, entry_count(r, 1, Aspect::StopTime) - 1));
  EXPECT_TRUE(entry_has_effect(r, 0, Aspect::StopTime, entry_count(r, 0, Aspect::StopTime) - 1));
  EXPECT_FALSE(entry_has_effect(r, 0, Aspect::StopTime, 0));
}

TEST(RatioEdit, AspectKeysRoundTrip) {
  for (Aspect a : kAspects) {
    Aspect parsed = Aspect::Style;
    ASSERT_TRUE(parse_aspect(aspect_key(a), parsed));
    EXPECT_EQ(parsed, a);
  }
  Aspect unused;
  EXPECT_FALSE(parse_aspect("tempo", unused));
}

// The blend actor appears in the scene with the adopted blend, and playback follows it.
TEST(Actors, TheBlendIsAActorAndTheOriginalsFollowIt) {
  AppState state;
  for (const DemoPerformer& p : testing::cached_demo_pair())
    add_performer(state, p.name, "demo", p.motion);
  state.analysis.result = cached_analysis();
  ASSERT_TRUE(
      state.blend.adopt(cached_analysis(), performer_ratios(*ratio_shape(*cached_analysis()), 1))
          .ok());
  sync_blend_actors(state);
  ASSERT_EQ(actors(state).size(), 3u);
  EXPECT_EQ(actors(state).back(), &state.blend_actor);
  EXPECT_EQ(state.blend_actor.motion.frame_count, state.blend.motion().frame_count);
  ASSERT_TRUE(playing_aligned(state));
  // All ratios on performer 1: performer 1's frame is the blend's frame; performer 0 follows
  // through the alignment (its frame differs where the two dancers' timings differ).
  state.playback.time = 300 * state.blend.motion().frame_time;
  EXPECT_EQ(shown_frame(state, state.blend_actor), 300);
  EXPECT_EQ(shown_frame(state, state.performers[1]), 300);
  const int f0 = shown_frame(state, state.performers[0]);
  EXPECT_NEAR(state.blend.performer_frame(0, 300.0), f0, 0.5 + 1e-9);
  state.view.show_blend = false;
  EXPECT_EQ(actors(state).size(), 2u);
  state.view.aligned = false;
  EXPECT_EQ(shown_frame(state, state.performers[0]), 300);
}

}  // namespace
}  // namespace kosei
