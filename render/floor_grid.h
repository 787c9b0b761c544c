// The floor: the plane y = 0 with a subtle checker, anti-aliased grid lines (fine every 0.25 m,
// bold every metre), faint X/Z axis lines, fading out with distance into the background.
#pragma once

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "render/camera.h"
#include "render/shader.h"

namespace kosei {

struct FloorStyle {
  glm::vec3 centre{0.0f};     // the floor is brightest here and fades with distance from it
  float fade_radius = 12.0f;  // fully faded at this distance (display units)
  float cell = 1.0f;          // checker and major line spacing
  int subdivisions = 4;       // minor lines per cell
};

class FloorGrid {
 public:
  FloorGrid() = default;
  FloorGrid(const FloorGrid&) = delete;
  FloorGrid& operator=(const FloorGrid&) = delete;
  ~FloorGrid();

  // Compiles the shader; a GL 3.3 context must be current.
  Status init();
  // Draws the floor with depth writes, blending over what is in the colour buffer while keeping
  // its alpha channel (used by the contact shadows).
  void draw(const CameraView& view, const FloorStyle& style);

 private:
  ShaderProgram program_;
  GLuint vao_ = 0;  // empty: the quad comes from gl_VertexID
};

}  // namespace kosei
