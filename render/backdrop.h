// The background behind the scene: a vertical gradient with a soft vignette, drawn as one
// full-screen triangle without depth. It also clears destination alpha to 0, which the contact
// shadows of the skeleton renderer rely on.
#pragma once

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "render/shader.h"

namespace kosei {

struct BackdropStyle {
  glm::vec3 top{0.155f, 0.165f, 0.195f};     // sRGB
  glm::vec3 bottom{0.060f, 0.064f, 0.075f};  // sRGB
};

class Backdrop {
 public:
  Backdrop() = default;
  Backdrop(const Backdrop&) = delete;
  Backdrop& operator=(const Backdrop&) = delete;
  ~Backdrop();

  // Compiles the shader; a GL 3.3 context must be current.
  Status init();
  // Fills the bound framebuffer's colour (alpha = 0) and clears its depth.
  void draw(const BackdropStyle& style);

 private:
  ShaderProgram program_;
  GLuint vao_ = 0;
};

}  // namespace kosei
