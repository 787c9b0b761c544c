#include "tests/support/test_data.h"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>

#include "core/formats/bvh.h"

namespace kosei::testing {

std::string shared_data(const std::string& relative) {
  return (std::filesystem::path(KOSEI_SHARED_DATA_DIR) / relative).lexically_normal().string();
}

std::vector<std::string> shared_bvh_files() {
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path root(KOSEI_SHARED_DATA_DIR);
  if (!std::filesystem::exists(root, ec)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root, ec))
    if (e.is_regular_file() && e.path().extension() == ".bvh")
      out.push_back(e.path().lexically_normal().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

std::filesystem::path temp_dir(const std::string& tag) {
  std::random_device rd;
  auto dir =
      std::filesystem::temp_directory_path() / ("kosei-test-" + tag + "-" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir;
}

const std::vector<Channel> kRotationChannels = {Channel::Zrotation, Channel::Xrotation,
                                                Channel::Yrotation};
const std::vector<Channel> kAllChannels = {Channel::Xposition, Channel::Yposition,
                                           Channel::Zposition, Channel::Zrotation,
                                           Channel::Xrotation, Channel::Yrotation};

const std::array<DemoPerformer, 2>& cached_demo_pair() {
  static const std::array<DemoPerformer, 2> pair = generate_demo_pair();
  return pair;
}

double vertical_extent(const Motion& m) {
  double h = 0.0;
  for (int f = 0; f < m.frame_count; ++f) {
    const auto p = world_positions(m, f);
    double lo = p[0].y(), hi = p[0].y();
    for (const Vec3& v : p) lo = std::min(lo, v.y()), hi = std::max(hi, v.y());
    h = std::max(h, hi - lo);
  }
  return h;
}

Result<Analysis> analyse_salsa_pair() {
  AnalysisOptions o;
  o.mirrored = {1};
  return analyse(
      {{shared_data("cmu-salsa/60_10_scaled.bvh"), load_shared_bvh("cmu-salsa/60_10_scaled.bvh")},
       {shared_data("cmu-salsa/61_10_scaled.bvh"), load_shared_bvh("cmu-salsa/61_10_scaled.bvh")}},
      o);
}

double max_displacement(const Motion& a, const Motion& b) {
  double d = 0.0;
  for (int f = 0; f < std::min(a.frame_count, b.frame_count); ++f) {
    const std::vector<Vec3> pa = world_positions(a, f), pb = world_positions(b, f);
    for (size_t j = 0; j < pa.size(); ++j) d = std::max(d, (pa[j] - pb[j]).norm());
  }
  return d;
}

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = 0;
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    for (size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return out;
}

std::vector<double> bump_curve(const std::vector<Bump>& bumps, int length) {
  std::vector<double> x(length, 0.0);
  for (const Bump& b : bumps)
    for (int t = 0; t < length; ++t)
      x[t] += b.amplitude * std::exp(-0.5 * std::pow((t - b.centre) / b.sigma, 2));
  return x;
}

CliRun run_cli(const std::string& args) {
  const auto dir = temp_dir("cli-run");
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

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

Motion load_shared_bvh(const std::string& relative) {
  Result<Motion> m = load_bvh(shared_data(relative));
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().what());
  return m.ok() ? std::move(*m) : Motion{};
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::vector<std::string> small_bvh_lines() {
  return {
      "HIERARCHY",                                                                 // 1
      "ROOT Hips",                                                                 // 2
      "{",                                                                         // 3
      "\tOFFSET 0 0 0",                                                            // 4
      "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",  // 5
      "\tJOINT Chest",                                                             // 6
      "\t{",                                                                       // 7
      "\t\tOFFSET 0 10 0",                                                         // 8
      "\t\tCHANNELS 3 Zrotation Yrotation Xrotation",                              // 9
      "\t\tEnd Site",                                                              // 10
      "\t\t{",                                                                     // 11
      "\t\t\tOFFSET 0 5 0",                                                        // 12
      "\t\t}",                                                                     // 13
      "\t}",                                                                       // 14
      "}",                                                                         // 15
      "MOTION",                                                                    // 16
      "Frames: 2",                                                                 // 17
      "Frame Time: 0.0333333",                                                     // 18
      "1 2 3 10 20 30 5 6 7",                                                      // 19
      "-1 -2 -3 -10 -20 -30 -5 -6 -7",                                             // 20
  };
}

std::string join_lines(const std::vector<std::string>& lines, const std::string& eol) {
  std::string out;
  for (const auto& l : lines) out += l + eol;
  return out;
}

std::string small_bvh_with_line(int line, const std::string& text) {
  auto l = small_bvh_lines();
  l[line - 1] = text;
  return join_lines(l);
}

}  // namespace kosei::testing
