// `kosei-cli blend` and the foot clean-up: on by default, --no-contact-cleanup and the session's
// "contact_cleanup" turn it off, and the summary reports sliding and penetration.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/formats/motion_io.h"
#include "core/model/body_map.h"
#include "core/model/motion_height.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::max_displacement;
using testing::quoted;

const std::string kNormal = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
const std::string kFeminine = testing::shared_data("bandai-styles/dataset-2_walk_feminine_001.bvh");

std::string walks() {
  return quoted(kNormal) + " " + quoted(kFeminine);
}

// True when the two motions have the same frames, bit for bit.
bool same_motion(const Motion& a, const Motion& b) {
  return a.frame_count == b.frame_count && a.rotations == b.rotations &&
         a.root_positions == b.root_positions;
}

TEST(CliContacts, CleansByDefaultAndReportsSliding) {
  KOSEI_REQUIRE_FILE(kNormal);
  KOSEI_REQUIRE_FILE(kFeminine);
  const fs::path dir = testing::temp_dir("cli-contacts");
  const CliRun on = testing::run_cli("blend " + walks() + " -o " + quoted(dir / "on.bvh") +
                                     " --save-session " + quoted(dir / "on.json"));
  ASSERT_EQ(on.exit_code, 0) << on.err;
  const CliRun off =
      testing::run_cli("blend " + walks() + " --no-contact-cleanup -o " + quoted(dir / "off.bvh") +
                       " --save-session " + quoted(dir / "off.json"));
  ASSERT_EQ(off.exit_code, 0) << off.err;

  const auto j = nlohmann::json::parse(on.out);
  ASSERT_TRUE(j.contains("contacts"));
  const auto& c = j["contacts"];
  EXPECT_EQ(c["cleanup"], true);
  EXPECT_EQ(c["cleanup_strength"], 1.0);  // the even blend is far from either performer
  ASSERT_EQ(c["inputs"].size(), 2u);
  const double cleaned = c["cleaned_blend"]["sliding_cm_per_s"].get<double>();
  for (const auto& in : c["inputs"]) {
    EXPECT_GT(in["sliding_cm_per_s"].get<double>(), 0.0);
    EXPECT_LE(cleaned, in["sliding_cm_per_s"].get<double>());
    EXPECT_GE(in["penetration_share"].get<double>(), 0.0);
  }
  EXPECT_LT(cleaned, c["raw_blend"]["sliding_cm_per_s"].get<double>());
  EXPECT_GT(c["left_contacts"].get<int>(), 0);
  EXPECT_EQ(j["frames"], nlohmann::json::parse(off.out)["frames"]);
  EXPECT_EQ(nlohmann::json::parse(off.out)["contacts"]["cleanup"], false);

  // The two outputs differ; the session remembers the choice, and blending from it repeats it.
  auto a = load_motion((dir / "on.bvh").string());
  auto b = load_motion((dir / "off.bvh").string());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(same_motion(*a, *b));
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "off.json"))["contact_cleanup"], false);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "on.json"))["contact_cleanup"], true);
  const CliRun again = testing::run_cli("blend --session " + quoted(dir / "off.json") + " -o " +
                                        quoted(dir / "again.bvh"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  auto c2 = load_motion((dir / "again.bvh").string());
  ASSERT_TRUE(c2.ok());
  EXPECT_TRUE(same_motion(*c2, *b));
}

// With the clean-up on (the default) ratio 1 exports performer A as captured, the same file as
// without the clean-up, and a ratio just below 1 exports nearly the same motion: the clean-up
// fades out towards a performer (core/contacts/blend_cleanup.h) instead of jumping off at ratio 1.
TEST(CliContacts, RatioOneIsThePerformerAndLeavingItMovesLittle) {
  const fs::path dir = testing::temp_dir("cli-contacts-ends");
  ASSERT_EQ(testing::run_cli("demo -o " + quoted(dir)).exit_code, 0);
  const std::string pair = quoted(dir / "performer-a.bvh") + " " + quoted(dir / "performer-b.bvh");
  auto blend = [&](const std::string& r, const std::string& extra, const std::string& file) {
    const CliRun run = testing::run_cli("blend " + pair + " --stop-time " + r + " --stop-pose " +
                                        r + " --style " + r + extra + " -o " + quoted(dir / file));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return run.exit_code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json{};
  };
  const auto one = blend("1", "", "one.bvh");
  blend("1", " --no-contact-cleanup", "one-raw.bvh");
  const auto near = blend("0.9999", "", "near.bvh");
  blend("0.9999", " --no-contact-cleanup", "near-raw.bvh");
  EXPECT_EQ(one["contacts"]["cleanup_strength"], 0.0);
  EXPECT_GT(near["contacts"]["cleanup_strength"].get<double>(), 0.0);
  EXPECT_LT(near["contacts"]["cleanup_strength"].get<double>(), 1e-4);
  EXPECT_EQ(testing::file_bytes(dir / "one.bvh"), testing::file_bytes(dir / "one-raw.bvh"));
  auto a = load_motion((dir / "one.bvh").string());
  auto b = load_motion((dir / "near.bvh").string());
  auto b_raw = load_motion((dir / "near-raw.bvh").string());
  ASSERT_TRUE(a.ok() && b.ok() && b_raw.ok());
  const double height = motion_height(*a, find_body_map(a->skeleton));
  EXPECT_LT(max_displacement(*a, *b), 1e-3 * height);
  EXPECT_LT(max_displacement(*b, *b_raw), 1e-5 * height);
}

TEST(CliContacts, UsageMentionsTheSwitch) {
  const CliRun r = testing::run_cli("blend");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--no-contact-cleanup"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace kosei
