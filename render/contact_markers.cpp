#include "render/contact_markers.h"

namespace kosei {

namespace {

// A flat quad [-1, 1]^2 in the XZ plane facing +Y; the shader cuts the ring out of it.
MeshData marker_quad() {
  MeshData quad;
  const glm::vec3 up(0, 1, 0);
  quad.vertices = {{{-1, 0, -1}, up}, {{1, 0, -1}, up}, {{1, 0, 1}, up}, {{-1, 0, 1}, up}};
  quad.indices = {0, 2, 1, 0, 3, 2};
  return quad;
}

}  // namespace

Status ContactMarkerRenderer::init() {
  auto program = embedded_program("contact_marker.vert.glsl", "contact_marker.frag.glsl");
  if (!program) return program.error();
  program_ = std::move(program).value();
  quad_.upload(marker_quad());
  if (std::string error = gl::check_error("ContactMarkerRenderer::init"); !error.empty())
    return Error{"render/contact_markers.cpp", 0, error};
  return Ok{};
}

void ContactMarkerRenderer::draw(std::span<const ContactMarker> markers, const CameraView& view) {
  if (markers.empty()) return;
  instances_.clear();
  for (const ContactMarker& m : markers)
    instances_.push_back({{m.radius, 0, 0}, {0, 1, 0}, {0, 0, m.radius}, m.centre, m.colour});
  program_.use();
  program_.set("u_view_projection", view.projection * view.view);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -4.0f);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  quad_.draw(instances_);
  glDisable(GL_BLEND);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
}

}  // namespace kosei
