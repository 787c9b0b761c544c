// libFuzzer target: any bytes given to the BVH reader give a motion or an error, never a crash,
// a sanitizer report, a hang or unbounded memory. A motion it accepts must be valid.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/formats/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kosei::Result<kosei::Motion> motion = kosei::parse_bvh(text, "fuzz.bvh");
  if (motion && !kosei::validate_motion(*motion).ok()) std::abort();  // accepted but invalid
  return 0;
}
