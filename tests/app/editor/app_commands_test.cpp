// The editor's file commands (app/editor/app_commands.h) as the UI and scripts reach them through
// AppState::requests: a session saved from an edited blend and loaded into a fresh editor gives
// the same blend; export refuses to overwrite an input; a bad file becomes an error notice and the
// performers stay as they were.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/editor/analysis_runner.h"
#include "app/editor/app_commands.h"
#include "core/base/file_io.h"
#include "core/formats/motion_io.h"
#include "core/synthesis/ratio_edit.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// Runs the requests and the analysis to the end, as a frame of the viewer does.
void settle(AppState& state, AnalysisRunner& runner) {
  carry_out_file_requests(state);
  runner.wait(state);
}

class AppCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::temp_dir("app_commands");
    // The recent-files list goes to the test's folder, not the user's.
    ::setenv("XDG_CONFIG_HOME", (dir_ / "config").c_str(), 1);
  }
  void TearDown() override { ::unsetenv("XDG_CONFIG_HOME"); }
  std::filesystem::path dir_;
};

TEST_F(AppCommands, ASavedSessionGivesTheSameBlendInAFreshEditor) {
  const std::string a = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string b = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(a);
  KOSEI_REQUIRE_FILE(b);
  AppState state;
  AnalysisRunner runner;
  state.requests.open_files = {a, b};
  carry_out_file_requests(state);
  ASSERT_EQ(state.performers.size(), 2u);
  state.performers[1].mirrored = true;  // the follower mirrors the leader
  runner.wait(state);
  ASSERT_TRUE(state.blend.ready()) << state.analysis.status.error;
  BlendRatios edited = state.blend.ratios();
  set_ratio_value(edited, 0, Aspect::Style, 2, 0.0);
  set_ratio_value(edited, 0, Aspect::StopPose, 4, 1.0);
  edited.style_gain = 1.5;
  ASSERT_TRUE(state.blend.set_ratios(edited).ok());
  const std::string session = (dir_ / "edit.json").string();
  state.requests.save_session = session;
  carry_out_file_requests(state);
  ASSERT_TRUE(std::filesystem::exists(session)) << state.notices.back().text;

  AppState fresh;
  AnalysisRunner fresh_runner;
  fresh.requests.load_session = session;
  settle(fresh, fresh_runner);
  ASSERT_TRUE(fresh.blend.ready()) << fresh.analysis.status.error;
  ASSERT_EQ(fresh.performers.size(), 2u);
  EXPECT_TRUE(fresh.performers[1].mirrored);
  EXPECT_EQ(fresh.blend.ratios(), edited);
  const Motion& m0 = state.blend.motion();
  const Motion& m1 = fresh.blend.motion();
  ASSERT_EQ(m0.frame_count, m1.frame_count);
  for (size_t i = 0; i < m0.rotations.size(); ++i)
    ASSERT_EQ(m0.rotations[i].coeffs(), m1.rotations[i].coeffs()) << i;
}

TEST_F(AppCommands, ExportWritesTheBlendAndNeverAnInput) {
  const std::string a = (dir_ / "a.bvh").string(), b = (dir_ / "b.bvh").string();
  const auto& demo = testing::cached_demo_pair();
  ASSERT_TRUE(save_motion(demo[0].motion, a).ok());
  ASSERT_TRUE(save_motion(demo[1].motion, b).ok());
  const std::string before = *read_text_file(a);
  AppState state;
  AnalysisRunner runner;
  state.requests.open_files = {a, b};
  settle(state, runner);
  ASSERT_TRUE(state.blend.ready());
  state.requests.export_blend = a;  // an input: refused, untouched
  carry_out_file_requests(state);
  ASSERT_FALSE(state.notices.empty());
  EXPECT_TRUE(state.notices.back().error);
  EXPECT_NE(state.notices.back().text.find("refusing to overwrite"), std::string::npos)
      << state.notices.back().text;
  EXPECT_EQ(*read_text_file(a), before);
  const std::string out = (dir_ / "blend.glb").string();
  state.requests.export_blend = out;
  carry_out_file_requests(state);
  EXPECT_FALSE(state.notices.back().error) << state.notices.back().text;
  Result<Motion> back = load_motion(out);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->frame_count, state.blend.motion().frame_count);
}

TEST_F(AppCommands, ABadFileIsANoticeAndTheAppCarriesOn) {
  const std::string bad = (dir_ / "broken.bvh").string();
  ASSERT_TRUE(write_file_atomic(bad, "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0\n").ok());
  AppState state;
  state.requests.add_files = {bad};
  carry_out_file_requests(state);
  EXPECT_TRUE(state.performers.empty());
  ASSERT_FALSE(state.notices.empty());
  EXPECT_TRUE(state.notices.back().error);
  EXPECT_NE(state.notices.back().text.find("broken.bvh:4"), std::string::npos)
      << state.notices.back().text;
}

TEST_F(AppCommands, TheDemoCannotBeSavedAsASessionAndSaysWhy) {
  AppState state;
  state.performers.resize(2);
  state.performers[0].source = state.performers[1].source = "built-in demo";
  state.requests.save_session = (dir_ / "demo.json").string();
  carry_out_file_requests(state);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "demo.json"));
  ASSERT_FALSE(state.notices.empty());
  EXPECT_NE(state.notices.back().text.find("kosei-cli demo"), std::string::npos);
}

}  // namespace
}  // namespace kosei
