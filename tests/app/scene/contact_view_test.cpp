// Ground contacts in the editor (app/editor/blend_editor.h, app/editor/incremental_cleanup.h,
// app/scene/actor_contacts.h): the cleaned blend the user sees against the synthesiser's, the
// clean-up toggle, incremental cleaning against a full clean-up, the contacts on the playback
// clock, the floor markers, and the script commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "app/editor/actors.h"
#include "app/editor/app_commands.h"
#include "app/editor/blend_editor.h"
#include "app/editor/incremental_cleanup.h"
#include "app/editor/performers.h"
#include "app/editor/script_runner.h"
#include "app/scene/actor_contacts.h"
#include "app/scene/frame.h"
#include "app/scene/layout.h"
#include "app/script/script.h"
#include "core/analysis/analysis.h"
#include "core/contacts/blend_cleanup.h"
#include "core/contacts/foot_cleanup.h"
#include "core/formats/bvh.h"
#include "core/model/motion_height.h"
#include "core/session/session.h"
#include "core/synthesis/ratio_edit.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::max_displacement;

const std::shared_ptr<const Analysis>& demo_analysis() {
  static const std::shared_ptr<const Analysis> a = [] {
    std::vector<NamedMotion> inputs;
    for (const DemoPerformer& p : testing::cached_demo_pair()) inputs.push_back({p.name, p.motion});
    Result<Analysis> r = analyse(std::move(inputs));
    EXPECT_TRUE(r.ok()) << (r ? "" : r.error().what());
    return std::make_shared<const Analysis>(std::move(r).value());
  }();
  return a;
}

const BodyMap& blend_map(const BlendEditor& editor) {
  return editor.analysis()->performers[static_cast<size_t>(editor.analysis()->reference)].map;
}

// True when frame f of a and b hold the same bits (root, rotations, translations).
bool same_frame(const Motion& a, const Motion& b, int f) {
  const auto j = static_cast<size_t>(a.joint_count());
  const auto at = static_cast<size_t>(f);
  if (a.root_positions[at] != b.root_positions[at]) return false;
  for (size_t i = at * j; i < (at + 1) * j; ++i) {
    if (a.rotations[i].coeffs() != b.rotations[i].coeffs()) return false;
    if (!a.translations.empty() && a.translations[i] != b.translations[i]) return false;
  }
  return true;
}

// The frames where a and b (of equal shape) differ.
std::vector<int> differing_frames(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.frame_count, b.frame_count);
  std::vector<int> out;
  for (int f = 0; f < std::min(a.frame_count, b.frame_count); ++f)
    if (!same_frame(a, b, f)) out.push_back(f);
  return out;
}

// The full clean-up of the editor's raw blend with its contacts.
Motion fully_cleaned(const BlendEditor& editor) {
  Motion m = editor.raw_motion();
  EXPECT_TRUE(clean_foot_contacts(m, blend_map(editor), *editor.contacts()).ok());
  return m;
}

TEST(ContactEditor, TheCleanedBlendDiffersFromTheRawOnlyAroundContacts) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(demo_analysis()).ok());
  ASSERT_TRUE(editor.contact_cleanup());
  ASSERT_EQ(editor.contact_error(), "");
  ASSERT_NE(editor.contacts(), nullptr);
  ASSERT_EQ(editor.performer_contacts().size(), 2u);
  ASSERT_TRUE(editor.cleaned());
  const Motion& raw = editor.raw_motion();
  const GroundContacts& contacts = *editor.contacts();
  ASSERT_FALSE(contacts.feet[0].intervals.empty());
  ASSERT_FALSE(contacts.feet[1].intervals.empty());
  const int window = cleanup_window_frames({}, raw.fps());
  const std::vector<int> changed = differing_frames(editor.motion(), raw);
  ASSERT_FALSE(changed.empty());
  int inside = 0;
  for (int f : changed) {
    bool near = false;
    for (const FootContacts& foot : contacts.feet)
      for (const ContactInterval& c : foot.intervals) {
        near = near || (f >= c.first - window && f <= c.last + window);
        inside += f >= c.first && f <= c.last;
      }
    EXPECT_TRUE(near) << "frame " << f << " changed away from every contact";
  }
  EXPECT_GT(inside, 0);
  // And it is exactly the full clean-up of the raw blend.
  EXPECT_TRUE(differing_frames(editor.motion(), fully_cleaned(editor)).empty());

  editor.set_contact_cleanup(false);
  EXPECT_FALSE(editor.cleaned());
  EXPECT_EQ(&editor.motion(), &editor.raw_motion());
}

TEST(ContactEditor, TogglingTheCleanUpBumpsTheRevisionAndSwitchesTheMotion) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(demo_analysis()).ok());
  const Motion cleaned = editor.motion();
  long revision = editor.revision();
  editor.set_contact_cleanup(true);  // already on: nothing changes
  EXPECT_EQ(editor.revision(), revision);
  editor.set_contact_cleanup(false);
  EXPECT_GT(editor.revision(), revision);
  EXPECT_FALSE(editor.contact_cleanup());
  EXPECT_TRUE(differing_frames(editor.motion(), editor.raw_motion()).empty());
  // Edits while off keep the raw blend; turning it on again cleans the current blend.
  BlendRatios r = editor.ratios();
  set_ratio_value(r, 0, Aspect::Style, 1, 0.2);
  ASSERT_TRUE(editor.set_ratios(r).ok());
  EXPECT_EQ(&editor.motion(), &editor.raw_motion());
  revision = editor.revision();
  editor.set_contact_cleanup(true);
  EXPECT_GT(editor.revision(), revision);
  EXPECT_TRUE(editor.cleaned());
  EXPECT_TRUE(differing_frames(editor.motion(), fully_cleaned(editor)).empty());
  EXPECT_FALSE(differing_frames(editor.motion(), cleaned).empty());
}

TEST(ContactEditor, IncrementalCleaningEqualsTheFullCleanUp) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(demo_analysis()).ok());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  const BlendRatios start = editor.ratios();
  const int segments = entry_count(start, 0, Aspect::Style);
  int partial = 0;
  for (int step = 0; step < 24; ++step) {
    BlendRatios r = editor.ratios();
    const Aspect aspect =
        step % 4 == 3 ? Aspect::StopPose : (step % 2 ? Aspect::StopTime : Aspect::Style);
    const int entries = entry_count(r, 0, aspect);
    const int entry = 1 + static_cast<int>(value(random) * (entries - 2));
    set_ratio_value(r, 0, aspect, std::min(entry, entries - 1), value(random));
    editor.checkpoint();
    ASSERT_TRUE(editor.set_ratios(r).ok());
    ASSERT_NE(editor.contacts(), nullptr);
    ASSERT_TRUE(editor.cleaned());
    partial += editor.last_cleaned_frames() < editor.motion().frame_count;
    ASSERT_TRUE(differing_frames(editor.motion(), fully_cleaned(editor)).empty())
        << "step " << step << " (segments " << segments << ")";
  }
  // Undo and redo take the same path.
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(editor.undo());
    ASSERT_TRUE(differing_frames(editor.motion(), fully_cleaned(editor)).empty()) << "undo " << i;
  }
  ASSERT_TRUE(editor.redo());
  EXPECT_TRUE(differing_frames(editor.motion(), fully_cleaned(editor)).empty());
  // Single-slider edits of stop times and styles re-clean only part of the blend.
  EXPECT_GT(partial, 0);
}

// The editor follows kosei-cli blend near a performer: the clean-up fades out there
// (core/contacts/blend_cleanup.h), so every ratio on performer A shows A's prepared motion, a
// slider leaving 1 moves the blend little, and after every edit the blend shown is clean_blend()'s,
// bit for bit, though the editor re-cleans incrementally where the strength stays the same.
TEST(ContactEditor, TheCleanUpFadesOutTowardsAPerformerAsInTheCli) {
  BlendEditor editor;
  const RatioShape shape = *ratio_shape(*demo_analysis());
  ASSERT_TRUE(editor.adopt(demo_analysis(), performer_ratios(shape, 0)).ok());
  ASSERT_TRUE(editor.cleaned());
  EXPECT_TRUE(differing_frames(editor.motion(), editor.raw_motion()).empty());
  const Motion at_a = editor.motion();
  const PerformerAnalysis& a = demo_analysis()->performers[0];
  const double height = motion_height(a.motion, a.map);
  auto expect_as_cli = [&](const std::string& what) {
    auto cleaned =
        clean_blend(*editor.analysis(), editor.synthesiser(), editor.performer_contacts());
    ASSERT_TRUE(cleaned.ok());
    EXPECT_TRUE(differing_frames(editor.motion(), cleaned->motion).empty()) << what;
  };
  // One style slider leaves 1, goes on into the blend and back.
  for (double r : {0.9999, 0.99, 0.97, 0.9, 0.5, 0.4, 0.97, 1.0}) {
    BlendRatios ratios = performer_ratios(shape, 0);
    set_ratio_value(ratios, 0, Aspect::Style, 2, r);
    ASSERT_TRUE(editor.set_ratios(ratios).ok());
    expect_as_cli("style 2 at " + std::to_string(r));
    if (r == 0.9999) {
      EXPECT_LT(max_displacement(at_a, editor.motion()), 1e-3 * height);
    }
  }
  EXPECT_TRUE(differing_frames(editor.motion(), at_a).empty());
  // Every slider at once, and single sliders within the fade.
  for (double r : {0.9999, 0.98, 0.5, 0.98}) {
    ASSERT_TRUE(editor.set_ratios(uniform_ratios(shape, r, r, r)).ok());
    expect_as_cli("all at " + std::to_string(r));
    BlendRatios ratios = editor.ratios();
    set_ratio_value(ratios, 0, Aspect::StopTime, 3, 0.3);
    ASSERT_TRUE(editor.set_ratios(ratios).ok());
    expect_as_cli("all at " + std::to_string(r) + ", stop time 3 at 0.3");
  }
  ASSERT_TRUE(editor.set_ratios(performer_ratios(shape, 0)).ok());
  EXPECT_TRUE(differing_frames(editor.motion(), at_a).empty());
}

TEST(ContactEditor, ChangedBlendFramesCoverEverySegmentThatChanged) {
  BlendEditor editor;
  ASSERT_TRUE(editor.adopt(demo_analysis()).ok());
  std::vector<std::vector<double>> frames = {editor.synthesiser().boundary_frames(0)};
  const BlendRatios before = editor.ratios();
  const Motion raw = editor.raw_motion();
  BlendRatios r = before;
  set_ratio_value(r, 0, Aspect::Style, 2, 0.9);
  ASSERT_TRUE(editor.set_ratios(r).ok());
  const FrameRange range = changed_blend_frames(frames, before, editor.synthesiser());
  ASSERT_FALSE(range.empty());
  EXPECT_LT(range.last - range.first + 1, raw.frame_count);
  for (int f : differing_frames(raw, editor.raw_motion()))
    EXPECT_TRUE(f >= range.first && f <= range.last) << f;
}

// Two demo performers in the viewer's state with a blend of mixed timing adopted.
AppState demo_state() {
  AppState state;
  for (const DemoPerformer& p : testing::cached_demo_pair())
    add_performer(state, p.name, "demo", p.motion);
  state.analysis.result = demo_analysis();
  const RatioShape shape = *ratio_shape(*demo_analysis());
  EXPECT_TRUE(state.blend.adopt(demo_analysis(), uniform_ratios(shape, 0.3, 0.5, 0.5)).ok());
  sync_blend_actors(state);
  return state;
}

bool in_spans(const std::vector<ContactSpan>& spans, double t) {
  for (const ContactSpan& s : spans)
    if (t >= s.start - 1e-9 && t <= s.end + 1e-9) return true;
  return false;
}

TEST(ActorContacts, AlignedPerformerContactsFollowTheBlendsClock) {
  AppState state = demo_state();
  ASSERT_TRUE(playing_aligned(state));
  const double ft = state.blend.motion().frame_time;
  const int n = state.blend.motion().frame_count;
  for (int k = 0; k < 2; ++k) {
    const Performer& actor = state.performers[static_cast<size_t>(k)];
    ASSERT_EQ(actor_contacts(state, actor),
              &state.blend.performer_contacts()[static_cast<size_t>(k)]);
    const auto spans = contact_spans(state, actor);
    for (int side = 0; side < 2; ++side) {
      const FootContacts& own =
          state.blend.performer_contacts()[static_cast<size_t>(k)].feet[static_cast<size_t>(side)];
      ASSERT_FALSE(own.intervals.empty());
      int planted = 0;
      for (int t = 0; t < n; ++t) {
        const double x = state.blend.performer_frame(k, t);
        bool in_contact = false;
        for (const ContactInterval& c : own.intervals)
          in_contact = in_contact || (x >= c.first - 0.5 && x < c.last + 0.5);
        planted += in_contact;
        ASSERT_EQ(in_spans(spans[static_cast<size_t>(side)], t * ft), in_contact)
            << "performer " << k << " foot " << side << " blend frame " << t;
      }
      EXPECT_GT(planted, 0);
    }
  }
  // The blend's own contacts are in its frames.
  const auto blend_spans = contact_spans(state, state.blend_actor);
  ASSERT_EQ(blend_spans[0].size(), state.blend.contacts()->feet[0].intervals.size());
  EXPECT_DOUBLE_EQ(blend_spans[0][0].start,
                   state.blend.contacts()->feet[0].intervals[0].first * ft);
}

TEST(ActorContacts, UnalignedPerformersUseTheirOwnClock) {
  AppState state = demo_state();
  state.view.aligned = false;
  const double fps = demo_analysis()->fps;
  const FootContacts& own = state.blend.performer_contacts()[0].feet[1];
  const auto spans = contact_spans(state, state.performers[0]);
  ASSERT_EQ(spans[1].size(), own.intervals.size());
  for (size_t i = 0; i < own.intervals.size(); ++i) {
    EXPECT_DOUBLE_EQ(spans[1][i].start, own.intervals[i].first / fps);
    EXPECT_DOUBLE_EQ(spans[1][i].end, own.intervals[i].last / fps);
  }
  const ContactInterval c = own.intervals.front();
  state.playback.time = (c.first + c.last) / 2 / fps;
  EXPECT_EQ(contact_frame_now(state, state.performers[0]), (c.first + c.last) / 2);
}

TEST(ActorContacts, MarkersLieOnTheFloorUnderPlantedFeetOnly) {
  AppState state = demo_state();
  const FootContacts& left = state.blend.contacts()->feet[0];
  const ContactInterval c = left.intervals.front();
  const int frame = (c.first + c.last) / 2;
  state.playback.time = frame * state.blend.motion().frame_time;
  ASSERT_EQ(contact_frame_now(state, state.blend_actor), frame);
  std::vector<Transform> scratch;
  SceneFrame scene;
  build_scene_frame(state, scratch, scene);
  world_transforms(state.blend_actor.motion, frame, scratch);
  glm::vec3 under;
  ASSERT_TRUE(
      foot_marker_point(state.blend_actor, *state.blend.contacts(), 0, scratch, 0.004f, under));
  const glm::vec3 ankle =
      to_display(state.blend_actor, scratch[static_cast<size_t>(left.heel.joint)].translation);
  EXPECT_LT(glm::length(glm::vec2(under.x - ankle.x, under.z - ankle.z)), 0.2f);
  bool found = false;
  for (const ContactMarker& m : scene.contacts) {
    EXPECT_NEAR(m.centre.y, 0.004f, 1e-6f);
    found = found ||
            (glm::length(m.centre - under) < 1e-5f && m.colour.r == state.blend_actor.colour.r);
  }
  EXPECT_TRUE(found);
  // Every marker belongs to a planted foot: as many as the planted feet of the shown actors.
  size_t planted = 0;
  for (const Performer* actor : actors(state)) {
    const int f = contact_frame_now(state, *actor);
    for (const FootContacts& foot : actor_contacts(state, *actor)->feet)
      planted += foot.planted[static_cast<size_t>(f)];
  }
  EXPECT_EQ(scene.contacts.size(), planted);
  state.view.show_contacts = false;
  build_scene_frame(state, scratch, scene);
  EXPECT_TRUE(scene.contacts.empty());
}

class NoHost final : public ScriptHost {
 public:
  void wait_for_analysis(AppState&) override {}
  double render_frame(AppState&, bool) override { return 0.0; }
};

TEST(ContactScript, CommandsToggleTheCleanUpAndTheMarkers) {
  Result<Script> script = parse_script("contact_cleanup off\ncontacts off\n", "t.kosei");
  ASSERT_TRUE(script.ok()) << script.error().what();
  ASSERT_EQ(script->commands.size(), 2u);
  EXPECT_EQ(script->commands[0].op, ScriptOp::ContactCleanup);
  EXPECT_EQ(script->commands[1].op, ScriptOp::Contacts);
  AppState state = demo_state();
  const long revision = state.blend.revision();
  NoHost host;
  std::ostringstream log;
  ASSERT_TRUE(run_script(*script, state, host, log).ok());
  EXPECT_FALSE(state.blend.contact_cleanup());
  EXPECT_GT(state.blend.revision(), revision);
  EXPECT_FALSE(state.view.show_contacts);
  Result<Script> bad = parse_script("contact_cleanup maybe\n", "t.kosei");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().what().find("t.kosei:1: contact_cleanup"), std::string::npos)
      << bad.error().what();
}

TEST(ContactSession, TheCleanUpSettingIsSavedAndRestored) {
  const auto dir = testing::temp_dir("contact_session");
  ::setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
  AppState state;
  for (const DemoPerformer& p : testing::cached_demo_pair()) {
    const std::string path = (dir / (p.name + ".bvh")).string();
    ASSERT_TRUE(save_bvh(p.motion, path).ok());
    add_performer(state, p.name, path, p.motion);
  }
  state.blend.set_contact_cleanup(false);
  Result<Session> session = current_session(state);
  ASSERT_TRUE(session.ok()) << session.error().what();
  EXPECT_FALSE(session->contact_cleanup);
  const std::string file = (dir / "off.json").string();
  ASSERT_TRUE(save_session(*session, file).ok());
  AppState fresh;
  ASSERT_TRUE(fresh.blend.contact_cleanup());
  fresh.requests.load_session = file;
  carry_out_file_requests(fresh);
  EXPECT_EQ(fresh.performers.size(), 2u);
  EXPECT_FALSE(fresh.blend.contact_cleanup());
  ::unsetenv("XDG_CONFIG_HOME");
}

}  // namespace
}  // namespace kosei
