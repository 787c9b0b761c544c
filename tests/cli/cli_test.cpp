// End-to-end tests of kosei-cli: the command line a user types, its JSON and its exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::CliRun;
using testing::quoted;

CliRun cli(const std::string& args) {
  return testing::run_cli(args);
}

std::string read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Cli, InfoReportsFramesFpsAndBodyMapForSalsa) {
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const CliRun r = cli("info " + quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 1197);
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 120.0);
  EXPECT_NEAR(j["duration_s"].get<double>(), 1196.0 / 120.0, 1e-9);
  EXPECT_EQ(j["joints"], 43);
  EXPECT_EQ(j["root"], "hip");
  EXPECT_NEAR(j["height"].get<double>(), 1.18, 0.05);
  EXPECT_EQ(j["body_map"]["waist"], "hip");
  EXPECT_EQ(j["body_map"]["left_hand"], "lHand");
  EXPECT_EQ(j["body_map"]["right_hand"], "rHand");
  EXPECT_EQ(j["body_map"]["left_foot"], "lFoot");
  EXPECT_EQ(j["body_map"]["right_foot"], "rFoot");
}

TEST(Cli, InfoReportsBandaiWalkInCentimetres) {
  const std::string path = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  KOSEI_REQUIRE_FILE(path);
  const CliRun r = cli("info " + quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 273);
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 30.0);
  EXPECT_EQ(j["joints"], 22);
  EXPECT_EQ(j["root"], "joint_Root");
  EXPECT_GT(j["height"].get<double>(), 120.0);
  EXPECT_LT(j["height"].get<double>(), 200.0);
  EXPECT_EQ(j["body_map"]["waist"], "Hips");
  EXPECT_EQ(j["body_map"]["left_hand"], "Hand_L");
  EXPECT_EQ(j["body_map"]["right_foot"], "Foot_R");
}

TEST(Cli, BadFileGivesFileAndLineAndNonZeroExit) {
  const auto dir = testing::temp_dir("cli-bad");
  const std::string path = (dir / "bad.bvh").string();
  std::ofstream(path) << "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0\n";
  const CliRun r = cli("info " + quoted(path));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(path + ":4:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, MissingFileAndUnknownOptionsAreErrors) {
  CliRun r = cli("info /nonexistent/file.bvh");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/file.bvh"), std::string::npos) << r.err;
  r = cli("info a.bvh --frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '--frobnicate'"), std::string::npos) << r.err;
  r = cli("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  r = cli("info x.fbx");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unsupported file type '.fbx'"), std::string::npos) << r.err;
}

TEST(Cli, ConvertRoundTripsAndRefusesToOverwriteItsInput) {
  const std::string path = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const auto dir = testing::temp_dir("cli-convert");
  const std::string out = (dir / "copy.bvh").string();
  CliRun r = cli("convert " + quoted(path) + " " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto a = load_bvh(path);
  auto b = load_bvh(out);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->frame_count, b->frame_count);
  EXPECT_EQ(a->skeleton.names, b->skeleton.names);

  // Converting a file onto itself (even through another spelling of the path) is refused and the
  // file is left as it was.
  const auto before = std::filesystem::file_size(out);
  const std::string other_spelling = (dir / "." / "copy.bvh").string();
  r = cli("convert " + quoted(out) + " " + quoted(other_spelling));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to overwrite an input file"), std::string::npos) << r.err;
  EXPECT_EQ(std::filesystem::file_size(out), before);
}

TEST(Cli, DemoWritesThePairAndItsGroundTruth) {
  const auto dir = testing::temp_dir("cli-demo");
  const CliRun r = cli("demo -o " + quoted(dir.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"performer-a.bvh", "performer-b.bvh"}) {
    auto m = load_bvh((dir / name).string());
    ASSERT_TRUE(m.ok()) << m.error().what();
    EXPECT_GE(m->joint_count(), 20);
    EXPECT_GE(m->duration(), 8.0);
    EXPECT_DOUBLE_EQ(m->fps(), 120.0);
  }
  std::ifstream truth(dir / "demo-truth.json");
  const auto j = nlohmann::json::parse(truth);
  ASSERT_EQ(j["performers"].size(), 2u);
  EXPECT_GE(j["performers"][0]["key_times_s"].size(), 10u);
  EXPECT_EQ(j["performers"][0]["stop_frames"]["left_hand"].front(), 0);
}

// --choreography: the built-in asset danced from a file gives the built-in demo, a malformed
// file is refused with FILE:LINE and nothing is written.
TEST(Cli, DemoDancesAChoreographyFileAndRefusesABadOne) {
  const auto dir = testing::temp_dir("cli-demo-choreography");
  const std::string asset = std::string(KOSEI_SOURCE_DIR) + "/assets/demo/choreography.json";
  ASSERT_EQ(cli("demo -o " + quoted(dir / "built-in")).exit_code, 0);
  CliRun r = cli("demo -o " + quoted(dir / "from-file") + " --choreography " + quoted(asset));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"performer-a.bvh", "performer-b.bvh", "demo-truth.json"})
    EXPECT_EQ(read_whole(dir / "built-in" / name), read_whole(dir / "from-file" / name)) << name;
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << "{\n  \"format\": \"kosei-demo-choreography\",\n  \"version\": 1,\n"
                        "  \"keys\": [1, 2]\n}\n";
  r = cli("demo -o " + quoted(dir / "bad") + " --choreography " + quoted(bad));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad + ":4: '/keys/0' must be an object"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "performer-a.bvh"));
}

TEST(Cli, AnalyseWritesTheDocumentedJson) {
  const auto dir = testing::temp_dir("cli-analyse");
  ASSERT_EQ(cli("demo -o " + quoted(dir.string())).exit_code, 0);
  const std::string a = (dir / "performer-a.bvh").string();
  const std::string b = (dir / "performer-b.bvh").string();
  const std::string out = (dir / "analysis.json").string();
  const CliRun r = cli("analyse " + quoted(a) + " " + quoted(b) + " --timings -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["performers"].size(), 2u);
  for (const auto& p : j["performers"]) {
    const auto frames = p["frames"].get<int>();
    const auto seg = p["segment_frames"].get<std::vector<int>>();
    EXPECT_EQ(seg.front(), 0);
    EXPECT_EQ(seg.back(), frames - 1);
    EXPECT_TRUE(std::is_sorted(seg.begin(), seg.end()));
    EXPECT_DOUBLE_EQ(p["fps"].get<double>(), 120.0);
  }
  EXPECT_EQ(j["performers"][0]["file"], a);
  EXPECT_TRUE(j["alignments"][0].is_null());
  const auto path = j["alignments"][1]["path"];
  EXPECT_EQ(path.front(), nlohmann::json::array({0, 0}));
  EXPECT_EQ(path.back()[0], j["performers"][0]["frames"].get<int>() - 1);
  EXPECT_EQ(path.back()[1], j["performers"][1]["frames"].get<int>() - 1);
  EXPECT_GT(j["alignments"][1]["cost"].get<double>(), 0.0);
  EXPECT_EQ(j["speed_curve"].size(), path.size());
  ASSERT_GE(j["gaussians"].size(), 5u);
  for (const auto& g : j["gaussians"]) {
    EXPECT_GT(g["weight"].get<double>(), 0.0);
    EXPECT_GT(g["sigma"].get<double>(), 0.0);
    EXPECT_TRUE(g.contains("center"));
  }
  EXPECT_GT(j["performers"][0]["baseline_segment_frames"].size(),
            j["performers"][0]["segment_frames"].size());
  EXPECT_LE(j["max_reconstruction_error_rad"].get<double>(), 1e-5);
  EXPECT_TRUE(j["timings_ms"].contains("total"));
  EXPECT_GT(j["peak_rss_mb"].get<double>(), 0.0);
}

// "analyze" (American spelling) is an alias of "analyse": the same bytes.
TEST(Cli, AnalyzeIsAnAliasOfAnalyse) {
  const auto dir = testing::temp_dir("cli-analyze-alias");
  ASSERT_EQ(cli("demo -o " + quoted(dir.string())).exit_code, 0);
  const std::string pair =
      quoted((dir / "performer-a.bvh").string()) + " " + quoted((dir / "performer-b.bvh").string());
  ASSERT_EQ(cli("analyse " + pair + " -o " + quoted(dir / "british.json")).exit_code, 0);
  const CliRun r = cli("analyze " + pair + " -o " + quoted(dir / "american.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::file_bytes(dir / "american.json"), testing::file_bytes(dir / "british.json"));
}

TEST(Cli, AnalyseRefusesBadOptionsAndNeverOverwritesAnInput) {
  const auto dir = testing::temp_dir("cli-analyse-bad");
  ASSERT_EQ(cli("demo -o " + quoted(dir.string())).exit_code, 0);
  const std::string a = quoted((dir / "performer-a.bvh").string());
  const std::string b = quoted((dir / "performer-b.bvh").string());
  CliRun r = cli("analyse " + a + " " + b + " --mirror 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mirror needs a performer index from 0 to 1, got '2'"), std::string::npos)
      << r.err;
  r = cli("analyse " + a + " " + b + " --effector nose");
  EXPECT_EQ(r.exit_code, 2);
  r = cli("analyse " + a + " " + b + " --segments 0");
  EXPECT_EQ(r.exit_code, 2);
  r = cli("analyse " + a);
  EXPECT_EQ(r.exit_code, 2);
  const auto before = std::filesystem::file_size(dir / "performer-b.bvh");
  r = cli("analyse " + a + " " + b + " -o " + b);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to overwrite an input file"), std::string::npos) << r.err;
  EXPECT_EQ(std::filesystem::file_size(dir / "performer-b.bvh"), before);
}

TEST(Cli, AnalyseThreePerformersPerPart) {
  const auto dir = testing::temp_dir("cli-analyse-3");
  ASSERT_EQ(cli("demo -o " + quoted(dir.string())).exit_code, 0);
  const std::string a = quoted((dir / "performer-a.bvh").string());
  const std::string b = quoted((dir / "performer-b.bvh").string());
  const CliRun r = cli("analyse " + a + " " + b + " " + a + " --per-part --segments 12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["performers"].size(), 3u);
  EXPECT_EQ(j["gaussians"].size(), 12u);
  EXPECT_TRUE(j["performers"][2]["part_segment_frames"].contains("left_foot"));
  // Performer 2 is performer 0 again: same stop times.
  EXPECT_EQ(j["performers"][2]["segment_frames"], j["performers"][0]["segment_frames"]);
}

}  // namespace
}  // namespace kosei
