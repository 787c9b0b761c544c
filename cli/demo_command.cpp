#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/demo/choreography_file.h"
#include "core/demo/demo.h"
#include "core/formats/bvh.h"

namespace kosei::cli {

namespace {

constexpr const char* kUsage =
    "usage: kosei-cli demo -o DIR [--seed N] [--noise-mm X] [--choreography FILE]\n"
    "writes DIR/performer-a.bvh, DIR/performer-b.bvh and DIR/demo-truth.json\n"
    "--choreography: key poses to dance instead of the built-in ones (the format of\n"
    "assets/demo/choreography.json)\n";

// The generator's ground truth (stop frames per body part and key times) as JSON.
nlohmann::ordered_json truth_json(const std::array<DemoPerformer, 2>& pair) {
  nlohmann::ordered_json out;
  for (const DemoPerformer& p : pair) {
    nlohmann::ordered_json j;
    j["file"] = p.name + ".bvh";
    j["frames"] = p.motion.frame_count;
    j["fps"] = p.motion.fps();
    j["key_times_s"] = p.truth.key_times;
    nlohmann::ordered_json stops;
    for (int part = 0; part < kBodyPartCount; ++part)
      stops[body_part_name(static_cast<BodyPart>(part))] = p.truth.stop_frames[part];
    j["stop_frames"] = stops;
    out["performers"].push_back(j);
  }
  return out;
}

}  // namespace

int run_demo(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, {{"-o", "--seed", "--noise-mm", "--choreography"}, {}}, error);
  if (!args) return usage_error(error, kUsage);
  auto dir = args->value("-o");
  if (!dir || !args->positional.empty()) return usage_error("demo needs -o DIR", kUsage);
  DemoOptions options;
  if (auto s = args->value("--seed")) {
    auto v = parse_double(*s);
    if (!v || *v < 0) return usage_error("--seed needs a non-negative integer", kUsage);
    options.seed = static_cast<std::uint64_t>(*v);
  }
  if (auto s = args->value("--noise-mm")) {
    auto v = parse_double(*s);
    if (!v || *v < 0) return usage_error("--noise-mm needs a non-negative number", kUsage);
    options.noise_mm = *v;
  }
  if (auto path = args->value("--choreography")) {
    Result<std::vector<DemoKeyPose>> keys = read_demo_choreography(*path);
    if (!keys) return fail(keys.error().what());
    options.choreography = std::move(keys).value();
  }
  std::error_code ec;
  std::filesystem::create_directories(*dir, ec);
  if (ec) return fail(*dir + ": cannot create directory: " + ec.message());
  const auto pair = generate_demo_pair(options);
  for (const DemoPerformer& p : pair) {
    const std::string path = (std::filesystem::path(*dir) / (p.name + ".bvh")).string();
    Status s = save_bvh(p.motion, path);
    if (!s) return fail(s.error().what());
    std::cerr << "wrote " << path << "\n";
  }
  const std::string truth_path = (std::filesystem::path(*dir) / "demo-truth.json").string();
  Status s = write_file_atomic(truth_path, truth_json(pair).dump(2) + "\n");
  if (!s) return fail(s.error().what());
  std::cerr << "wrote " << truth_path << "\n";
  return 0;
}

}  // namespace kosei::cli
