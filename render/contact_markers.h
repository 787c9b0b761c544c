// Ground contact markers: a ring with a faint fill lying on the floor (y = 0) under each planted
// foot, in the actor's colour. Drawn alpha-blended and depth-tested (a foot standing on its
// marker hides it), without depth writes, pulled towards the camera by a polygon offset so the
// ring never z-fights with the floor.
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "render/camera.h"
#include "render/mesh.h"
#include "render/shader.h"

namespace kosei {

// One marker: a horizontal disc of `radius` (display units) centred on `centre` (its y is where
// the disc lies, normally just above the floor).
struct ContactMarker {
  glm::vec3 centre{0.0f};
  float radius = 0.1f;
  glm::vec4 colour{1.0f};  // sRGB + alpha
};

class ContactMarkerRenderer {
 public:
  // Compiles the shader and uploads the quad; a GL 3.3 context must be current.
  Status init();
  // Draws every marker into the bound framebuffer (destination alpha unchanged).
  void draw(std::span<const ContactMarker> markers, const CameraView& view);

 private:
  ShaderProgram program_;
  InstancedMesh quad_;
  std::vector<MeshInstance> instances_;  // scratch, reused every frame
};

}  // namespace kosei
