#include "tests/support/test_data.h"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>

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

}  // namespace kosei::testing
