// PNG output for screenshots (stb_image_write from Debian's libstb).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/base/result.h"

namespace kosei {

// Encodes `rgba` (width * height * 4 bytes, top row first) as PNG and writes it to `path`
// atomically (temporary file + rename). Errors: size mismatch, encoder failure, file errors.
Status write_png(const std::string& path, int width, int height,
                 std::span<const std::uint8_t> rgba);

}  // namespace kosei
