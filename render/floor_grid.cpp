#include "render/floor_grid.h"

namespace kosei {

FloorGrid::~FloorGrid() {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

Status FloorGrid::init() {
  auto program = embedded_program("floor.vert.glsl", "floor.frag.glsl");
  if (!program) return program.error();
  program_ = std::move(program).value();
  if (vao_ == 0) glGenVertexArrays(1, &vao_);
  if (std::string error = gl::check_error("FloorGrid::init"); !error.empty())
    return Error{"render/floor_grid.cpp", 0, error};
  return Ok{};
}

void FloorGrid::draw(const CameraView& view, const FloorStyle& style) {
  program_.use();
  program_.set("u_view_projection", view.projection * view.view);
  program_.set("u_eye", view.eye);
  program_.set("u_centre", style.centre);
  program_.set("u_fade_radius", style.fade_radius);
  program_.set("u_cell", style.cell);
  program_.set("u_subdivisions", static_cast<float>(style.subdivisions));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
}

}  // namespace kosei
