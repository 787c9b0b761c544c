#include "render/offscreen.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace kosei {

namespace {

std::string framebuffer_status_name(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_UNDEFINED:
      return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED:
      return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
      return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default:
      return "framebuffer status " + std::to_string(status);
  }
}

// A framebuffer with one colour and (optionally) one depth renderbuffer of `samples` samples.
Status make_framebuffer(int w, int h, int samples, bool with_depth, GLuint& fbo, GLuint& colour,
                        GLuint& depth) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (with_depth) {
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (std::string error = gl::check_error("Offscreen::create"); !error.empty())
    return Error{"", 0, error};
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return Error{"", 0, "offscreen framebuffer incomplete: " + framebuffer_status_name(status)};
  return Ok{};
}

}  // namespace

std::vector<std::uint8_t> read_pixels_rgba(GLuint framebuffer, int width, int height) {
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<std::uint8_t> bottom_up(row * static_cast<size_t>(height));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  if (framebuffer == 0) glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<std::uint8_t> pixels(bottom_up.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(pixels.data() + static_cast<size_t>(y) * row,
                bottom_up.data() + static_cast<size_t>(height - 1 - y) * row, row);
  for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
  return pixels;
}

Offscreen::~Offscreen() {
  release();
}

void Offscreen::release() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[] = {colour_rb_, depth_rb_, resolve_rb_};
  if (draw_fbo_ != 0 || resolve_fbo_ != 0) glDeleteFramebuffers(2, fbos);
  if (colour_rb_ != 0 || depth_rb_ != 0 || resolve_rb_ != 0) glDeleteRenderbuffers(3, rbs);
  draw_fbo_ = colour_rb_ = depth_rb_ = resolve_fbo_ = resolve_rb_ = 0;
  width_ = height_ = samples_ = 0;
}

Status Offscreen::create(int width, int height, int samples) {
  release();
  if (width <= 0 || height <= 0)
    return Error{"", 0,
                 "offscreen size must be positive, got " + std::to_string(width) + "x" +
                     std::to_string(height)};
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 0, static_cast<int>(max_samples));
  if (samples_ == 1) samples_ = 0;
  width_ = width;
  height_ = height;
  if (Status s = make_framebuffer(width, height, samples_, true, draw_fbo_, colour_rb_, depth_rb_);
      !s)
    return s;
  if (samples_ > 0) {
    GLuint unused_depth = 0;
    if (Status s =
            make_framebuffer(width, height, 0, false, resolve_fbo_, resolve_rb_, unused_depth);
        !s)
      return s;
  }
  return Ok{};
}

void Offscreen::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> Offscreen::read_rgba() {
  GLuint source = draw_fbo_;
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    source = resolve_fbo_;
  }
  return read_pixels_rgba(source, width_, height_);
}

}  // namespace kosei
