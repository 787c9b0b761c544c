// A headless OpenGL 3.3 core context through EGL on Mesa's surfaceless platform: no window, no X
// server, no surface (draw into framebuffer objects). Used by `kosei --headless`.
#pragma once

#include "core/base/result.h"

namespace kosei {

class EglContext {
 public:
  EglContext() = default;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  ~EglContext();

  // Creates the context and makes it current on this thread. Errors say which step failed and
  // the EGL error, e.g. "EGL: EGL_MESA_platform_surfaceless is not available".
  Status create();

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace kosei
