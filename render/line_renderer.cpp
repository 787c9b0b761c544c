#include "render/line_renderer.h"

#include <cstddef>

namespace kosei {

LineRenderer::~LineRenderer() {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (buffer_ != 0) glDeleteBuffers(1, &buffer_);
}

Status LineRenderer::init() {
  auto program = embedded_program("line.vert.glsl", "line.frag.glsl");
  if (!program) return program.error();
  program_ = std::move(program).value();
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, colour)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, edge)));
  glBindVertexArray(0);
  if (std::string error = gl::check_error("LineRenderer::init"); !error.empty())
    return Error{"render/line_renderer.cpp", 0, error};
  return Ok{};
}

void LineRenderer::append_ribbon(const Polyline& line, const glm::vec3& eye) {
  const size_t n = line.points.size();
  if (n < 2) return;
  const auto side_at = [&](size_t i) {
    const glm::vec3& p = line.points[i];
    const glm::vec3 tangent = line.points[i + 1 < n ? i + 1 : i] - line.points[i > 0 ? i - 1 : i];
    const glm::vec3 side = glm::cross(tangent, eye - p);
    const float length = glm::length(side);
    return length > 1e-9f ? side * (0.5f * line.width / length) : glm::vec3(0.0f);
  };
  glm::vec3 prev_side = side_at(0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const glm::vec3 next_side = side_at(i + 1);
    const float a0 = line.colour.a * static_cast<float>(i) / static_cast<float>(n - 1);
    const float a1 = line.colour.a * static_cast<float>(i + 1) / static_cast<float>(n - 1);
    const glm::vec4 c0(glm::vec3(line.colour), a0), c1(glm::vec3(line.colour), a1);
    const glm::vec3& p0 = line.points[i];
    const glm::vec3& p1 = line.points[i + 1];
    const Vertex quad[6] = {{p0 - prev_side, c0, -1}, {p0 + prev_side, c0, 1},
                            {p1 + next_side, c1, 1},  {p0 - prev_side, c0, -1},
                            {p1 + next_side, c1, 1},  {p1 - next_side, c1, -1}};
    vertices_.insert(vertices_.end(), std::begin(quad), std::end(quad));
    prev_side = next_side;
  }
}

void LineRenderer::draw(std::span<const Polyline> lines, const CameraView& view) {
  vertices_.clear();
  for (const Polyline& line : lines) append_ribbon(line, view.eye);
  if (vertices_.empty()) return;
  program_.use();
  program_.set("u_view_projection", view.projection * view.view);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)),
               vertices_.data(), GL_STREAM_DRAW);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
}

}  // namespace kosei
