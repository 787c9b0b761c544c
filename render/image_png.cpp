#include "render/image_png.h"

#include <stb/stb_image_write.h>

#include "core/base/file_io.h"

namespace kosei {

namespace {

// stb calls this with consecutive chunks of the encoded file.
void append_to_string(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<size_t>(size));
}

}  // namespace

Status write_png(const std::string& path, int width, int height,
                 std::span<const std::uint8_t> rgba) {
  if (width <= 0 || height <= 0) return Error{path, 0, "cannot write an empty image"};
  const size_t expected = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
  if (rgba.size() != expected)
    return Error{path, 0,
                 "pixel buffer holds " + std::to_string(rgba.size()) + " bytes, expected " +
                     std::to_string(expected)};
  std::string encoded;
  if (stbi_write_png_to_func(append_to_string, &encoded, width, height, 4, rgba.data(),
                             width * 4) == 0)
    return Error{path, 0, "PNG encoding failed"};
  return write_file_atomic(path, encoded);
}

}  // namespace kosei
