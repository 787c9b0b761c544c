// Triangle meshes on the GPU, drawn many times per call with per-instance transforms and colours.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/gl.h"

namespace kosei {

struct MeshVertex {
  glm::vec3 position;
  glm::vec3 normal;  // unit length
};

// Indexed triangle list (counter-clockwise front faces).
struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
};

// A bone as a surface of revolution around +Y from y = 0 (parent joint) to y = 1 (child joint),
// radius at most 1: it swells quickly to its widest point near the parent and tapers towards the
// child, like the classic octahedral bone but smooth. `segments` >= 3 around the axis.
MeshData make_bone_mesh(int segments);

// The unit sphere with `rings` >= 2 latitude bands and `segments` >= 3 longitude bands.
MeshData make_sphere_mesh(int rings, int segments);

// Placement of one instance: model matrix columns. The axes must be mutually orthogonal (they may
// have different lengths), which lets the vertex shader transform normals without an inverse.
struct MeshInstance {
  glm::vec3 axis_x;
  glm::vec3 axis_y;
  glm::vec3 axis_z;
  glm::vec3 origin;
  glm::vec4 colour;  // linear RGB + alpha
};

// A mesh uploaded once, drawn with a fresh instance list each frame. Vertex attribute locations:
// 0 position, 1 normal, 2..5 instance axis_x/axis_y/axis_z/origin, 6 instance colour.
// Move-only; GL objects are deleted in the destructor (needs the creating context current).
class InstancedMesh {
 public:
  InstancedMesh() = default;
  InstancedMesh(InstancedMesh&& other) noexcept;
  InstancedMesh& operator=(InstancedMesh&& other) noexcept;
  InstancedMesh(const InstancedMesh&) = delete;
  InstancedMesh& operator=(const InstancedMesh&) = delete;
  ~InstancedMesh();

  // Uploads `mesh` (replacing any previous one).
  void upload(const MeshData& mesh);
  // Draws the mesh once per instance with the program currently in use. No-op when empty.
  void draw(std::span<const MeshInstance> instances);

 private:
  void release();
  GLuint vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0, instance_buffer_ = 0;
  GLsizei index_count_ = 0;
  size_t instance_capacity_ = 0;
};

}  // namespace kosei
