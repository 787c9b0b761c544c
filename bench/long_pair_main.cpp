// long_pair OUT_DIR [FRAMES]: writes the long salsa pair of the scale benchmark
// (bench/long_performance.h, 72,000 frames by default) as OUT_DIR/long_60_10.bvh and
// OUT_DIR/long_61_10.bvh (creating OUT_DIR), for `kosei-cli analyse ... --mirror 1 --timings`.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "bench/long_performance.h"
#include "core/formats/bvh.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: long_pair OUT_DIR [FRAMES]\n";
    return 2;
  }
  const int frames = argc == 3 ? std::atoi(argv[2]) : 72000;
  if (frames < 2) {
    std::cerr << "long_pair: FRAMES must be at least 2\n";
    return 2;
  }
  auto pair = kosei::bench::long_salsa_pair(frames);
  if (!pair) {
    std::cerr << "long_pair: " << pair.error().what() << "\n";
    return 1;
  }
  std::error_code ignored;
  std::filesystem::create_directories(argv[1], ignored);  // save_bvh reports a real failure
  const char* names[] = {"long_60_10.bvh", "long_61_10.bvh"};
  for (int k = 0; k < 2; ++k) {
    const std::string path = (std::filesystem::path(argv[1]) / names[k]).string();
    if (kosei::Status s = kosei::save_bvh((*pair)[k].motion, path); !s) {
      std::cerr << "long_pair: " << s.error().what() << "\n";
      return 1;
    }
    std::cout << "wrote " << path << " (" << frames << " frames)\n";
  }
  return 0;
}
