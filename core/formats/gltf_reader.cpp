// The reader of a parsed glTF model: accessors decoded (strides, normalised and sparse values),
// node transforms, the node hierarchy and the animation channels, every index and range checked.
#include "core/formats/gltf_reader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace kosei::gltf_detail {
namespace {

// Decodes one component the way the glTF specification maps it to a real number.
double read_component(const unsigned char* p, int type, bool normalized) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return get(0.0f);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = get(std::int8_t{0});
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = get(std::uint8_t{0});
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = get(std::int16_t{0});
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = get(std::uint16_t{0});
      return normalized ? v / 65535.0 : v;
    }
    default:
      return get(std::uint32_t{0});
  }
}

bool supported_component(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return true;
    default:
      return false;
  }
}

}  // namespace

Result<std::string_view> Reader::view_bytes(int index) const {
  if (index < 0 || index >= static_cast<int>(model_.bufferViews.size()))
    return fail("buffer view " + std::to_string(index) + " does not exist");
  const tinygltf::BufferView& v = model_.bufferViews[index];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(model_.buffers.size()))
    return fail("buffer view " + std::to_string(index) + " names a missing buffer");
  const std::vector<unsigned char>& data = model_.buffers[v.buffer].data;
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
    return fail("buffer view " + std::to_string(index) + " does not fit its buffer");
  return std::string_view(reinterpret_cast<const char*>(data.data()) + v.byteOffset, v.byteLength);
}

Result<std::vector<double>> Reader::accessor(int index, int components,
                                             const std::string& what) const {
  const std::string label = what + " accessor " + std::to_string(index);
  if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
    return fail(label + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[index];
  if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)) != components)
    return fail(label + " has the wrong type (expected " + std::to_string(components) +
                " components)");
  if (!supported_component(a.componentType))
    return fail(label + " has an unsupported component type " + std::to_string(a.componentType));
  if (a.count > kMaxValues / static_cast<size_t>(components)) return fail(label + " is too large");
  // The declared count is checked against the bytes there are before anything is allocated.
  std::string_view bytes;
  const size_t element = component_size(a.componentType) * components;
  size_t stride = element;
  if (a.bufferView >= 0) {
    Result<std::string_view> view = view_bytes(a.bufferView);
    if (!view.ok()) return view.error();
    bytes = *view;
    if (model_.bufferViews[a.bufferView].byteStride)
      stride = model_.bufferViews[a.bufferView].byteStride;
    const size_t room = a.byteOffset <= bytes.size() ? bytes.size() - a.byteOffset : 0;
    if (a.count > 0 && (room < element || (room - element) / stride < a.count - 1))
      return fail(label + " does not fit its buffer view");
  }
  std::vector<double> out(a.count * components, 0.0);
  if (a.bufferView >= 0)
    decode(bytes, a.byteOffset, stride, a.componentType, a.normalized, out, components);
  if (a.sparse.isSparse) {
    if (Status s = apply_sparse(a, label, out, components); !s.ok()) return s.error();
  }
  return out;
}

Result<Trs> Reader::node_trs(int node) const {
  const tinygltf::Node& n = model_.nodes[node];
  const std::string label = "node " + std::to_string(node);
  Trs trs;
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) return fail(label + " has a malformed matrix");
    return from_matrix(n.matrix, label);
  }
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) return fail(label + " has a malformed translation");
    trs.t = Vec3(n.translation[0], n.translation[1], n.translation[2]);
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) return fail(label + " has a malformed rotation");
    const Quat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (!(q.norm() > 1e-12) || !q.coeffs().allFinite())
      return fail(label + " has an invalid rotation");
    trs.r = q.normalized();
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) return fail(label + " has a malformed scale");
    trs.s = Vec3(n.scale[0], n.scale[1], n.scale[2]);
  }
  if (!trs.t.allFinite() || !trs.s.allFinite()) return fail(label + " has a non-finite value");
  return trs;
}

Result<std::vector<int>> Reader::node_parents() const {
  const int count = static_cast<int>(model_.nodes.size());
  std::vector<int> parent(count, -1);
  for (int p = 0; p < count; ++p)
    for (int c : model_.nodes[p].children) {
      if (c < 0 || c >= count || c == p)
        return fail("node " + std::to_string(p) + " has an invalid child " + std::to_string(c));
      if (parent[c] >= 0) return fail("node " + std::to_string(c) + " has two parents");
      parent[c] = p;
    }
  // Walk up from every node, marking the path; meeting the path itself again means a loop.
  std::vector<int> state(count, 0);  // 0 unseen, 1 on the current path, 2 reaches a root
  for (int n = 0; n < count; ++n) {
    int a = n;
    while (a >= 0 && state[a] == 0) {
      state[a] = 1;
      a = parent[a];
    }
    if (a >= 0 && state[a] == 1) return fail("node " + std::to_string(a) + " is part of a loop");
    for (a = n; a >= 0 && state[a] == 1; a = parent[a]) state[a] = 2;
  }
  return parent;
}

Result<std::vector<Track>> Reader::tracks(const tinygltf::Animation& anim,
                                          const std::vector<int>& joint_of) const {
  std::vector<Track> out;
  for (const tinygltf::AnimationChannel& ch : anim.channels) {
    std::optional<Path> path = parse_path(ch.target_path);
    if (!path || ch.target_node < 0 || ch.target_node >= static_cast<int>(joint_of.size()) ||
        joint_of[ch.target_node] < 0)
      continue;
    const int joint = joint_of[ch.target_node];
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const Track& t) {
      return t.joint == joint && t.path == *path;
    });
    if (duplicate) continue;
    Result<Track> track = decode_track(anim, ch.sampler, joint, *path);
    if (!track.ok()) return track.error();
    out.push_back(std::move(*track));
  }
  return out;
}

size_t Reader::component_size(int type) {
  return static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(type)));
}

void Reader::decode(std::string_view bytes, size_t offset, size_t stride, int type, bool normalized,
                    std::vector<double>& out, int components) {
  const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + offset;
  const size_t size = component_size(type);
  const size_t count = out.size() / components;
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c)
      out[i * components + c] = read_component(base + i * stride + c * size, type, normalized);
}

Status Reader::apply_sparse(const tinygltf::Accessor& a, const std::string& label,
                            std::vector<double>& out, int components) const {
  const auto& sp = a.sparse;
  const int index_type = sp.indices.componentType;
  if (sp.count < 0 || (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                       index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                       index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    return fail(label + " has malformed sparse indices");
  Result<std::string_view> ib = view_bytes(sp.indices.bufferView);
  if (!ib.ok()) return ib.error();
  Result<std::string_view> vb = view_bytes(sp.values.bufferView);
  if (!vb.ok()) return vb.error();
  const auto n = static_cast<size_t>(sp.count);
  const size_t index_size = component_size(index_type);
  const size_t element = component_size(a.componentType) * components;
  const auto index_offset = static_cast<size_t>(std::max(0, sp.indices.byteOffset));
  const auto value_offset = static_cast<size_t>(std::max(0, sp.values.byteOffset));
  if (index_offset > ib->size() || (ib->size() - index_offset) / index_size < n ||
      value_offset > vb->size() || (vb->size() - value_offset) / element < n)
    return fail(label + ": sparse data does not fit its buffer view");
  std::vector<double> indices(n), values(n * components);
  decode(*ib, index_offset, index_size, index_type, false, indices, 1);
  decode(*vb, value_offset, element, a.componentType, a.normalized, values, components);
  const size_t count = out.size() / components;
  for (size_t i = 0; i < n; ++i) {
    const auto target = static_cast<size_t>(indices[i]);
    if (target >= count) return fail(label + ": sparse index out of range");
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(i * components), components,
                out.begin() + static_cast<std::ptrdiff_t>(target * components));
  }
  return Ok{};
}

Result<Trs> Reader::from_matrix(const std::vector<double>& m, const std::string& label) const {
  Eigen::Matrix3d basis;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) basis(r, c) = m[c * 4 + r];
  Trs trs;
  trs.t = Vec3(m[12], m[13], m[14]);
  trs.s = basis.colwise().norm().transpose();
  if (basis.determinant() < 0.0) trs.s.x() = -trs.s.x();
  if (!basis.allFinite() || !trs.t.allFinite() || !(trs.s.cwiseAbs().minCoeff() > 1e-12))
    return fail(label + " has a degenerate matrix");
  const Eigen::Matrix3d rotation = basis * trs.s.cwiseInverse().asDiagonal();
  trs.r = Quat(rotation).normalized();
  return trs;
}

std::optional<Path> Reader::parse_path(const std::string& path) {
  if (path == "translation") return Path::Translation;
  if (path == "rotation") return Path::Rotation;
  if (path == "scale") return Path::Scale;
  return std::nullopt;
}

Result<Track> Reader::decode_track(const tinygltf::Animation& anim, int sampler_index, int joint,
                                   Path path) const {
  const std::string label = "animation sampler " + std::to_string(sampler_index);
  if (sampler_index < 0 || sampler_index >= static_cast<int>(anim.samplers.size()))
    return fail(label + " does not exist");
  const tinygltf::AnimationSampler& sampler = anim.samplers[sampler_index];
  Track track;
  track.joint = joint;
  track.path = path;
  track.width = path == Path::Rotation ? 4 : 3;
  if (sampler.interpolation == "LINEAR")
    track.interpolation = Interpolation::Linear;
  else if (sampler.interpolation == "STEP")
    track.interpolation = Interpolation::Step;
  else if (sampler.interpolation == "CUBICSPLINE")
    track.interpolation = Interpolation::CubicSpline;
  else
    return fail(label + " has unknown interpolation '" + sampler.interpolation + "'");
  Result<std::vector<double>> times = accessor(sampler.input, 1, label + " input");
  if (!times.ok()) return times.error();
  track.times = std::move(*times);
  if (track.times.empty()) return fail(label + " has no keys");
  for (size_t i = 0; i < track.times.size(); ++i)
    if (!std::isfinite(track.times[i]) || (i > 0 && !(track.times[i] > track.times[i - 1])))
      return fail(label + ": key times are not strictly increasing");
  Result<std::vector<double>> values = accessor(sampler.output, track.width, label + " output");
  if (!values.ok()) return values.error();
  track.values = std::move(*values);
  const size_t per_key = track.interpolation == Interpolation::CubicSpline ? 3 : 1;
  if (track.values.size() != track.times.size() * per_key * track.width)
    return fail(label + ": output count does not match the key count");
  for (double v : track.values)
    if (!std::isfinite(v)) return fail(label + ": non-finite output value");
  return track;
}

}  // namespace kosei::gltf_detail
