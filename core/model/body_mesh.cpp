#include "core/model/body_mesh.h"

#include <algorithm>
#include <array>
#include <limits>

namespace kosei {
namespace {

// Box thickness relative to the bone length, and its bounds relative to the figure's size.
constexpr double kWidthPerLength = 0.16;
constexpr double kMinWidth = 0.003;
constexpr double kMaxWidth = 0.04;
constexpr double kTaper = 0.65;         // child-end half-width / parent-end half-width
constexpr double kCubePerLength = 0.3;  // leaf cube half-size / incoming bone length
constexpr double kRootCube = 0.02;      // leaf cube half-size of a lone root, relative to size

// Largest side of the bounding box of the joints and tips; 1 when they all coincide.
double figure_size(const BodyMeshInput& in) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  auto add = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Vec3& p : in.positions) add(p);
  for (const auto& t : in.tips)
    if (t) add(*t);
  const double size = (hi - lo).maxCoeff();
  return size > 1e-12 ? size : 1.0;
}

// Appends the planar quad p0..p3 (in order around its border) with an outward normal: the side
// facing away from `inside`.
void add_quad(BodyMesh& mesh, std::array<Vec3, 4> p, const Vec3& inside, int joint) {
  Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]) + (p[2] - p[0]).cross(p[3] - p[0]);
  if (n.norm() < 1e-300) return;
  n.normalize();
  const Vec3 centre = (p[0] + p[1] + p[2] + p[3]) / 4.0;
  if (n.dot(centre - inside) < 0.0) {
    std::swap(p[1], p[3]);
    n = -n;
  }
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (const Vec3& v : p) {
    mesh.positions.push_back(v);
    mesh.normals.push_back(n);
    mesh.joints.push_back(joint);
  }
  for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + k);
}

// A unit vector perpendicular to the unit vector `d`.
Vec3 perpendicular(const Vec3& d) {
  Eigen::Index axis = 0;
  d.cwiseAbs().minCoeff(&axis);
  return d.cross(Vec3::Unit(axis)).normalized();
}

// Appends a box with square cross-section from `a` (half-width wa) to `b` (half-width wb).
void add_box(BodyMesh& mesh, const Vec3& a, const Vec3& b, double wa, double wb, int joint) {
  const Vec3 d = (b - a).normalized();
  const Vec3 u = perpendicular(d);
  const Vec3 v = d.cross(u);
  constexpr std::array<std::array<double, 2>, 4> kSigns{{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}};
  std::array<Vec3, 4> ca, cb;
  for (int k = 0; k < 4; ++k) {
    const Vec3 side = kSigns[k][0] * u + kSigns[k][1] * v;
    ca[k] = a + wa * side;
    cb[k] = b + wb * side;
  }
  const Vec3 centre = (a + b) / 2.0;
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    add_quad(mesh, {ca[k], ca[n], cb[n], cb[k]}, centre, joint);
  }
  add_quad(mesh, ca, centre, joint);
  add_quad(mesh, cb, centre, joint);
}

// The bone from `a` to `b` bound to `joint`; skipped when it is too short to see.
void add_bone(BodyMesh& mesh, const Vec3& a, const Vec3& b, double size, int joint) {
  const double length = (b - a).norm();
  if (length < 1e-9 * size) return;
  const double w = std::clamp(kWidthPerLength * length, kMinWidth * size, kMaxWidth * size);
  add_box(mesh, a, b, w, kTaper * w, joint);
}

}  // namespace

BodyMesh make_body_mesh(const BodyMeshInput& in) {
  BodyMesh mesh;
  const int count = static_cast<int>(in.parents.size());
  if (count == 0) return mesh;
  const double size = figure_size(in);
  std::vector<int> children(count, 0);
  for (int j = 1; j < count; ++j) {
    ++children[in.parents[j]];
    if (in.bone_from_parent.empty() || in.bone_from_parent[j])
      add_bone(mesh, in.positions[in.parents[j]], in.positions[j], size, in.parents[j]);
  }
  for (int j = 0; j < count; ++j) {
    if (in.tips[j]) {
      add_bone(mesh, in.positions[j], *in.tips[j], size, j);
    } else if (children[j] == 0) {
      const double incoming = j > 0 ? (in.positions[j] - in.positions[in.parents[j]]).norm() : 0.0;
      const double h =
          j > 0 ? std::clamp(kCubePerLength * incoming, kMinWidth * size, kMaxWidth * size)
                : kRootCube * size;
      const Vec3 up = h * Vec3::UnitY();
      add_box(mesh, in.positions[j] - up, in.positions[j] + up, h, h, j);
    }
  }
  return mesh;
}

}  // namespace kosei
