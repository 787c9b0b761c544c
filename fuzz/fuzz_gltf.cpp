// libFuzzer target: any bytes given to the glTF/GLB reader give a motion or an error, never a
// crash, a sanitizer report or a hang. External buffers are looked up in a folder that does not
// exist, so only embedded data (GLB chunks, data: URIs) is read. A motion it accepts must be valid.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/formats/gltf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  kosei::Result<kosei::Motion> motion =
      kosei::parse_gltf(bytes, "fuzz.glb", "/nonexistent-kosei-fuzz-dir");
  if (motion && !kosei::validate_motion(*motion).ok()) std::abort();  // accepted but invalid
  return 0;
}
