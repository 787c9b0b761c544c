// A simple skinned body for a skeleton, so that any viewer of an exported file shows a figure: one
// tapered box per bone (from a joint to each child, or to its End Site) and a small cube on leaf
// joints without an End Site. Every vertex is rigidly bound to one joint. Built in the bind pose,
// where every joint rotation is identity, so the geometry follows the joint positions only.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/base/math.h"

namespace kosei {

// Triangle mesh with flat-shaded faces (each face has its own four vertices).
struct BodyMesh {
  std::vector<Vec3> positions;         // bind-pose world positions
  std::vector<Vec3> normals;           // unit outward face normals, one per vertex
  std::vector<int> joints;             // the joint each vertex is bound to (weight 1)
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside

  int vertex_count() const { return static_cast<int>(positions.size()); }
};

// What the mesh is built from, all per joint (same length as `parents`, depth-first order).
struct BodyMeshInput {
  std::vector<int> parents;               // parents[0] == -1, parents[j] < j
  std::vector<Vec3> positions;            // world position of every joint in the bind pose
  std::vector<std::optional<Vec3>> tips;  // world position of the joint's End Site, if any
  // When false, no bone is drawn from the joint's parent to the joint (its translation is
  // animated, so a box rigidly bound to the parent would not reach it). Empty means all true.
  std::vector<bool> bone_from_parent;
};

// Builds the body. Bones shorter than 1e-9 of the figure's size are skipped; box thickness scales
// with the bone length, bounded relative to the size of the bind pose. Returns an empty mesh for
// an empty input. Precondition: the vectors of `input` have matching sizes (bone_from_parent may
// be empty) and parents are depth-first.
BodyMesh make_body_mesh(const BodyMeshInput& input);

}  // namespace kosei
