#include "core/demo/choreography.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/demo/choreography_file.h"

namespace kosei {

bool demo_foot_still(const DemoFootKey& a, const DemoFootKey& b) {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.z - b.z) < 1e-9 && std::abs(a.yaw - b.yaw) < 1e-9;
}

std::vector<DemoKeyPose> demo_choreography() {
  Result<std::vector<DemoKeyPose>> keys =
      parse_demo_choreography(demo_choreography_json(), "assets/demo/choreography.json");
  if (!keys) {
    std::fprintf(stderr, "kosei: the embedded demo choreography is broken: %s\n",
                 keys.error().what().c_str());
    std::abort();
  }
  return std::move(keys).value();
}

}  // namespace kosei
