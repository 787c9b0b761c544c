// Polylines (motion trails) drawn as camera-facing ribbons of constant world width, with soft
// anti-aliased edges. Core-profile GL has no wide lines, so the ribbons are built on the CPU.
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "render/camera.h"
#include "render/shader.h"

namespace kosei {

// A trail: `points` oldest first. Opacity rises from 0 at the oldest point to colour.a at the
// newest, so the trail fades out behind the moving joint.
struct Polyline {
  std::vector<glm::vec3> points;
  glm::vec4 colour{1.0f};  // sRGB + alpha
  float width = 0.01f;     // display units
};

class LineRenderer {
 public:
  LineRenderer() = default;
  LineRenderer(const LineRenderer&) = delete;
  LineRenderer& operator=(const LineRenderer&) = delete;
  ~LineRenderer();

  // Compiles the shader and creates the buffers; a GL 3.3 context must be current.
  Status init();
  // Draws every polyline with at least two points, alpha-blended, depth-tested, no depth writes.
  void draw(std::span<const Polyline> lines, const CameraView& view);

 private:
  struct Vertex {
    glm::vec3 position;
    glm::vec4 colour;
    float edge;  // -1 on one side of the ribbon, +1 on the other
  };
  void append_ribbon(const Polyline& line, const glm::vec3& eye);

  ShaderProgram program_;
  GLuint vao_ = 0, buffer_ = 0;
  std::vector<Vertex> vertices_;  // scratch, reused every frame
};

}  // namespace kosei
