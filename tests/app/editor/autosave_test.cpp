// Autosave (app/editor/autosave.h): the session is written once it settles, follows later edits, is
// removed on a clean exit, and an autosave of a process that no longer runs is found for restoring
// and removed once restored.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/editor/analysis_runner.h"
#include "app/editor/app_commands.h"
#include "app/editor/autosave.h"
#include "core/base/file_io.h"
#include "core/formats/motion_io.h"
#include "core/session/session.h"
#include "core/synthesis/ratio_edit.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

// Two demo performers from files, analysed and with a ready blend.
void open_demo_files(const fs::path& dir, AppState& state) {
  const auto& demo = testing::cached_demo_pair();
  const std::string a = (dir / "a.bvh").string(), b = (dir / "b.bvh").string();
  ASSERT_TRUE(save_motion(demo[0].motion, a).ok());
  ASSERT_TRUE(save_motion(demo[1].motion, b).ok());
  state.requests.open_files = {a, b};
  carry_out_file_requests(state);
  AnalysisRunner runner;
  runner.wait(state);
  ASSERT_TRUE(state.blend.ready());
}

TEST(Autosave, WritesTheSettledSessionFollowsEditsAndIsRemovedOnExit) {
  const fs::path dir = testing::temp_dir("autosave");
  AppState state;
  open_demo_files(dir, state);
  std::string path;
  {
    Autosaver autosave((dir / "config").string());
    path = autosave.path();
    EXPECT_NE(path.find("autosave-" + std::to_string(::getpid()) + ".json"), std::string::npos);
    autosave.update(state, 0.0);  // the change is seen
    autosave.update(state, 1.0);  // not settled long enough
    EXPECT_FALSE(fs::exists(path));
    autosave.update(state, 2.5);
    ASSERT_TRUE(fs::exists(path));
    EXPECT_EQ(load_session(path)->ratios, state.blend.ratios());

    BlendRatios edited = state.blend.ratios();
    set_ratio_value(edited, 0, Aspect::Style, 1, 0.9);
    ASSERT_TRUE(state.blend.set_ratios(edited).ok());
    autosave.update(state, 3.0);
    autosave.update(state, 5.5);
    EXPECT_EQ(load_session(path)->ratios, edited);
  }
  EXPECT_FALSE(fs::exists(path));  // a clean exit leaves nothing to restore
}

TEST(Autosave, FindsOnlyTheAutosavesOfProcessesThatNoLongerRun) {
  const fs::path dir = testing::temp_dir("autosave_orphans");
  const std::string mine = (dir / ("autosave-" + std::to_string(::getpid()) + ".json")).string();
  const std::string dead = (dir / "autosave-2147480000.json").string();  // no such process
  ASSERT_TRUE(write_file_atomic(mine, "{}").ok());
  ASSERT_TRUE(write_file_atomic(dead, "{}").ok());
  ASSERT_TRUE(write_file_atomic((dir / "autosave-x.json").string(), "{}").ok());
  ASSERT_TRUE(write_file_atomic((dir / "recent.txt").string(), "").ok());
  EXPECT_EQ(orphaned_autosaves(dir.string()), std::vector<std::string>{dead});
  EXPECT_TRUE(orphaned_autosaves((dir / "missing").string()).empty());
}

TEST(Autosave, ARestoredAutosaveIsLoadedThenRemoved) {
  const fs::path dir = testing::temp_dir("autosave_restore");
  AppState crashed;
  open_demo_files(dir, crashed);
  BlendRatios edited = crashed.blend.ratios();
  set_ratio_value(edited, 0, Aspect::StopPose, 2, 0.1);
  ASSERT_TRUE(crashed.blend.set_ratios(edited).ok());
  const std::string orphan = (dir / "autosave-2147480001.json").string();
  ASSERT_TRUE(save_session(*current_session(crashed), orphan).ok());

  AppState state;
  state.restore_offer = orphan;
  // What the Restore button does.
  state.requests.load_session = state.restore_offer;
  state.restoring = std::exchange(state.restore_offer, {});
  carry_out_file_requests(state);
  AnalysisRunner runner;
  runner.wait(state);
  ASSERT_TRUE(state.blend.ready());
  EXPECT_EQ(state.blend.ratios(), edited);
  EXPECT_FALSE(fs::exists(orphan));
}

}  // namespace
}  // namespace kosei
