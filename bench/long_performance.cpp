#include "bench/long_performance.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/formats/bvh.h"
#include "core/model/timebase.h"

namespace kosei::bench {

std::string shared_data(const std::string& relative) {
  return (std::filesystem::path(KOSEI_SHARED_DATA_DIR) / relative).lexically_normal().string();
}

namespace {

// Appends `part` to `out` (same skeleton), its root shifted horizontally by `shift`.
void append(Motion& out, const Motion& part, const Vec3& shift) {
  for (const Vec3& p : part.root_positions) out.root_positions.push_back(p + shift);
  out.rotations.insert(out.rotations.end(), part.rotations.begin(), part.rotations.end());
  out.translations.insert(out.translations.end(), part.translations.begin(),
                          part.translations.end());
  out.frame_count += part.frame_count;
}

void cut(Motion& m, int frames) {
  const size_t joints = static_cast<size_t>(m.joint_count());
  m.frame_count = frames;
  m.root_positions.resize(static_cast<size_t>(frames));
  m.rotations.resize(static_cast<size_t>(frames) * joints);
  if (!m.translations.empty()) m.translations.resize(static_cast<size_t>(frames) * joints);
}

}  // namespace

Motion long_performance(const Motion& take, int frames, double phase) {
  Motion out;
  out.skeleton = take.skeleton;
  out.frame_time = take.frame_time;
  for (int r = 0; out.frame_count < frames; ++r) {
    Motion slowed = take;
    slowed.frame_time = take.frame_time * (1.0 + 0.03 * std::sin(0.9 * r + phase));
    Motion part = resample(slowed, take.fps());
    part.frame_time = take.frame_time;
    Vec3 shift = Vec3::Zero();
    if (out.frame_count > 0) {
      shift = out.root_positions.back() - part.root_positions.front();
      shift.y() = 0.0;
    }
    append(out, part, shift);
  }
  cut(out, frames);
  return out;
}

Motion tempo_scaled(const Motion& take, int frames) {
  Motion slowed = take;
  // The duration (frames - 1) frame times; the tiny excess keeps the last frame from rounding
  // away, and resample() cuts at the last frame at or before the duration.
  slowed.frame_time = take.frame_time * (frames - 1) / (take.frame_count - 1) * (1.0 + 1e-12);
  Motion out = resample(slowed, take.fps());
  out.frame_time = take.frame_time;
  return out;
}

Result<std::vector<NamedMotion>> slow_salsa_pair(int frames) {
  std::vector<NamedMotion> out;
  for (const char* file : {"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"}) {
    auto take = load_bvh(shared_data(file));
    if (!take) return take.error();
    out.push_back({shared_data(file), tempo_scaled(*take, frames)});
  }
  return out;
}

Result<std::vector<NamedMotion>> long_salsa_pair(int frames) {
  std::vector<NamedMotion> out;
  const char* files[] = {"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"};
  const double phases[] = {0.0, 2.0};
  for (int k = 0; k < 2; ++k) {
    auto take = load_bvh(shared_data(files[k]));
    if (!take) return take.error();
    out.push_back({shared_data(files[k]), long_performance(*take, frames, phases[k])});
  }
  return out;
}

double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      double kib = 0.0;
      in >> kib;
      return kib / 1024.0;
    }
  return 0.0;
}

bool reset_peak_rss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

}  // namespace kosei::bench
