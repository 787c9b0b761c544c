#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/formats/motion_io.h"

namespace kosei::cli {

namespace {
constexpr const char* kUsage = "usage: kosei-cli convert IN OUT   (formats: .bvh, .gltf, .glb)\n";
}

int run_convert(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, {}, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.size() != 2) return usage_error("convert needs IN and OUT", kUsage);
  const std::string& in = args->positional[0];
  const std::string& out = args->positional[1];
  Result<Motion> motion = load_motion(in);
  if (!motion) return fail(motion.error().what());
  Status saved = save_motion(*motion, out, {in});
  if (!saved) return fail(saved.error().what());
  std::cerr << "wrote " << out << " (" << motion->frame_count << " frames)\n";
  return 0;
}

}  // namespace kosei::cli
