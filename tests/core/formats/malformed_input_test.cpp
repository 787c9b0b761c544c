// Malformed input files end to end (issue 7, item 3): every case written to disk and loaded the
// way the app and the CLI load files (load_motion()), so the message must name the path, and for
// BVH the line, in the exact "FILE:LINE: message" shape; each case fails fast, and the ones that
// declare huge sizes fail inside a bounded address space. bvh_reader_test.cpp and
// gltf_import_test.cpp test the parsers on in-memory text; this file tests what a user sees.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/demo/demo.h"
#include "core/formats/motion_io.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::base64;
using testing::join_lines;
using testing::small_bvh_lines;
using testing::small_bvh_with_line;

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Writes `bytes` to a fresh file `name` and returns its path.
std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = (testing::temp_dir("malformed") / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The error of load_motion() on `bytes` saved as `name`, with the file's path replaced by "PATH"
// ("<ok>" when it loads), and the time it took.
struct Outcome {
  std::string error;
  Error detail;
  Clock::duration took{};
};
Outcome load_bytes(const std::string& name, const std::string& bytes) {
  const std::string path = write_file(name, bytes);
  const auto start = Clock::now();
  const auto r = load_motion(path);
  Outcome o;
  o.took = Clock::now() - start;
  if (r.ok()) {
    o.error = "<ok>";
    return o;
  }
  o.detail = r.error();
  o.error = r.error().what();
  if (o.error.rfind(path, 0) == 0) o.error = "PATH" + o.error.substr(path.size());
  return o;
}

#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer needs more address space than it uses
// Limits the address space to its current size plus 256 MB, loads `path`, and exits with 0 when
// loading failed (as it must) and 1 otherwise. Runs in a death-test child process.
[[noreturn]] void exit_after_loading_with_limited_memory(const std::string& path) {
  std::ifstream status("/proc/self/status");
  std::string key;
  long long kb = 0;
  while (status >> key && key != "VmSize:") status.ignore(1 << 12, '\n');
  status >> kb;
  const auto limit = static_cast<rlim_t>(kb + 256 * 1024) * 1024;
  const rlimit rl{limit, limit};
  const bool limited = kb > 0 && setrlimit(RLIMIT_AS, &rl) == 0;
  const bool failed_as_expected = !load_motion(path).ok();
  std::exit(limited && failed_as_expected ? 0 : 1);
}
#endif

// Loading `path` fails in a child process whose address space is what it uses now plus 256 MB.
void expect_fails_in_bounded_memory(const std::string& path) {
#if !defined(__SANITIZE_ADDRESS__)
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(exit_after_loading_with_limited_memory(path), ::testing::ExitedWithCode(0), "");
#else
  EXPECT_FALSE(load_motion(path).ok());
#endif
}

// ---- BVH --------------------------------------------------------------------------------------


struct BvhCase {
  const char* what;
  std::string text;
  std::string expected;  // "PATH:LINE: message"
};

std::string deeply_nested(int depth) {
  std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 0; i < depth; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  return text;
}

TEST(MalformedBvh, EveryCaseNamesTheFileAndLineAndFailsFast) {
  const std::string text = join_lines(small_bvh_lines());
  std::string garbage(4096, '\0');
  std::mt19937 rng(5);
  for (char& c : garbage) c = static_cast<char>(rng());
  garbage.replace(0, 8, "\x89PNG\r\n\x1a\n", 8);
  const std::vector<BvhCase> cases = {
      {"empty", "", "PATH:1: file is empty"},
      {"truncated in the hierarchy", text.substr(0, text.find("\t\tEnd Site")),
       "PATH:9: missing '}' for joint 'Chest' opened on line 6"},
      {"truncated in the header", text.substr(0, text.find("Frame Time")),
       "PATH:17: expected 'Frame Time:' after 'Frames:'"},
      {"truncated in a frame", text.substr(0, text.size() - 14),
       "PATH:20: frame 2 has 5 numbers, expected 9"},
      {"truncated after a frame", text.substr(0, text.find("-1 -2")),
       "PATH:17: 'Frames:' declares 2 frames, but the file has 1"},
      {"CHANNELS 7", small_bvh_with_line(9, "\t\tCHANNELS 7 Zrotation Yrotation Xrotation"),
       "PATH:9: expected a channel count from 0 to 6 after CHANNELS, found '7'"},
      {"fewer values than channels", small_bvh_with_line(20, "1 2 3 4 5 6 7 8"),
       "PATH:20: frame 2 has 8 numbers, expected 9"},
      {"more values than channels", small_bvh_with_line(19, "1 2 3 4 5 6 7 8 9 10"),
       "PATH:19: frame 1 has 10 numbers, expected 9"},
      {"a word in a frame", small_bvh_with_line(19, "1 2 3 4 five 6 7 8 9"),
       "PATH:19: expected a number, found 'five'"},
      {"a word in OFFSET", small_bvh_with_line(8, "\t\tOFFSET 0 ten 0"),
       "PATH:8: expected a number after OFFSET, found 'ten'"},
      {"NaN in a frame", small_bvh_with_line(20, "1 2 3 4 5 NaN 7 8 9"),
       "PATH:20: non-finite value 'NaN'"},
      {"infinity in a frame", small_bvh_with_line(19, "1 2 3 4 5 6 7 8 -inf"),
       "PATH:19: non-finite value '-inf'"},
      {"overflow in a frame", small_bvh_with_line(19, "1e400 2 3 4 5 6 7 8 9"),
       "PATH:19: value out of range '1e400'"},
      {"NaN in OFFSET", small_bvh_with_line(4, "\tOFFSET nan 0 0"),
       "PATH:4: expected a number after OFFSET, found 'nan'"},
      {"infinity in OFFSET", small_bvh_with_line(12, "\t\t\tOFFSET 0 INF 0"),
       "PATH:12: expected a number after OFFSET, found 'INF'"},
      {"huge declared frame count", small_bvh_with_line(17, "Frames: 2147483647"),
       "PATH:17: 'Frames:' declares 2147483647 frames, but the file has 2"},
      {"frame count beyond int", small_bvh_with_line(17, "Frames: 1e12"),
       "PATH:17: expected a frame count from 1 to 2147483647 after 'Frames:', found '1e12'"},
      {"absurd nesting depth", deeply_nested(100000),
       "PATH:" + std::to_string(6 + 3 * 1023) + ": joints are nested more than 1024 levels deep"},
      {"binary garbage", garbage,
       "PATH:1: expected HIERARCHY at the start of the file, found '\\x89PNG'"},
  };
  for (const BvhCase& c : cases) {
    const Outcome o = load_bytes("bad.bvh", c.text);
    EXPECT_EQ(o.error, c.expected) << c.what;
    EXPECT_GE(o.detail.line, 1) << c.what;
    EXPECT_LT(o.took, std::chrono::seconds(2)) << c.what;
  }
}

TEST(MalformedBvh, AHugeDeclaredFrameCountFailsInBoundedMemory) {
  expect_fails_in_bounded_memory(
      write_file("huge.bvh", small_bvh_with_line(17, "Frames: 2147483647")));
}

// ---- glTF -------------------------------------------------------------------------------------

// A valid glTF document: one node rotated by a two-key animation. Accessor 0 holds the key
// times (2 floats), accessor 1 the rotations (2 VEC4 floats), both in one embedded buffer.
struct GltfDoc {
  std::vector<float> times = {0.0f, 1.0f};
  std::vector<float> rotations = {0, 0, 0, 1, 0, 0.70710677f, 0, 0.70710677f};
  json j = {
      {"asset", {{"version", "2.0"}}},
      {"nodes", {{{"name", "hips"}, {"children", {1}}}, {{"name", "chest"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 8}},
        {{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 32}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 2},
         {"type", "SCALAR"},
         {"min", {0.0}},
         {"max", {1.0}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 2}, {"type", "VEC4"}}}},
      {"animations",
       {{{"samplers", {{{"input", 0}, {"output", 1}, {"interpolation", "LINEAR"}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}}}};

  std::string text() const {
    std::string bin(reinterpret_cast<const char*>(times.data()), times.size() * sizeof(float));
    bin.append(reinterpret_cast<const char*>(rotations.data()), rotations.size() * sizeof(float));
    json out = j;
    out["buffers"] = {{{"byteLength", bin.size()},
                       {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
    return out.dump();
  }
};

// The message of a failed load of `bytes` saved as `name`; it must name the file and come fast.
std::string gltf_error(const std::string& name, const std::string& bytes, const char* what) {
  const Outcome o = load_bytes(name, bytes);
  EXPECT_NE(o.error, "<ok>") << what;
  EXPECT_EQ(o.error.rfind("PATH: ", 0), 0u) << what << ": " << o.error;
  EXPECT_LT(o.took, std::chrono::seconds(2)) << what;
  return o.error;
}

TEST(MalformedGltf, TheTestDocumentIsValid) {
  const Outcome o = load_bytes("ok.gltf", GltfDoc().text());
  EXPECT_EQ(o.error, "<ok>");
}

TEST(MalformedGltf, EmptyFilesAreReportedAsEmpty) {
  EXPECT_EQ(gltf_error("empty.gltf", "", "empty .gltf"), "PATH: file is empty");
  EXPECT_EQ(gltf_error("empty.glb", "", "empty .glb"), "PATH: file is empty");
  EXPECT_EQ(gltf_error("blank.gltf", " \n\t\n", "blank .gltf"), "PATH: file is empty");
}

TEST(MalformedGltf, JsonSyntaxErrorsGiveTheirPosition) {
  const std::string text = GltfDoc().text();
  std::string e = gltf_error("cut.gltf", text.substr(0, text.size() / 2), "cut JSON");
  EXPECT_NE(e.find("parse error at line 1, column " + std::to_string(text.size() / 2 + 1)),
            std::string::npos)
      << e;
  e = gltf_error("comma.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n}\n", "trailing comma");
  EXPECT_NE(e.find("line 3, column 1"), std::string::npos) << e;
  gltf_error("array.gltf", "[1, 2, 3]", "not an object");
}

TEST(MalformedGltf, BinaryGarbageIsRejected) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    std::string junk(1 + rng() % 2048, '\0');
    for (char& c : junk) c = static_cast<char>(rng());
    gltf_error("junk.gltf", junk, "garbage .gltf");
    gltf_error("junk.glb", junk, "garbage .glb");
    gltf_error("magic.glb", "glTF" + junk, "garbage after the GLB magic");
  }
}

TEST(MalformedGltf, EveryTruncationOfAGlbFileIsRejected) {
  const auto dir = testing::temp_dir("malformed-glb");
  const std::string good = (dir / "good.glb").string();
  ASSERT_TRUE(save_motion(testing::cached_demo_pair()[0].motion, good).ok());
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  std::vector<size_t> cuts = {1, 4, 11, 12, 19, 20, 27, 28, 100, bytes.size() - 1};
  for (size_t n = 256; n < bytes.size(); n += bytes.size() / 23) cuts.push_back(n);
  for (size_t n : cuts) {
    const std::string e = gltf_error("cut.glb", bytes.substr(0, n), "truncated .glb");
    EXPECT_FALSE(e.empty()) << n;
  }
}

TEST(MalformedGltf, NanAndInfinityInAccessorsAreRejected) {
  GltfDoc nan_rotation;
  nan_rotation.rotations[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(gltf_error("nan.gltf", nan_rotation.text(), "NaN rotation"),
            "PATH: animation sampler 0: non-finite output value");
  GltfDoc inf_time;
  inf_time.times[1] = std::numeric_limits<float>::infinity();
  const std::string e = gltf_error("inf.gltf", inf_time.text(), "infinite key time");
  EXPECT_NE(e.find("key times"), std::string::npos) << e;
}

TEST(MalformedGltf, AccessorsPointingPastTheirBufferAreRejected) {
  GltfDoc past_view;
  past_view.j["accessors"][1]["count"] = 3;  // 48 bytes in a 32-byte view
  std::string e = gltf_error("past.gltf", past_view.text(), "count past the view");
  EXPECT_NE(e.find("does not fit"), std::string::npos) << e;
  GltfDoc offset;
  offset.j["accessors"][1]["byteOffset"] = 16;
  e = gltf_error("offset.gltf", offset.text(), "offset past the view");
  EXPECT_NE(e.find("does not fit"), std::string::npos) << e;
  GltfDoc view;
  view.j["bufferViews"][1]["byteLength"] = 4000;  // the buffer has 40 bytes
  gltf_error("view.gltf", view.text(), "view past the buffer");
  GltfDoc missing;
  missing.j["accessors"][1]["bufferView"] = 7;
  gltf_error("missing.gltf", missing.text(), "missing view");
}

TEST(MalformedGltf, HugeDeclaredCountsFailFastInBoundedMemory) {
  // 16 million rotations (64 million values: 512 MB as doubles) declared over a 32-byte view.
  GltfDoc huge;
  huge.j["accessors"][1]["count"] = 16'000'000;
  const std::string e = gltf_error("huge.gltf", huge.text(), "huge count");
  EXPECT_NE(e.find("does not fit"), std::string::npos) << e;
  expect_fails_in_bounded_memory(write_file("huge.gltf", huge.text()));
  GltfDoc huger;
  huger.j["accessors"][1]["count"] = 4'000'000'000u;
  gltf_error("huger.gltf", huger.text(), "count beyond 2^31");
  GltfDoc times;
  times.j["accessors"][0]["count"] = 60'000'000;
  gltf_error("times.gltf", times.text(), "huge key count");
  expect_fails_in_bounded_memory(write_file("times.gltf", times.text()));
}

// ---- The CLI ----------------------------------------------------------------------------------

TEST(MalformedCli, InfoOnABadFileExitsNonZeroWithTheMessageOnStderr) {
  struct Bad {
    std::string name, bytes, message;  // message: what follows "PATH"
  };
  GltfDoc nan_rotation;
  nan_rotation.rotations[5] = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Bad> bad = {
      {"nan.bvh", small_bvh_with_line(20, "1 2 3 4 5 NaN 7 8 9"), ":20: non-finite value 'NaN'"},
      {"empty.bvh", "", ":1: file is empty"},
      {"deep.bvh", deeply_nested(5000), ":" + std::to_string(6 + 3 * 1023) + ": joints are nested"},
      {"empty.glb", "", ": file is empty"},
      {"nan.gltf", nan_rotation.text(), ": animation sampler 0: non-finite output value"},
      {"junk.glb", "glTF\x02\x00\x00\x00\xff\xff\xff\xff", ": "},
  };
  for (const Bad& b : bad) {
    const std::string path = write_file(b.name, b.bytes);
    const testing::CliRun r = testing::run_cli("info " + testing::quoted(path));
    EXPECT_EQ(r.exit_code, 1) << b.name;
    EXPECT_NE(r.err.find("kosei-cli: " + path + b.message), std::string::npos)
        << b.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << b.name;
  }
}

}  // namespace
}  // namespace kosei
