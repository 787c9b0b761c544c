// End-to-end tests of `kosei-cli blend`: the command lines a user types, the files they write,
// the JSON summary and the exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/analysis/analysis.h"
#include "core/formats/bvh.h"
#include "core/formats/motion_io.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::quoted;

CliRun cli(const std::string& args) {
  return testing::run_cli(args);
}

const std::string kSalsaA = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
const std::string kSalsaB = testing::shared_data("cmu-salsa/61_10_scaled.bvh");

std::string salsa_pair() {
  return quoted(kSalsaA) + " " + quoted(kSalsaB) + " --mirror 1";
}

TEST(CliBlend, BlendsTheSalsaPairAndPrintsASummary) {
  KOSEI_REQUIRE_FILE(kSalsaA);
  KOSEI_REQUIRE_FILE(kSalsaB);
  const fs::path dir = testing::temp_dir("cli-blend-salsa");
  const fs::path out = dir / "half.bvh";
  const CliRun r = cli("blend " + salsa_pair() + " -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["output"], out.string());
  EXPECT_EQ(j["frames"], 1197);
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 120.0);
  EXPECT_NEAR(j["duration_s"].get<double>(), 1196.0 / 120.0, 1e-9);
  EXPECT_EQ(j["performers"], 2);
  EXPECT_GE(j["segments"].get<int>(), 6);
  EXPECT_GT(j["synthesis_ms"].get<double>(), 0.0);
  auto m = load_motion(out.string());
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->frame_count, 1197);
  EXPECT_EQ(problem_of(validate_motion(*m)), "");
}

TEST(CliBlend, RatioOneGivesBackThePreparedFirstPerformer) {
  KOSEI_REQUIRE_FILE(kSalsaA);
  KOSEI_REQUIRE_FILE(kSalsaB);
  const fs::path out = testing::temp_dir("cli-blend-one") / "a.bvh";
  const CliRun r =
      cli("blend " + salsa_pair() + " --stop-time 1 --stop-pose 1 --style 1 -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto blended = load_bvh(out.string());
  ASSERT_TRUE(blended.ok()) << blended.error().what();
  AnalysisOptions o;
  o.mirrored = {1};
  auto a = analyse({{kSalsaA, load_bvh(kSalsaA).value()}, {kSalsaB, load_bvh(kSalsaB).value()}}, o);
  ASSERT_TRUE(a.ok());
  const Motion& prepared = a->performers[0].motion;
  ASSERT_EQ(blended->frame_count, prepared.frame_count);
  double angle = 0.0, root = 0.0;
  for (size_t i = 0; i < prepared.rotations.size(); ++i)
    angle = std::max(angle, quat_angle_between(prepared.rotations[i], blended->rotations[i]));
  for (int f = 0; f < prepared.frame_count; ++f)
    root = std::max(root, (prepared.root_positions[f] - blended->root_positions[f]).norm());
  EXPECT_LT(angle, 1e-9);  // through BVH text at 17 digits
  EXPECT_LT(root, 1e-9);
}

TEST(CliBlend, WritesGlbThatLoadsBack) {
  const fs::path dir = testing::temp_dir("cli-blend-glb");
  ASSERT_EQ(cli("demo -o " + quoted(dir)).exit_code, 0);
  const fs::path out = dir / "blend.glb";
  const std::string pair = quoted(dir / "performer-a.bvh") + " " + quoted(dir / "performer-b.bvh");
  const CliRun r = cli("blend " + pair + " --per-part --style 0.2 -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  auto m = load_motion(out.string());
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->frame_count, j["frames"].get<int>());
  EXPECT_GE(m->joint_count(), 20);
}

TEST(CliBlend, BlendsThreeInputs) {
  const fs::path dir = testing::temp_dir("cli-blend-three");
  ASSERT_EQ(cli("demo -o " + quoted(dir)).exit_code, 0);
  const std::string a = quoted(dir / "performer-a.bvh"), b = quoted(dir / "performer-b.bvh");
  const CliRun r =
      cli("blend " + a + " " + b + " " + a + " --stop-time 0.5 -o " + quoted(dir / "three.bvh"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["performers"], 3);
  EXPECT_TRUE(load_bvh((dir / "three.bvh").string()).ok());
}

TEST(CliBlend, ASavedSessionReproducesTheBlendAndCanBeOverridden) {
  const fs::path dir = testing::temp_dir("cli-blend-session");
  ASSERT_EQ(cli("demo -o " + quoted(dir)).exit_code, 0);
  const std::string pair = quoted(dir / "performer-a.bvh") + " " + quoted(dir / "performer-b.bvh");
  const fs::path session = dir / "s.json";
  CliRun r = cli("blend " + pair + " --alpha 0.3 --stop-time 0.7 --stop-pose 0.2 --style 0.9" +
                 " --style-gain 1.4 --save-session " + quoted(session) + " -o " +
                 quoted(dir / "first.bvh"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto saved = nlohmann::json::parse(testing::file_bytes(session));
  EXPECT_EQ(saved["kosei_session"], 1);
  EXPECT_EQ(saved["inputs"][0]["path"], "performer-a.bvh");  // relative to the session
  EXPECT_DOUBLE_EQ(saved["analysis"]["alpha"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(saved["blend"]["style_gain"].get<double>(), 1.4);
  EXPECT_DOUBLE_EQ(saved["blend"]["body"]["stop_pose"][2][0].get<double>(), 0.2);

  // From the session alone (another working directory, too): the same file, byte for byte.
  r = cli("blend --session " + quoted(session) + " -o " + quoted(dir / "again.bvh"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::file_bytes(dir / "again.bvh"), testing::file_bytes(dir / "first.bvh"));
  // A ratio on the command line replaces the session's.
  r = cli("blend --session " + quoted(session) + " --style 0 -o " + quoted(dir / "other.bvh"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(testing::file_bytes(dir / "other.bvh"), testing::file_bytes(dir / "first.bvh"));
  // So does an analysis option; with a different segmentation the session's ratios no longer
  // fit, so all three are given.
  const int segments = nlohmann::json::parse(r.out)["segments"];
  r = cli("blend --session " + quoted(session) +
          " --segments 5 --stop-time 0.5 --stop-pose 0.5 --style 0.5 -o " +
          quoted(dir / "five.bvh"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LE(nlohmann::json::parse(r.out)["segments"].get<int>(), 5);
  EXPECT_NE(nlohmann::json::parse(r.out)["segments"].get<int>(), segments);

  // A session whose ratios do not fit the analysis is refused, naming the session.
  r = cli("blend --session " + quoted(session) + " --segments 3 -o " + quoted(dir / "x.bvh"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(session.string() + ": its ratios do not fit the analysis"),
            std::string::npos)
      << r.err;
}

TEST(CliBlend, UsageErrorsExitWithTwo) {
  const fs::path dir = testing::temp_dir("cli-blend-usage");
  ASSERT_EQ(cli("demo -o " + quoted(dir)).exit_code, 0);
  const std::string pair = quoted(dir / "performer-a.bvh") + " " + quoted(dir / "performer-b.bvh");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {pair, "blend needs an output file"},
      {pair + " -o out.fbx", "out.fbx: the output must be .bvh, .glb or .gltf"},
      {quoted(dir / "performer-a.bvh") + " -o out.bvh", "blend needs at least two input files"},
      {pair + " --style 2.5 -o out.bvh", "--style needs a number from -1.0 to 2.0, got '2.5'"},
      {pair + " --stop-time x -o out.bvh", "--stop-time needs a number"},
      {pair + " --style-gain -1 -o out.bvh", "--style-gain needs a number from 0.0 to 3.0"},
      {pair + " --mirror 2 -o out.bvh", "--mirror needs a performer index from 0 to 1"},
      {pair + " --frobnicate -o out.bvh", "unknown option '--frobnicate'"},
  };
  for (const Case& c : cases) {
    const CliRun r = cli("blend " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(CliBlend, RefusesToOverwriteAnInputAndReportsBadFiles) {
  const fs::path dir = testing::temp_dir("cli-blend-refuse");
  ASSERT_EQ(cli("demo -o " + quoted(dir)).exit_code, 0);
  const fs::path a = dir / "performer-a.bvh", b = dir / "performer-b.bvh";
  const std::string pair = quoted(a) + " " + quoted(b);
  const std::string before = testing::file_bytes(b);
  // The output onto an input, through another spelling of its path.
  CliRun r = cli("blend " + pair + " -o " + quoted(dir / "." / "performer-b.bvh"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to overwrite an input file"), std::string::npos) << r.err;
  EXPECT_EQ(testing::file_bytes(b), before);
  // The saved session onto an input.
  r = cli("blend " + pair + " --save-session " + quoted(a) + " -o " + quoted(dir / "out.bvh"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to overwrite an input file"), std::string::npos) << r.err;
  // The output onto the session it reads.
  ASSERT_EQ(cli("blend " + pair + " --save-session " + quoted(dir / "s.json") + " -o " +
                quoted(dir / "out.bvh"))
                .exit_code,
            0);
  const std::string session = testing::file_bytes(dir / "s.json");
  r = cli("blend --session " + quoted(dir / "s.json") + " -o " + quoted(dir / "s.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(testing::file_bytes(dir / "s.json"), session);

  // A missing input and a session of an unknown version name their files.
  r = cli("blend " + quoted(a) + " /nonexistent/b.bvh -o " + quoted(dir / "out.bvh"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/b.bvh"), std::string::npos) << r.err;
  const fs::path future = dir / "future.json";
  std::ofstream(future) << "{\n  \"kosei_session\": 7,\n  \"inputs\": []\n}\n";
  r = cli("blend --session " + quoted(future) + " -o " + quoted(dir / "out.bvh"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(future.string() + ":2: unsupported session version 7"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace kosei
