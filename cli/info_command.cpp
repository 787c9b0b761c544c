#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/formats/motion_io.h"
#include "core/model/body_map.h"
#include "core/session/motion_summary.h"

namespace kosei::cli {

namespace {
constexpr const char* kUsage = "usage: kosei-cli info FILE [--body-map OVERRIDE.json]\n";
}

int run_info(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, {{"--body-map"}, {}}, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.size() != 1) return usage_error("info needs exactly one FILE", kUsage);
  const std::string& path = args->positional[0];
  Result<Motion> motion = load_motion(path);
  if (!motion) return fail(motion.error().what());
  BodyMap map;
  if (auto override_path = args->value("--body-map")) {
    Result<BodyMap> m = find_body_map(motion->skeleton, *override_path);
    if (!m) return fail(m.error().what());
    map = std::move(m.value());
  } else {
    map = find_body_map(motion->skeleton);
  }
  std::cout << motion_summary(*motion, map, path).dump(2) << "\n";
  return 0;
}

}  // namespace kosei::cli
