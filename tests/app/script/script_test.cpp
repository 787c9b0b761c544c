// Headless scripts (app/script/script.h, app/editor/script_runner.h): every command parses, every
// error names FILE:LINE, and the executor edits the blend through the editor's functions, so that
// set/undo/redo change and restore both the ratios and the blended motion. No GL: a recording
// ScriptHost stands in for the render loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/editor/analysis_runner.h"
#include "app/editor/options.h"
#include "app/editor/performers.h"
#include "app/editor/playback.h"
#include "app/editor/script_runner.h"
#include "app/editor/time_stats.h"
#include "app/script/script.h"
#include "core/analysis/analysis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

const std::string kFile = "/scripts/edit.kosei";

Script parse_ok(const std::string& text) {
  Result<Script> script = parse_script(text, kFile);
  EXPECT_TRUE(script.ok()) << (script ? "" : script.error().what());
  return script ? *script : Script{};
}

std::string parse_error(const std::string& text) {
  Result<Script> script = parse_script(text, kFile);
  EXPECT_FALSE(script.ok()) << "parsed: " << text;
  return script ? "" : script.error().what();
}

TEST(ScriptParse, EveryCommandParses) {
  const std::string text =
      "load a.bvh b.bvh\nadd c.bvh\nsession s.json\nmirror 1 on\noption effector right_foot\n"
      "option effector per_part\noption alpha 0.3\noption beta 20\noption gaussians 6\n"
      "option gaussians auto\noption smoothing_ms 25\noption reference 1\nwait\n"
      "set style 3 0.0\nset stop_pose 2 1.5 1\nmaster stop_time 1\ngain 0.5\nreset\nundo\nredo\n"
      "seek 1.25\nframe 40\nplay\npause\nspeed 0.5\nview overlay\nview side_by_side\n"
      "ghost on\nblend off\naligned on\ngraphs off\npanel on\nsliders off\nfollow "
      "on\nhelp on\nfiles off\nframe_all\nrender "
      "3\nscreenshot out.png\n"
      "export blend.glb\nsave_session s2.json\nsave_graphs g.png\nexpect_ready\n"
      "measure_slider style 0 0 1 10\nmeasure_slider stop_time 1 -0.5 2 4 2\n";
  const Script script = parse_ok(text);
  const std::vector<ScriptOp> expected = {ScriptOp::Load,
                                          ScriptOp::Add,
                                          ScriptOp::Session,
                                          ScriptOp::Mirror,
                                          ScriptOp::OptionEffector,
                                          ScriptOp::OptionEffector,
                                          ScriptOp::OptionAlpha,
                                          ScriptOp::OptionBeta,
                                          ScriptOp::OptionGaussians,
                                          ScriptOp::OptionGaussians,
                                          ScriptOp::OptionSmoothing,
                                          ScriptOp::OptionReference,
                                          ScriptOp::Wait,
                                          ScriptOp::Set,
                                          ScriptOp::Set,
                                          ScriptOp::Master,
                                          ScriptOp::Gain,
                                          ScriptOp::Reset,
                                          ScriptOp::Undo,
                                          ScriptOp::Redo,
                                          ScriptOp::Seek,
                                          ScriptOp::Frame,
                                          ScriptOp::Play,
                                          ScriptOp::Pause,
                                          ScriptOp::Speed,
                                          ScriptOp::View,
                                          ScriptOp::View,
                                          ScriptOp::Ghost,
                                          ScriptOp::Blend,
                                          ScriptOp::Aligned,
                                          ScriptOp::Graphs,
                                          ScriptOp::Panel,
                                          ScriptOp::Sliders,
                                          ScriptOp::Follow,
                                          ScriptOp::Help,
                                          ScriptOp::Files,
                                          ScriptOp::FrameAll,
                                          ScriptOp::Render,
                                          ScriptOp::Screenshot,
                                          ScriptOp::Export,
                                          ScriptOp::SaveSession,
                                          ScriptOp::SaveGraphs,
                                          ScriptOp::ExpectReady,
                                          ScriptOp::MeasureSlider,
                                          ScriptOp::MeasureSlider};
  ASSERT_EQ(script.commands.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(script.commands[i].op, expected[i]) << "line " << i + 1;
    EXPECT_EQ(script.commands[i].line, static_cast<int>(i) + 1);
    EXPECT_EQ(script.commands[i].file, kFile);
  }
  const auto& c = script.commands;
  EXPECT_EQ(c[0].paths, (std::vector<std::string>{"/scripts/a.bvh", "/scripts/b.bvh"}));
  EXPECT_EQ(c[3].ints, std::vector<int>{1});
  EXPECT_TRUE(c[3].flag);
  EXPECT_EQ(c[4].ints, std::vector<int>{static_cast<int>(BodyPart::RightFoot)});
  EXPECT_EQ(c[5].ints, std::vector<int>{-1});  // per_part
  EXPECT_EQ(c[9].ints, std::vector<int>{0});   // auto
  EXPECT_EQ(c[13].aspect, Aspect::Style);
  EXPECT_EQ(c[13].ints, (std::vector<int>{3, 0}));  // ENTRY, LIST defaulting to 0
  EXPECT_EQ(c[13].numbers, std::vector<double>{0.0});
  EXPECT_EQ(c[14].aspect, Aspect::StopPose);
  EXPECT_EQ(c[14].ints, (std::vector<int>{2, 1}));
  EXPECT_FALSE(c[25].flag);                             // overlay
  EXPECT_TRUE(c[26].flag);                              // side_by_side
  EXPECT_FALSE(c[28].flag);                             // blend off
  EXPECT_EQ(c[43].ints, (std::vector<int>{0, 10, 0}));  // ENTRY, STEPS, LIST
  EXPECT_EQ(c[43].numbers, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(c[44].ints, (std::vector<int>{1, 4, 2}));
  EXPECT_EQ(c[44].numbers, (std::vector<double>{-0.5, 2.0}));
}

TEST(ScriptParse, CommentsBlankLinesAndQuotedPaths) {
  const Script script = parse_ok(
      "# a comment\n\n   \t\nload \"my dance.bvh\" /abs/b.bvh   # trailing comment\r\n"
      "  screenshot \"out #1.png\"\n");
  ASSERT_EQ(script.commands.size(), 2u);
  EXPECT_EQ(script.commands[0].line, 4);
  EXPECT_EQ(script.commands[0].paths,
            (std::vector<std::string>{"/scripts/my dance.bvh", "/abs/b.bvh"}));
  EXPECT_EQ(script.commands[1].line, 5);
  EXPECT_EQ(script.commands[1].paths, std::vector<std::string>{"/scripts/out #1.png"});
}

TEST(ScriptParse, RelativePathsWithoutDirectoryStayAsGiven) {
  Result<Script> script = parse_script("load a.bvh\n", "edit.kosei");
  ASSERT_TRUE(script.ok());
  EXPECT_EQ(script->commands[0].paths, std::vector<std::string>{"a.bvh"});
}

TEST(ScriptParse, ErrorsNameFileLineAndProblem) {
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"wait\nfly away\n", "/scripts/edit.kosei:2: unknown command 'fly'"},
      {"set style 3\n", ":1: set: wrong number of arguments (2), usage: set ASPECT ENTRY VALUE"},
      {"set style 3 0.1 0 7\n", ":1: set: wrong number of arguments (5)"},
      {"load\n", ":1: load: wrong number of arguments (0), usage: load FILE..."},
      {"undo now\n", ":1: undo: wrong number of arguments (1)"},
      {"\n\nset style 3 abc\n", ":3: set: expected a number, got 'abc'"},
      {"set style x 0.5\n", ":1: set: expected an integer >= 0, got 'x'"},
      {"set style -1 0.5\n", ":1: set: expected an integer >= 0, got '-1'"},
      {"set tempo 3 0.5\n",
       ":1: set: unknown aspect 'tempo' (expected stop_time, stop_pose or "
       "style)"},
      {"set style 3 2.5\n", ":1: set: value 2.5 is outside [-1, 2]"},
      {"master style nan\n", ":1: master: expected a number, got 'nan'"},
      {"gain 4\n", ":1: gain: value 4 is outside [0, 3]"},
      {"speed 0\n", ":1: speed: value 0 is outside [0.05, 4]"},
      {"render 0\n", ":1: render: expected an integer >= 1, got '0'"},
      {"ghost maybe\n", ":1: ghost: expected on or off, got 'maybe'"},
      {"view stacked\n", ":1: view: expected side_by_side or overlay, got 'stacked'"},
      {"option\n", ":1: option needs a name"},
      {"option colour red\n", ":1: unknown command 'option colour'"},
      {"option effector head\n", ":1: option effector: unknown effector 'head'"},
      {"option gaussians many\n", ":1: option gaussians: expected an integer >= 1 or 'auto'"},
      {"option alpha 1.5\n", ":1: option alpha: value 1.5 is outside [0, 0.99]"},
      {"seek -1\n", ":1: seek: value -1 is outside [0, inf]"},
      {"load \"unterminated.bvh\n", ":1: unterminated double quote"},
      {"measure_slider style 0 0 1\n", ":1: measure_slider: wrong number of arguments (4)"},
  };
  for (const Case& c : cases) {
    const std::string error = parse_error(c.text);
    EXPECT_EQ(error.rfind(kFile + ":", 0), 0u) << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << "got: " << error;
  }
}

TEST(ScriptParse, LoadScriptReportsAMissingFile) {
  Result<Script> script = load_script("/nonexistent/dir/edit.kosei");
  ASSERT_FALSE(script.ok());
  EXPECT_NE(script.error().what().find("/nonexistent/dir/edit.kosei"), std::string::npos);
}

TEST(ScriptOptions, ScriptIsParsedAtOptionTime) {
  const auto dir = testing::temp_dir("script_options");
  const std::string good = (dir / "good.kosei").string(), bad = (dir / "bad.kosei").string();
  std::ofstream(good) << "pause\nmaster style 1\n";
  std::ofstream(bad) << "pause\n\nmaster style 9\n";

  Result<Options> ok = parse_options({"--headless", "--script", good, "--screenshot", "o.png"});
  ASSERT_TRUE(ok.ok()) << ok.error().what();
  EXPECT_EQ(ok->frames, 1);  // --frames omitted with --script
  EXPECT_EQ(ok->script.commands.size(), 2u);

  Result<Options> failed =
      parse_options({"--headless", "--script", bad, "--frames", "3", "--screenshot", "o.png"});
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().what().rfind(bad + ":3: master: value 9 is outside", 0), 0u)
      << failed.error().what();

  Result<Options> windowed = parse_options({"--script", good});
  ASSERT_FALSE(windowed.ok());
  EXPECT_NE(windowed.error().what().find("--script needs --headless"), std::string::npos);
  EXPECT_NE(std::string(usage_text()).find("measure_slider ASPECT ENTRY FROM TO STEPS"),
            std::string::npos);
}

TEST(ScriptTimeStats, MeanMedianAndPercentiles) {
  std::vector<double> ramp;
  for (int i = 0; i <= 100; ++i) ramp.push_back(i);
  const TimeSummary s = summarise_times(ramp);
  EXPECT_EQ(s.count, 101);
  EXPECT_DOUBLE_EQ(s.mean, 50.0);
  EXPECT_DOUBLE_EQ(s.median, 50.0);
  EXPECT_DOUBLE_EQ(s.p99, 99.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_EQ(summarise_times({}).count, 0);
}

// --- Execution ----------------------------------------------------------------------------------

// Stands in for the render loop: counts frames, advances playback like the viewer, waits for the
// analysis runner without GL.
class RecordingHost final : public ScriptHost {
 public:
  // Polls like the headless viewer (AnalysisRunner::wait() joins the finished worker twice).
  void wait_for_analysis(AppState& state) override {
    runner.update(state);
    while (state.analysis.status.running) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      runner.update(state);
    }
  }
  double render_frame(AppState& state, bool advance) override {
    if (advance) {
      const PlaybackTimeline timeline = make_timeline(state.performers);
      advance_playback(state.playback, timeline, timeline.frame_time);
      ++advanced;
    }
    ++frames;
    return 1.0;
  }
  AnalysisRunner runner;
  int frames = 0;
  int advanced = 0;
};

// The largest angle (radians) between corresponding joint rotations of two motions.
double max_rotation_difference(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.rotations.size(), b.rotations.size());
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.rotations.size(), b.rotations.size()); ++i)
    worst = std::max(worst, a.rotations[i].angularDistance(b.rotations[i]));
  return worst;
}

// The demo pair with its analysis adopted into the blend editor (analysed once per process).
class ScriptRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto& pair = testing::cached_demo_pair();
    Result<Analysis> a = analyse({{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}});
    ASSERT_TRUE(a.ok()) << a.error().what();
    analysis_ = std::make_shared<const Analysis>(std::move(a).value());
  }
  static void TearDownTestSuite() { analysis_.reset(); }

  void SetUp() override {
    for (const DemoPerformer& p : testing::cached_demo_pair())
      add_performer(state, p.name, "built-in demo", p.motion);
    ASSERT_TRUE(state.blend.adopt(analysis_).ok());
  }

  // Runs `text` as a script; returns "" or the failure's message.
  std::string run(const std::string& text) {
    Result<Script> script = parse_script(text, kFile);
    EXPECT_TRUE(script.ok()) << script.error().what();
    if (!script) return "parse error";
    Status s = run_script(*script, state, host, log);
    return s ? "" : s.error().what();
  }

  static std::shared_ptr<const Analysis> analysis_;
  AppState state;
  RecordingHost host;
  std::ostringstream log;
};
std::shared_ptr<const Analysis> ScriptRun::analysis_;

TEST_F(ScriptRun, SetChangesTheBlendAndUndoRedoRestoreIt) {
  const BlendRatios even = state.blend.ratios();
  const Motion before = state.blend.motion();
  ASSERT_EQ(run("set style 1 1.0\n"), "");
  EXPECT_DOUBLE_EQ(ratio_value(state.blend.ratios(), 0, Aspect::Style, 1), 1.0);
  EXPECT_DOUBLE_EQ(ratio_value(state.blend.ratios(), 0, Aspect::Style, 0), 0.5);
  const Motion edited = state.blend.motion();
  EXPECT_GT(max_rotation_difference(before, edited), 0.01);

  ASSERT_EQ(run("undo\n"), "");
  EXPECT_EQ(state.blend.ratios(), even);
  EXPECT_LT(max_rotation_difference(before, state.blend.motion()), 1e-9);

  ASSERT_EQ(run("redo\n"), "");
  EXPECT_DOUBLE_EQ(ratio_value(state.blend.ratios(), 0, Aspect::Style, 1), 1.0);
  EXPECT_LT(max_rotation_difference(edited, state.blend.motion()), 1e-9);
  EXPECT_EQ(run("redo\n"), kFile + ":1: redo: nothing to redo");
}

TEST_F(ScriptRun, MasterGainAndResetAreUndoableSteps) {
  const BlendRatios even = state.blend.ratios();
  ASSERT_EQ(run("master stop_pose 0.0\ngain 2\n"), "");
  EXPECT_DOUBLE_EQ(aspect_value(state.blend.ratios(), Aspect::StopPose), 0.0);
  EXPECT_DOUBLE_EQ(state.blend.ratios().style_gain, 2.0);
  ASSERT_EQ(run("reset\n"), "");
  EXPECT_EQ(state.blend.ratios(), even);
  ASSERT_EQ(run("undo\n"), "");
  EXPECT_DOUBLE_EQ(state.blend.ratios().style_gain, 2.0);
  ASSERT_EQ(run("undo\nundo\n"), "");
  EXPECT_EQ(state.blend.ratios(), even);
  EXPECT_EQ(run("undo\n"), kFile + ":1: undo: nothing to undo");
}

TEST_F(ScriptRun, RunTimeErrorsNameTheLineAndStopTheScript) {
  const int segments = state.blend.shape().body_segments;
  const std::string past = std::to_string(segments);
  EXPECT_EQ(run("pause\nset style " + past + " 0.2\nplay\n"),
            kFile + ":2: set: style entry " + past + " does not exist (body has " + past +
                ", indices start at 0)");
  EXPECT_FALSE(state.playback.playing);  // stopped before `play`
  EXPECT_NE(run("set style 0 0.2 1\n").find(":1: set: list 1 does not exist"), std::string::npos);
  EXPECT_NE(run("mirror 2 on\n").find(":1: mirror: performer 2 does not exist (2 loaded"),
            std::string::npos);
  EXPECT_NE(run("seek 1000\n").find(":1: seek: 1000 s is past the end of the timeline"),
            std::string::npos);
  EXPECT_NE(run("frame 100000\n").find(":1: frame: frame 100000 is past the end"),
            std::string::npos);
  EXPECT_NE(run("measure_slider stop_time " + std::to_string(segments + 1) + " 0 1 3\n")
                .find("measure_slider: stop_time entry"),
            std::string::npos);
  state.blend.clear();
  EXPECT_NE(run("set style 0 0.2\n").find(":1: set: the blend is not ready"), std::string::npos);
  EXPECT_NE(run("expect_ready\n").find(":1: expect_ready: the blend is not ready"),
            std::string::npos);
}

TEST_F(ScriptRun, PlaybackViewAndOptionCommandsSetTheState) {
  const PlaybackTimeline timeline = make_timeline(state.performers);
  state.requests = Requests{};
  ASSERT_EQ(run("pause\nseek 1.5\nspeed 0.5\nview overlay\nghost on\nblend off\naligned off\n"
                "graphs off\npanel off\nsliders off\nfollow on\nmirror 1 on\noption alpha "
                "0.25\noption beta 30\n"
                "option gaussians 5\noption smoothing_ms 20\noption reference 1\n"
                "option effector per_part\n"),
            "");
  EXPECT_FALSE(state.playback.playing);
  EXPECT_DOUBLE_EQ(state.playback.time, 1.5);
  EXPECT_FLOAT_EQ(state.playback.speed, 0.5f);
  EXPECT_FALSE(state.view.side_by_side);
  EXPECT_TRUE(state.requests.relayout && state.requests.frame_camera);
  EXPECT_TRUE(state.view.show_ghost && state.view.follow);
  EXPECT_FALSE(state.view.show_blend || state.view.aligned || state.view.show_graphs ||
               state.view.show_panel || state.view.show_blend_panel);
  EXPECT_TRUE(state.performers[1].mirrored && state.requests.remirror);
  const AnalysisSettings& s = state.analysis.settings;
  EXPECT_DOUBLE_EQ(s.alpha, 0.25);
  EXPECT_DOUBLE_EQ(s.beta, 30.0);
  EXPECT_EQ(s.gaussians, 5);
  EXPECT_DOUBLE_EQ(s.smoothing_s, 0.02);
  EXPECT_EQ(s.reference, 1);
  EXPECT_TRUE(s.per_part);
  ASSERT_EQ(run("option effector left_foot\nframe 12\nplay\nrender 4\n"), "");
  EXPECT_FALSE(s.per_part);
  EXPECT_EQ(s.effector, static_cast<int>(BodyPart::LeftFoot));
  EXPECT_EQ(host.frames, 4);
  EXPECT_EQ(host.advanced, 4);
  EXPECT_EQ(timeline_frame(timeline, state.playback.time), 12 + 2);  // 4 frames at speed 0.5
}

TEST_F(ScriptRun, MeasureSliderRendersEveryStepAndReports) {
  ASSERT_EQ(run("measure_slider style 0 0 1 5\n"), "");
  EXPECT_EQ(host.frames, 6);  // the first frame at FROM, then one per step
  EXPECT_EQ(host.advanced, 0);
  EXPECT_DOUBLE_EQ(ratio_value(state.blend.ratios(), 0, Aspect::Style, 0), 1.0);
  const std::string line = log.str();
  EXPECT_NE(line.find("measure_slider style 0 (body): 5 steps, slider to frame median"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("re-synthesis median"), std::string::npos) << line;
  ASSERT_EQ(run("undo\n"), "");  // the whole drag is one step
  EXPECT_DOUBLE_EQ(ratio_value(state.blend.ratios(), 0, Aspect::Style, 0), 0.5);
}

TEST_F(ScriptRun, FileRequestsThatFailAreCommandFailures) {
  for (int i = 0; i < 8; ++i) state.notices.push_back({"earlier " + std::to_string(i), false});
  const std::string missing = "/nonexistent/dir/missing.bvh";
  const std::string error = run("add " + missing + "\n");
  EXPECT_EQ(error.rfind(kFile + ":1: add: ", 0), 0u) << error;
  EXPECT_NE(error.find("missing.bvh"), std::string::npos) << error;
  EXPECT_EQ(state.notices.front().text, "earlier 0");  // set aside and given back
}

TEST_F(ScriptRun, ExportWritesTheEditedBlend) {
  const auto dir = testing::temp_dir("script_export");
  const std::string path = (dir / "blend.bvh").string();
  ASSERT_EQ(run("master style 1\nexport \"" + path + "\"\n"), "");
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(state.notices.empty());
  EXPECT_FALSE(state.notices.back().error);
}

// The real path of `wait`: the analysis runner analyses the state and the finished analysis is
// adopted into the blend (AnalysisRunner publishing), so a script can edit it right after.
TEST(ScriptWait, WaitAdoptsTheFinishedAnalysis) {
  AppState state;
  load_demo_performers(state);
  RecordingHost host;
  std::ostringstream log;
  Result<Script> script = parse_script("expect_ready\n", kFile);
  ASSERT_TRUE(script.ok());
  EXPECT_FALSE(run_script(*script, state, host, log).ok());
  script = parse_script("wait\nexpect_ready\nmaster style 0\n", kFile);
  ASSERT_TRUE(script.ok());
  Status s = run_script(*script, state, host, log);
  EXPECT_TRUE(s.ok()) << s.error().what();
  EXPECT_DOUBLE_EQ(aspect_value(state.blend.ratios(), Aspect::Style), 0.0);
}

}  // namespace
}  // namespace kosei
