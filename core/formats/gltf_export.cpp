// Motion -> glTF 2.0. The JSON is written with nlohmann::json (so every detail the Khronos
// validator checks is under our control) and the binary data is assembled by hand: one buffer,
// one 4-byte aligned buffer view per accessor.
#include "core/formats/gltf_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/base/file_io.h"
#include "core/formats/motion_io.h"
#include "core/model/body_map.h"
#include "core/model/body_mesh.h"
#include "core/model/motion_height.h"

namespace kosei {
namespace {

using Json = nlohmann::ordered_json;

// glTF enumerations.
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;

constexpr int kMaxJoints = 65536;  // JOINTS_0 is written as unsigned short

// The binary buffer and the buffer views and accessors that describe it.
class BufferBuilder {
 public:
  // Float accessor of `values.size() / components` elements of `type`; with min/max when
  // `bounds`. `target` 0 means no bufferView.target (animation and skin data).
  int add_floats(const std::vector<float>& values, const char* type, int components, bool bounds,
                 int target) {
    Json accessor = make_accessor(add_view(values.data(), values.size() * sizeof(float), target),
                                  kFloat, values.size() / components, type);
    if (bounds) {
      Json lo = Json::array(), hi = Json::array();
      for (int c = 0; c < components; ++c) {
        float mn = std::numeric_limits<float>::infinity(), mx = -mn;
        for (size_t i = c; i < values.size(); i += components) {
          mn = std::min(mn, values[i]);
          mx = std::max(mx, values[i]);
        }
        lo.push_back(static_cast<double>(mn));
        hi.push_back(static_cast<double>(mx));
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    return push(std::move(accessor));
  }

  // Unsigned integer accessor (unsigned short or unsigned int, from T).
  template <typename T>
  int add_integers(const std::vector<T>& values, const char* type, int components, int target) {
    static_assert(sizeof(T) == 2 || sizeof(T) == 4);
    const int component_type = sizeof(T) == 2 ? kUnsignedShort : kUnsignedInt;
    return push(make_accessor(add_view(values.data(), values.size() * sizeof(T), target),
                              component_type, values.size() / components, type));
  }

  Json views = Json::array();
  Json accessors = Json::array();
  std::string bin;

 private:
  int add_view(const void* data, size_t bytes, int target) {
    Json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (target != 0) view["target"] = target;
    bin.append(static_cast<const char*>(data), bytes);
    bin.append((4 - bin.size() % 4) % 4, '\0');
    views.push_back(std::move(view));
    return static_cast<int>(views.size()) - 1;
  }

  static Json make_accessor(int view, int component_type, size_t count, const char* type) {
    return {
        {"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
  }

  int push(Json accessor) {
    accessors.push_back(std::move(accessor));
    return static_cast<int>(accessors.size()) - 1;
  }
};

Json vec_json(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

// glTF stores quaternions as x, y, z, w.
Json quat_json(const Quat& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}

void push_vec(std::vector<float>& out, const Vec3& v) {
  for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(v[i]));
}

// True when joint `j` gets a translation channel (see the header).
bool translation_animated(const Motion& m, int j) {
  if (j == 0) return true;
  if (m.translations.empty()) return false;
  if (m.skeleton.has_position_channels(j)) return true;
  for (int f = 0; f < m.frame_count; ++f)
    if (m.local_translation(f, j) != m.skeleton.offsets[j]) return true;
  return false;
}

// True when the local translation of `j` changes over the clip (so no bone can reach it rigidly).
bool translation_moves(const Motion& m, int j) {
  if (j == 0) return true;
  if (m.translations.empty()) return false;
  const Vec3 first = m.local_translation(0, j);
  for (int f = 1; f < m.frame_count; ++f)
    if ((m.local_translation(f, j) - first).norm() > 1e-6 * first.norm()) return true;
  return false;
}

// Everything the file is made of, in metres.
struct Scene {
  const Motion& motion;
  double scale;
  std::vector<Vec3> rest_translations;  // frame 0's local translations
  std::vector<Vec3> bind_positions;     // world joint positions with identity rotations
};

Scene make_scene(const Motion& m, double scale) {
  Scene s{m, scale, {}, {}};
  for (int j = 0; j < m.joint_count(); ++j) {
    s.rest_translations.push_back(m.local_translation(0, j) * scale);
    const int p = m.skeleton.parents[j];
    s.bind_positions.push_back(p < 0 ? s.rest_translations[j]
                                     : Vec3(s.bind_positions[p] + s.rest_translations[j]));
  }
  return s;
}

// Joint nodes, End Site nodes and the "body" node; returns the index of the body node.
int add_nodes(const Scene& s, Json& nodes) {
  const Skeleton& sk = s.motion.skeleton;
  const int joints = sk.joint_count();
  const auto children = sk.children();
  int next_end = joints;
  for (int j = 0; j < joints; ++j) {
    Json node = {{"name", sk.names[j]}};
    Json kids(children[j]);
    if (sk.end_sites[j]) kids.push_back(next_end++);
    if (!kids.empty()) node["children"] = kids;
    node["rotation"] = quat_json(s.motion.rotation(0, j).normalized());
    node["translation"] = vec_json(s.rest_translations[j]);
    nodes.push_back(std::move(node));
  }
  for (int j = 0; j < joints; ++j)
    if (sk.end_sites[j])
      nodes.push_back(
          {{"name", sk.names[j] + "_end"}, {"translation", vec_json(*sk.end_sites[j] * s.scale)}});
  nodes.push_back({{"name", "body"}, {"mesh", 0}, {"skin", 0}});
  return static_cast<int>(nodes.size()) - 1;
}

BodyMesh make_mesh(const Scene& s) {
  const Skeleton& sk = s.motion.skeleton;
  BodyMeshInput in;
  in.parents = sk.parents;
  in.positions = s.bind_positions;
  for (int j = 0; j < sk.joint_count(); ++j) {
    in.tips.push_back(sk.end_sites[j]
                          ? std::optional<Vec3>(s.bind_positions[j] + *sk.end_sites[j] * s.scale)
                          : std::nullopt);
    in.bone_from_parent.push_back(!translation_moves(s.motion, j));
  }
  return make_body_mesh(in);
}

// The mesh primitive's accessors and the mesh itself.
Json add_mesh(const BodyMesh& mesh, BufferBuilder& b) {
  std::vector<float> positions, normals, weights;
  std::vector<std::uint16_t> joints;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    push_vec(positions, mesh.positions[v]);
    push_vec(normals, mesh.normals[v].normalized());
    joints.insert(joints.end(), {static_cast<std::uint16_t>(mesh.joints[v]), 0, 0, 0});
    weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
  Json attributes = {{"POSITION", b.add_floats(positions, "VEC3", 3, true, kArrayBuffer)},
                     {"NORMAL", b.add_floats(normals, "VEC3", 3, false, kArrayBuffer)},
                     {"JOINTS_0", b.add_integers(joints, "VEC4", 4, kArrayBuffer)},
                     {"WEIGHTS_0", b.add_floats(weights, "VEC4", 4, false, kArrayBuffer)}};
  int indices = 0;
  if (mesh.vertex_count() <= 65535) {
    std::vector<std::uint16_t> small(mesh.indices.begin(), mesh.indices.end());
    indices = b.add_integers(small, "SCALAR", 1, kElementArrayBuffer);
  } else {
    indices = b.add_integers(mesh.indices, "SCALAR", 1, kElementArrayBuffer);
  }
  Json primitive = {
      {"attributes", attributes}, {"indices", indices}, {"material", 0}, {"mode", kTriangles}};
  return {{"name", "body"}, {"primitives", Json::array({primitive})}};
}

// Inverse bind matrices: the bind pose has identity rotations, so each inverse is a translation
// by minus the joint's bind position (column-major 4x4).
int add_inverse_bind_matrices(const Scene& s, BufferBuilder& b) {
  std::vector<float> matrices;
  for (const Vec3& p : s.bind_positions) {
    const std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x(), -p.y(), -p.z(), 1};
    for (double v : m) matrices.push_back(static_cast<float>(v));
  }
  return b.add_floats(matrices, "MAT4", 16, false, 0);
}

// Key times t_f = f * frame_time in single precision; empty when they stop increasing.
std::vector<float> key_times(const Motion& m) {
  std::vector<float> times(m.frame_count);
  for (int f = 0; f < m.frame_count; ++f) {
    times[f] = static_cast<float>(f * m.frame_time);
    if (f > 0 && !(times[f] > times[f - 1])) return {};
  }
  return times;
}

std::vector<float> rotation_keys(const Motion& m, int j) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(m.frame_count) * 4);
  Quat previous = Quat::Identity();
  for (int f = 0; f < m.frame_count; ++f) {
    Quat q = m.rotation(f, j).normalized();
    if (f > 0) q = quat_same_hemisphere(q, previous);
    previous = q;
    out.insert(out.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                           static_cast<float>(q.z()), static_cast<float>(q.w())});
  }
  return out;
}

std::vector<float> translation_keys(const Motion& m, int j, double scale) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(m.frame_count) * 3);
  for (int f = 0; f < m.frame_count; ++f) push_vec(out, m.local_translation(f, j) * scale);
  return out;
}

Json add_animation(const Scene& s, const std::vector<float>& times, BufferBuilder& b) {
  const Motion& m = s.motion;
  const int input = b.add_floats(times, "SCALAR", 1, true, 0);
  Json samplers = Json::array(), channels = Json::array();
  auto add_channel = [&](int node, const char* path, int output) {
    samplers.push_back({{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  };
  for (int j = 0; j < m.joint_count(); ++j) {
    add_channel(j, "rotation", b.add_floats(rotation_keys(m, j), "VEC4", 4, false, 0));
    if (translation_animated(m, j))
      add_channel(j, "translation",
                  b.add_floats(translation_keys(m, j, s.scale), "VEC3", 3, false, 0));
  }
  return {{"name", "motion"}, {"samplers", samplers}, {"channels", channels}};
}

// The glTF JSON (without the buffer's uri) and the binary buffer.
Json make_document(const Scene& s, const std::vector<float>& times, std::string& bin) {
  BufferBuilder b;
  Json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "kosei"}};
  doc["scene"] = 0;
  Json nodes = Json::array();
  const int body = add_nodes(s, nodes);
  doc["scenes"] = Json::array({{{"name", "scene"}, {"nodes", {0, body}}}});
  doc["nodes"] = std::move(nodes);
  doc["meshes"] = Json::array({add_mesh(make_mesh(s), b)});
  doc["materials"] = Json::array({{{"name", "body"},
                                   {"pbrMetallicRoughness",
                                    {{"baseColorFactor", {0.72, 0.74, 0.78, 1.0}},
                                     {"metallicFactor", 0.0},
                                     {"roughnessFactor", 0.7}}}}});
  Json joints = Json::array();
  for (int j = 0; j < s.motion.joint_count(); ++j) joints.push_back(j);
  doc["skins"] = Json::array({{{"name", "skeleton"},
                               {"inverseBindMatrices", add_inverse_bind_matrices(s, b)},
                               {"skeleton", 0},
                               {"joints", joints}}});
  doc["animations"] = Json::array({add_animation(s, times, b)});
  doc["buffers"] = Json::array({{{"byteLength", b.bin.size()}}});
  doc["bufferViews"] = std::move(b.views);
  doc["accessors"] = std::move(b.accessors);
  bin = std::move(b.bin);
  return doc;
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return out;
}

void append_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFFu);
}

// GLB container: header, JSON chunk (padded with spaces), BIN chunk (padded with zeros).
std::string glb(std::string json, std::string bin) {
  json.append((4 - json.size() % 4) % 4, ' ');
  bin.append((4 - bin.size() % 4) % 4, '\0');
  std::string out;
  out.reserve(28 + json.size() + bin.size());
  append_u32(out, 0x46546C67u);  // "glTF"
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  append_u32(out, 0x4E4F534Au);  // "JSON"
  out += json;
  append_u32(out, static_cast<std::uint32_t>(bin.size()));
  append_u32(out, 0x004E4942u);  // "BIN\0"
  out += bin;
  return out;
}

}  // namespace

double gltf_units_to_metres(const Motion& motion) {
  return motion_height(motion, find_body_map(motion.skeleton)) > 3.0 ? 0.01 : 1.0;
}

Result<std::string> gltf_file_bytes(const Motion& motion, GltfContainer container,
                                    const GltfExportOptions& options) {
  if (std::string problem = problem_of(validate_motion(motion)); !problem.empty())
    return Error{"", 0, "cannot export an invalid motion: " + problem};
  if (motion.frame_count < 1) return Error{"", 0, "cannot export a motion without frames"};
  if (motion.joint_count() > kMaxJoints)
    return Error{"", 0, "cannot export more than 65536 joints"};
  const double scale = options.units_to_metres.value_or(gltf_units_to_metres(motion));
  if (!(scale > 0.0) || !std::isfinite(scale))
    return Error{"", 0, "units_to_metres must be a positive number"};
  const std::vector<float> times = key_times(motion);
  if (times.empty())
    return Error{"", 0, "the clip is too long: key times stop increasing in single precision"};
  std::string bin;
  Json doc = make_document(make_scene(motion, scale), times, bin);
  if (container == GltfContainer::Glb) return glb(doc.dump(), std::move(bin));
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
  return doc.dump();
}

Status save_gltf(const Motion& motion, const std::string& path, const GltfExportOptions& options) {
  const GltfContainer container =
      file_extension(path) == ".glb" ? GltfContainer::Glb : GltfContainer::Gltf;
  Result<std::string> bytes = gltf_file_bytes(motion, container, options);
  if (!bytes.ok()) return Error{path, 0, bytes.error().message};
  return write_file_atomic(path, *bytes);
}

}  // namespace kosei
