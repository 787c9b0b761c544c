// End-to-end tests of kosei-cli: the command line a user types, its JSON and its exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/bvh.h"
#include "tests/test_data.h"

namespace kosei {
namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs kosei-cli with `args` (already shell-quoted where needed).
CliRun cli(const std::string& args) {
  const auto dir = testing::temp_dir("cli");
  const std::string err_path = (dir / "stderr.txt").string();
  const std::string command = std::string(KOSEI_CLI_PATH) + " " + args + " 2>" + err_path;
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_path);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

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

}  // namespace
}  // namespace kosei
