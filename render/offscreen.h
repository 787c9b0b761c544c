// An offscreen render target: a framebuffer with colour and depth, multisampled when the driver
// allows it, resolved and read back as RGBA8 pixels, top row first (the order image files use).
#pragma once

#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "render/gl.h"

namespace kosei {

// Reads the colour of `framebuffer` (0 = the window's back buffer) as width * height * 4 bytes,
// top row first, alpha forced to 255. Leaves framebuffer 0 bound. The framebuffer must not be a
// multisampled framebuffer object (resolve those first).
std::vector<std::uint8_t> read_pixels_rgba(GLuint framebuffer, int width, int height);

class Offscreen {
 public:
  Offscreen() = default;
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;
  ~Offscreen();

  // Creates the target (replacing any previous one). `samples` is the requested MSAA count and is
  // clamped to GL_MAX_SAMPLES (1 or less means no multisampling). Errors name the incomplete
  // framebuffer status or the GL error.
  Status create(int width, int height, int samples);
  // Binds the (multisampled) framebuffer for drawing and sets the viewport to its size.
  void bind() const;
  // Resolves the samples and returns width * height * 4 bytes, top row first, alpha forced to 255.
  // Leaves framebuffer 0 bound.
  std::vector<std::uint8_t> read_rgba();

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint draw_fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;  // the target drawn into
  GLuint resolve_fbo_ = 0, resolve_rb_ = 0;             // single-sample copy (MSAA only)
};

}  // namespace kosei
