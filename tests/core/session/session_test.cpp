// Session files: round trips of every stored setting and ratio, paths relative to the session,
// errors with file and line, refused versions, and a re-analysed session giving the same blend.
#include "core/session/session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "core/formats/motion_io.h"
#include "core/synthesis/synthesis.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

// A session with every stored option away from its default and awkward ratio values.
Session unusual_session(const fs::path& dir) {
  Session s;
  s.inputs = {(dir / "data" / "a.bvh").string(), (dir / "data" / "b.bvh").string(),
              "/elsewhere/c.bvh"};
  s.options.reference = 1;
  s.options.mirrored = {2, 0};
  s.options.effectors = {BodyPart::RightHand, BodyPart::LeftFoot};
  s.options.per_part = true;
  s.options.dtw.alpha = 0.3;
  s.options.dtw.beta = 1.0 / 0.07;
  s.options.dtw.band = 80;
  s.options.mixture.components = 7;
  s.options.velocity.smoothing_s = 1.0 / 47.0;
  s.reference_skeleton_path = (dir / "skeleton.bvh").string();
  const RatioShape shape{3, 4, {2, 3, 1, 5}};
  BlendRatios r = uniform_ratios(shape, 1.0 / 3.0, 0.1, 0.7);
  r.body.stop_pose[3] = 1.5, r.body.stop_pose[4] = -0.3, r.body.stop_pose[5] = -0.2;
  r.limbs[2].style[0] = 0.1 + 0.2, r.limbs[2].style[1] = 0.35,
  r.limbs[2].style[2] = 1 - (0.1 + 0.2) - 0.35;
  r.style_gain = 1.25;
  s.ratios = r;
  return s;
}

TEST(Session, RoundTripsEveryOptionAndRatioExactly) {
  const fs::path dir = fs::path(testing::temp_dir("session-roundtrip")).lexically_normal();
  const Session s = unusual_session(dir);
  const std::string path = (dir / "sessions" / "s.json").string();
  fs::create_directories(dir / "sessions");
  ASSERT_TRUE(save_session(s, path).ok());
  auto back = load_session(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->inputs, s.inputs);
  EXPECT_TRUE(same_settings(back->options, s.options));
  EXPECT_EQ(back->reference_skeleton_path, s.reference_skeleton_path);
  ASSERT_TRUE(back->ratios.has_value());
  EXPECT_EQ(*back->ratios, *s.ratios);  // every double bit for bit
  // Saving what was loaded gives the same text.
  EXPECT_EQ(session_text(*back, path), session_text(s, path));

  // same_settings() notices every stored option.
  AnalysisOptions o = s.options;
  EXPECT_TRUE(same_settings(o, back->options));
  o.dtw.band = 81;
  EXPECT_FALSE(same_settings(o, back->options));
  o = s.options;
  o.velocity.smoothing_s *= 1.0 + 1e-15;
  EXPECT_FALSE(same_settings(o, back->options));
}

TEST(Session, DefaultsAndNoRatiosRoundTrip) {
  const fs::path dir = testing::temp_dir("session-defaults");
  Session s;
  s.inputs = {(dir / "a.bvh").string(), (dir / "b.bvh").string()};
  const std::string path = (dir / "s.json").string();
  ASSERT_TRUE(save_session(s, path).ok());
  auto back = load_session(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_TRUE(same_settings(back->options, AnalysisOptions{}));
  EXPECT_FALSE(back->ratios.has_value());
  EXPECT_TRUE(back->reference_skeleton_path.empty());
  auto options = session_analysis_options(*back);
  ASSERT_TRUE(options.ok());
  EXPECT_FALSE(options->reference_skeleton.has_value());
}

TEST(Session, PathsAreStoredRelativeToTheSessionAndFollowAMovedFolder) {
  const fs::path dir = testing::temp_dir("session-paths");
  const Session s = unusual_session(dir);
  const std::string path = (dir / "s.json").string();
  ASSERT_TRUE(save_session(s, path).ok());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"path\": \"data/a.bvh\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"reference_skeleton\": \"skeleton.bvh\""), std::string::npos);
  EXPECT_EQ(text.find(dir.string()), std::string::npos) << "paths below the session: relative";
  EXPECT_NE(text.find("\"path\": \"/elsewhere/c.bvh\""), std::string::npos) << "others absolute";
  // Ratios read one line per boundary.
  EXPECT_NE(text.find("[1.5, -0.3, -0.2]"), std::string::npos) << text;

  // The same text in another folder names the files next to it.
  const fs::path moved = testing::temp_dir("session-moved");
  auto back = parse_session(text, (moved / "s.json").string());
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->inputs[0], (moved / "data" / "a.bvh").lexically_normal().string());
  EXPECT_EQ(back->inputs[2], "/elsewhere/c.bvh");
  EXPECT_EQ(back->reference_skeleton_path, (moved / "skeleton.bvh").lexically_normal().string());
}

// The error of parsing `text` as the file /x/s.json.
std::string parse_error(const std::string& text) {
  auto r = parse_session(text, "/x/s.json");
  EXPECT_FALSE(r.ok()) << text;
  return r.ok() ? std::string() : r.error().what();
}

TEST(Session, ErrorsNameTheFileAndLine) {
  const std::string head =
      "{\n  \"kosei_session\": 1,\n  \"inputs\": [{\"path\": \"a.bvh\"}, {\"path\": \"b.bvh\"}]";
  EXPECT_EQ(parse_error(head + ",\n  \"analysis\": {\n    \"alpha\": 0.5,\n    \"beta\": ]\n}"),
            "/x/s.json:6: invalid JSON: syntax error while parsing value - unexpected ']'; "
            "expected '[', '{', or a literal");
  EXPECT_EQ(parse_error("{\n  \"kosei_session\": 2,\n  \"inputs\": []\n}"),
            "/x/s.json:2: unsupported session version 2 (this kosei reads version 1)");
  EXPECT_EQ(parse_error("{\"inputs\": []}"),
            "/x/s.json:1: not a kosei session (no \"kosei_session\" version number)");
  EXPECT_EQ(parse_error(head + ",\n  \"analysis\": {\n    \"alpha\": \"high\"\n  }\n}"),
            "/x/s.json:5: '/analysis/alpha' must be a number");
  EXPECT_EQ(parse_error(head + ",\n  \"analysis\": {\n    \"alpah\": 0.2\n  }\n}"),
            "/x/s.json:5: unknown key 'alpah' in '/analysis'");
  EXPECT_EQ(parse_error(head + ",\n  \"analysis\": {\"alpha\": 1.5}\n}"),
            "/x/s.json:4: alpha must lie in [0, 1)");
  EXPECT_EQ(parse_error(head + ",\n  \"analysis\": {\"reference\": 2}\n}"),
            "/x/s.json:4: reference 2 is not an input (0 to 1)");
  EXPECT_EQ(parse_error(head + ",\n  \"analysis\": {\"effectors\": [\"left_hand\", \"nose\"]}\n}"),
            "/x/s.json:4: unknown effector 'nose' (expected left_hand, right_hand, left_foot or "
            "right_foot)");
  EXPECT_EQ(parse_error("{\n  \"kosei_session\": 1,\n  \"inputs\": [{\"path\": \"a.bvh\"}]\n}"),
            "/x/s.json:3: a session needs at least two inputs");
  EXPECT_EQ(parse_error("{\n  \"kosei_session\": 1\n}"),
            "/x/s.json:1: missing 'inputs' in the session");
  const std::string blend =
      ",\n  \"blend\": {\n    \"body\": {\n      \"stop_time\": [[1, 0], [1, 0]],\n"
      "      \"stop_pose\": [[1, 0], [0.5, 0.5, 0]],\n      \"style\": [[1, 0]]\n    }\n  }\n}";
  EXPECT_EQ(parse_error(head + blend),
            "/x/s.json:7: '/blend/body/stop_pose/1' must hold 2 weights, one per input");
  const std::string sums =
      ",\n  \"blend\": {\n    \"body\": {\n      \"stop_time\": [[1, 0], [1, 0]],\n"
      "      \"stop_pose\": [[1, 0], [0.5, 0.6]],\n      \"style\": [[1, 0]]\n    }\n  }\n}";
  EXPECT_EQ(parse_error(head + sums), "/x/s.json:4: body stop_pose 1: weights sum to 1.1, not 1");
  const std::string shape =
      ",\n  \"blend\": {\n    \"body\": {\n      \"stop_time\": [[1, 0]],\n"
      "      \"stop_pose\": [[1, 0], [1, 0]],\n      \"style\": [[1, 0]]\n    }\n  }\n}";
  EXPECT_NE(parse_error(head + shape).find("/x/s.json:5: '/blend/body' needs one stop_time"),
            std::string::npos);

  // Reading a file that does not exist names it.
  auto missing = load_session("/nonexistent/s.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().what().find("/nonexistent/s.json"), std::string::npos);
  // A session cannot be saved into a folder that does not exist.
  EXPECT_FALSE(save_session(unusual_session("/tmp"), "/nonexistent/dir/s.json").ok());
}

// Analyses the files with the options and blends them with the ratios.
Motion analyse_and_blend(const std::vector<std::string>& files, const AnalysisOptions& o,
                         const BlendRatios& ratios) {
  std::vector<NamedMotion> inputs;
  for (const std::string& f : files) {
    auto m = load_motion(f);
    EXPECT_TRUE(m.ok()) << m.error().what();
    inputs.push_back({f, m.ok() ? std::move(m.value()) : Motion{}});
  }
  auto a = analyse(std::move(inputs), o);
  EXPECT_TRUE(a.ok()) << a.error().what();
  if (!a.ok()) return {};
  auto shape = ratio_shape(*a);
  EXPECT_TRUE(shape.ok());
  EXPECT_EQ(problem_of(validate_ratios(ratios, *shape)), "");
  auto m = synthesise(*a, ratios);
  EXPECT_TRUE(m.ok()) << m.error().what();
  return m.ok() ? std::move(m.value()) : Motion{};
}

// Blends, saves the session, loads it, re-analyses from its files and options and blends its
// ratios: the same motion, bit for bit.
void expect_same_blend_from_session(const std::vector<std::string>& files, AnalysisOptions o,
                                    const std::string& skeleton_path, const std::string& tag) {
  if (!skeleton_path.empty()) o.reference_skeleton = load_motion(skeleton_path)->skeleton;
  std::vector<NamedMotion> inputs;
  for (const std::string& f : files) inputs.push_back({f, load_motion(f).value()});
  auto a = analyse(std::move(inputs), o);
  ASSERT_TRUE(a.ok()) << a.error().what();
  auto shape = ratio_shape(*a);
  ASSERT_TRUE(shape.ok());
  BlendRatios ratios = uniform_ratios(*shape, 0.3, 0.65, 0.8);
  ratios.body.style[0] = 0.1, ratios.body.style[1] = 0.9;
  ratios.style_gain = 1.3;
  auto expected = synthesise(*a, ratios);
  ASSERT_TRUE(expected.ok());

  Session s;
  s.inputs = files;
  s.options = o;
  s.reference_skeleton_path = skeleton_path;
  s.ratios = ratios;
  const std::string path = (testing::temp_dir(tag) / "s.json").string();
  ASSERT_TRUE(save_session(s, path).ok());
  auto back = load_session(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  auto options = session_analysis_options(*back);
  ASSERT_TRUE(options.ok()) << options.error().what();
  const Motion again = analyse_and_blend(back->inputs, *options, *back->ratios);
  ASSERT_EQ(again.frame_count, expected->frame_count);
  EXPECT_TRUE(again.rotations == expected->rotations);
  EXPECT_TRUE(again.root_positions == expected->root_positions);
}

TEST(Session, ReanalysingALoadedSessionGivesTheSameBlendOnTheDemoPair) {
  const fs::path dir = testing::temp_dir("session-demo");
  auto pair = generate_demo_pair();
  std::vector<std::string> files;
  for (const DemoPerformer& p : pair) {
    files.push_back((dir / (p.name + ".bvh")).string());
    ASSERT_TRUE(save_bvh(p.motion, files.back()).ok());
  }
  AnalysisOptions o;
  o.per_part = true;
  o.reference = 1;
  o.dtw.alpha = 0.4;
  o.velocity.smoothing_s = 0.02;
  expect_same_blend_from_session(files, o, files[0], "session-demo-blend");
}

TEST(Session, ReanalysingALoadedSessionGivesTheSameBlendOnTheSalsaPair) {
  const std::string a = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string b = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(a);
  KOSEI_REQUIRE_FILE(b);
  AnalysisOptions o;
  o.mirrored = {1};
  o.mixture.components = 12;
  expect_same_blend_from_session({a, b}, o, "", "session-salsa-blend");
}

}  // namespace
}  // namespace kosei
