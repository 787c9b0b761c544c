#include "render/backdrop.h"

namespace kosei {

Backdrop::~Backdrop() {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

Status Backdrop::init() {
  auto program = embedded_program("backdrop.vert.glsl", "backdrop.frag.glsl");
  if (!program) return program.error();
  program_ = std::move(program).value();
  if (vao_ == 0) glGenVertexArrays(1, &vao_);
  if (std::string error = gl::check_error("Backdrop::init"); !error.empty())
    return Error{"render/backdrop.cpp", 0, error};
  return Ok{};
}

void Backdrop::draw(const BackdropStyle& style) {
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.use();
  program_.set("u_top", style.top);
  program_.set("u_bottom", style.bottom);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace kosei
