#include "render/mesh.h"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

namespace kosei {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

// Radius along the bone at parameter t in [0, 1]: a quick swell to 1 at t = 0.18, then a taper
// to 0.35 at the child, rounded at both ends by the joint spheres drawn there.
float bone_profile(float t) {
  constexpr float kWidest = 0.18f;
  if (t < kWidest) {
    const float u = t / kWidest;
    return 0.45f + 0.55f * std::sin(u * std::numbers::pi_v<float> * 0.5f);
  }
  const float u = (t - kWidest) / (1.0f - kWidest);
  return 1.0f - 0.65f * u;
}

// Appends the triangles of a grid of `rows` x (`segments`+1) vertices, row-major.
void append_grid_indices(MeshData& mesh, int rows, int segments) {
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r + 1 < rows; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a =
          static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(s);
      const std::uint32_t b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, b, a + 1, b + 1});
    }
  }
}

}  // namespace

MeshData make_bone_mesh(int segments) {
  constexpr int kRows = 24;
  MeshData mesh;
  for (int r = 0; r < kRows; ++r) {
    const float t = static_cast<float>(r) / static_cast<float>(kRows - 1);
    const float dt = 1e-3f;
    const float radius = bone_profile(t);
    const float slope =
        (bone_profile(std::min(1.0f, t + dt)) - bone_profile(std::max(0.0f, t - dt))) /
        (std::min(1.0f, t + dt) - std::max(0.0f, t - dt));
    for (int s = 0; s <= segments; ++s) {
      const float angle = kTwoPi * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 radial(std::cos(angle), 0.0f, -std::sin(angle));
      // The surface (r(t) radial, t) has normal radial - r'(t) * up (normalised).
      const glm::vec3 normal = glm::normalize(radial - slope * glm::vec3(0.0f, 1.0f, 0.0f));
      mesh.vertices.push_back({radial * radius + glm::vec3(0.0f, t, 0.0f), normal});
    }
  }
  append_grid_indices(mesh, kRows, segments);
  return mesh;
}

MeshData make_sphere_mesh(int rings, int segments) {
  MeshData mesh;
  for (int r = 0; r <= rings; ++r) {
    const float polar =
        std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float angle = kTwoPi * static_cast<float>(s) / static_cast<float>(segments);
      // Rows run from the north pole down, so +sin keeps the winding counter-clockwise outside.
      const glm::vec3 p(std::sin(polar) * std::cos(angle), std::cos(polar),
                        std::sin(polar) * std::sin(angle));
      mesh.vertices.push_back({p, p});
    }
  }
  append_grid_indices(mesh, rings + 1, segments);
  return mesh;
}

InstancedMesh::InstancedMesh(InstancedMesh&& other) noexcept {
  *this = std::move(other);
}

InstancedMesh& InstancedMesh::operator=(InstancedMesh&& other) noexcept {
  if (this != &other) {
    release();
    vao_ = std::exchange(other.vao_, 0);
    vertex_buffer_ = std::exchange(other.vertex_buffer_, 0);
    index_buffer_ = std::exchange(other.index_buffer_, 0);
    instance_buffer_ = std::exchange(other.instance_buffer_, 0);
    index_count_ = std::exchange(other.index_count_, 0);
    instance_capacity_ = std::exchange(other.instance_capacity_, 0);
  }
  return *this;
}

InstancedMesh::~InstancedMesh() {
  release();
}

void InstancedMesh::release() {
  if (vao_ == 0) return;
  glDeleteVertexArrays(1, &vao_);
  const GLuint buffers[] = {vertex_buffer_, index_buffer_, instance_buffer_};
  glDeleteBuffers(3, buffers);
  vao_ = vertex_buffer_ = index_buffer_ = instance_buffer_ = 0;
  index_count_ = 0;
  instance_capacity_ = 0;
}

void InstancedMesh::upload(const MeshData& mesh) {
  release();
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertex_buffer_);
  glGenBuffers(1, &index_buffer_);
  glGenBuffers(1, &instance_buffer_);
  glBindVertexArray(vao_);

  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(MeshVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));

  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  index_count_ = static_cast<GLsizei>(mesh.indices.size());

  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  const size_t offsets[] = {offsetof(MeshInstance, axis_x), offsetof(MeshInstance, axis_y),
                            offsetof(MeshInstance, axis_z), offsetof(MeshInstance, origin)};
  for (GLuint i = 0; i < 4; ++i) {
    glEnableVertexAttribArray(2 + i);
    glVertexAttribPointer(2 + i, 3, GL_FLOAT, GL_FALSE, sizeof(MeshInstance),
                          reinterpret_cast<const void*>(offsets[i]));
    glVertexAttribDivisor(2 + i, 1);
  }
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, sizeof(MeshInstance),
                        reinterpret_cast<const void*>(offsetof(MeshInstance, colour)));
  glVertexAttribDivisor(6, 1);
  glBindVertexArray(0);
}

void InstancedMesh::draw(std::span<const MeshInstance> instances) {
  if (vao_ == 0 || instances.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  const auto bytes = static_cast<GLsizeiptr>(instances.size_bytes());
  if (instances.size() > instance_capacity_) {
    glBufferData(GL_ARRAY_BUFFER, bytes, instances.data(), GL_STREAM_DRAW);
    instance_capacity_ = instances.size();
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, instances.data());
  }
  glDrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr,
                          static_cast<GLsizei>(instances.size()));
  glBindVertexArray(0);
}

}  // namespace kosei
