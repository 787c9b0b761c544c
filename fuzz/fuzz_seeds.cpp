// Writes fuzzing seeds from real captures: every motion file given, cut to its first frames so
// that an execution stays fast, as BVH (into BVH_DIR) and as .glb and .gltf (into GLTF_DIR).
//   fuzz_seeds BVH_DIR GLTF_DIR FILE...
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/formats/bvh.h"
#include "core/formats/gltf_export.h"
#include "core/formats/motion_io.h"

namespace {

constexpr int kSeedFrames = 4;

// The first `frames` frames of `m`.
kosei::Motion head(const kosei::Motion& m, int frames) {
  kosei::Motion out = m;
  out.frame_count = std::min(frames, m.frame_count);
  const size_t j = static_cast<size_t>(m.joint_count());
  out.rotations.resize(static_cast<size_t>(out.frame_count) * j);
  out.root_positions.resize(static_cast<size_t>(out.frame_count));
  if (!out.translations.empty()) out.translations.resize(static_cast<size_t>(out.frame_count) * j);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: fuzz_seeds BVH_DIR GLTF_DIR FILE...\n";
    return 2;
  }
  const std::filesystem::path bvh_dir = argv[1], gltf_dir = argv[2];
  int written = 0;
  for (int i = 3; i < argc; ++i) {
    kosei::Result<kosei::Motion> m = kosei::load_motion(argv[i]);
    if (!m) {
      std::cerr << m.error().what() << "\n";
      return 1;
    }
    const kosei::Motion cut = head(*m, kSeedFrames);
    const std::string stem = std::filesystem::path(argv[i]).stem().string();
    for (const std::filesystem::path& out :
         {bvh_dir / (stem + ".bvh"), gltf_dir / (stem + ".glb"), gltf_dir / (stem + ".gltf")}) {
      if (kosei::Status s = kosei::save_motion(cut, out.string()); !s) {
        std::cerr << s.error().what() << "\n";
        return 1;
      }
      ++written;
    }
  }
  std::cout << "fuzz_seeds: wrote " << written << " seeds\n";
  return 0;
}
