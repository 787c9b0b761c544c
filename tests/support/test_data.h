// Access to the real motion capture in ../shared/data for tests (the product never reads it), and
// the small fixtures several tests share. A missing file is a skip on a developer machine and a
// failure in CI (CI=true).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/base/result.h"
#include "core/demo/demo.h"
#include "core/model/motion.h"

namespace kosei::testing {

// Absolute path of `relative` inside the shared data folder.
std::string shared_data(const std::string& relative);
// Every *.bvh file below the shared data folder, sorted by path.
std::vector<std::string> shared_bvh_files();
// True when CI=true in the environment.
bool in_ci();
// A fresh empty temporary directory for one test (removed by the OS eventually, not by us).
std::filesystem::path temp_dir(const std::string& tag);

// The BVH file shared_data(relative), loaded with load_bvh(); a failed load is a test failure
// (with the loader's message) and gives an empty Motion.
Motion load_shared_bvh(const std::string& relative);

// Writes `text` to `path` byte for byte, replacing the file.
void write_text_file(const std::filesystem::path& path, const std::string& text);

// The bytes of the file at `path` (empty when it cannot be read).
std::string file_bytes(const std::filesystem::path& path);

// A small valid BVH file, one entry per line, for tests that change single lines of it (line
// numbers are 1-based, as in messages): Hips (6 channels) with one child Chest (3 rotations,
// an End Site), two frames at 30 Hz.
std::vector<std::string> small_bvh_lines();
// `lines` joined, each one followed by `eol`.
std::string join_lines(const std::vector<std::string>& lines, const std::string& eol = "\n");
// small_bvh_lines() with line `line` (1-based) replaced by `text`, joined with "\n".
std::string small_bvh_with_line(int line, const std::string& text);

// BVH channel layouts used by hand-built test skeletons: three rotations (CMU order) and
// six channels (positions, then rotations).
extern const std::vector<Channel> kRotationChannels;
extern const std::vector<Channel> kAllChannels;

// The default demo pair, generated once per test process.
const std::array<DemoPerformer, 2>& cached_demo_pair();

// The largest vertical extent of the joints over all frames (a simple height for tolerances).
double vertical_extent(const Motion& motion);

// The salsa pair (cmu-salsa/60_10_scaled.bvh, the lead, and 61_10_scaled.bvh, the follow) analysed
// with the follower mirrored, each performer named by its shared_data() path.
Result<Analysis> analyse_salsa_pair();

// The largest distance between the world positions of the same joint on the frames both motions
// have.
double max_displacement(const Motion& a, const Motion& b);

// `bytes` in base64 (with '=' padding), for the data URIs of hand-made glTF documents.
std::string base64(const std::string& bytes);

// One Gaussian bump of a test curve: amplitude * exp(-(t - centre)^2 / (2 sigma^2)).
struct Bump {
  double centre, sigma, amplitude;
};
// The sum of `bumps` sampled at t = 0 .. length - 1.
std::vector<double> bump_curve(const std::vector<Bump>& bumps, int length);

// The result of running kosei-cli.
struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs kosei-cli (the build's KOSEI_CLI_PATH) with `args`, already shell-quoted where needed.
CliRun run_cli(const std::string& args);
// `s` in single quotes, for a shell command line (paths here contain no quotes).
std::string quoted(const std::string& s);
inline std::string quoted(const std::filesystem::path& p) {
  return quoted(p.string());
}

}  // namespace kosei::testing

// Skips (developer machine) or fails (CI) the current test when `path` does not exist.
#define KOSEI_REQUIRE_FILE(path)                                                    \
  do {                                                                              \
    if (!std::filesystem::exists(path)) {                                           \
      if (::kosei::testing::in_ci()) FAIL() << "missing test data file " << (path); \
      GTEST_SKIP() << "missing test data file " << (path);                          \
    }                                                                               \
  } while (0)
