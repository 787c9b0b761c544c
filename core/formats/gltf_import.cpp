// glTF -> Motion. tinygltf parses the container; everything after that (accessor decoding, the
// joint set, the time base and sampling) is here, with every index and byte range checked, so a
// malformed file yields an error and never a crash.
#include "core/formats/gltf_import.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <optional>

#include "core/base/file_io.h"
#include "core/model/timebase.h"

namespace kosei {
namespace {

using tinygltf::Model;

constexpr double kFallbackFps = 30.0;
constexpr size_t kMaxValues = size_t{1} << 26;  // largest accessor we decode (values)
constexpr int kMaxFrames = 10'000'000;
// A non-uniform animation is resampled at kFallbackFps; more than this many frames per key time in
// the file means implausible key times (a fuzzed or broken file), not an animation to allocate.
constexpr double kMaxResampledPerKey = 256.0;
constexpr double kScaleTolerance = 1e-5;

enum class Path { Translation, Rotation, Scale };
enum class Interpolation { Linear, Step, CubicSpline };

// One animation channel that moves a joint, decoded.
struct Track {
  int joint = 0;
  Path path = Path::Rotation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<double> times;   // strictly increasing
  std::vector<double> values;  // width per element; CUBICSPLINE: in-tangent, value, out-tangent
  int width = 4;
};

// Rest transform of a node.
struct Trs {
  Vec3 t = Vec3::Zero();
  Quat r = Quat::Identity();
  Vec3 s = Vec3::Ones();
};

// Rotation, uniform scale and translation: the static transform above the root joint.
struct Similarity {
  Quat r = Quat::Identity();
  Vec3 t = Vec3::Zero();
  double s = 1.0;
  Vec3 apply(const Vec3& p) const { return t + s * (r * p); }
};

// The joints chosen from the file, depth-first.
struct JointSet {
  std::vector<int> nodes;     // node index per joint
  std::vector<int> parents;   // joint index of the parent, -1 for the root
  std::vector<int> joint_of;  // joint index per node, -1 for nodes that are not joints
};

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

bool near_one(const Vec3& s) {
  return (s - Vec3::Ones()).cwiseAbs().maxCoeff() <= kScaleTolerance;
}

std::string vec_text(const Vec3& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
}

// Reads what the Motion needs from a parsed model; every error names the file.
class Reader {
 public:
  Reader(const Model& model, const std::string& name) : model_(model), name_(name) {}

  Error fail(const std::string& message) const { return Error{name_, 0, message}; }

  // The bytes of buffer view `index`, checked against its buffer.
  Result<std::string_view> view_bytes(int index) const {
    if (index < 0 || index >= static_cast<int>(model_.bufferViews.size()))
      return fail("buffer view " + std::to_string(index) + " does not exist");
    const tinygltf::BufferView& v = model_.bufferViews[index];
    if (v.buffer < 0 || v.buffer >= static_cast<int>(model_.buffers.size()))
      return fail("buffer view " + std::to_string(index) + " names a missing buffer");
    const std::vector<unsigned char>& data = model_.buffers[v.buffer].data;
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
      return fail("buffer view " + std::to_string(index) + " does not fit its buffer");
    return std::string_view(reinterpret_cast<const char*>(data.data()) + v.byteOffset,
                            v.byteLength);
  }

  // Accessor `index` as doubles (count * components values); `components` must match its type.
  Result<std::vector<double>> accessor(int index, int components, const std::string& what) const {
    const std::string label = what + " accessor " + std::to_string(index);
    if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
      return fail(label + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[index];
    if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)) != components)
      return fail(label + " has the wrong type (expected " + std::to_string(components) +
                  " components)");
    if (!supported_component(a.componentType))
      return fail(label + " has an unsupported component type " + std::to_string(a.componentType));
    if (a.count > kMaxValues / static_cast<size_t>(components))
      return fail(label + " is too large");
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

  // Rest transform of node `node` (a valid index): its TRS, or its matrix decomposed.
  Result<Trs> node_trs(int node) const {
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

  // Parent node of every node (-1 for roots); errors on a node with two parents or a loop.
  Result<std::vector<int>> node_parents() const {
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

  // The decoded channels of `anim` that move a node with joint_of[node] >= 0.
  Result<std::vector<Track>> tracks(const tinygltf::Animation& anim,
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

 private:
  static size_t component_size(int type) {
    return static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(type)));
  }

  static void decode(std::string_view bytes, size_t offset, size_t stride, int type,
                     bool normalized, std::vector<double>& out, int components) {
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + offset;
    const size_t size = component_size(type);
    const size_t count = out.size() / components;
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] = read_component(base + i * stride + c * size, type, normalized);
  }

  Status apply_sparse(const tinygltf::Accessor& a, const std::string& label,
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

  Result<Trs> from_matrix(const std::vector<double>& m, const std::string& label) const {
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

  static std::optional<Path> parse_path(const std::string& path) {
    if (path == "translation") return Path::Translation;
    if (path == "rotation") return Path::Rotation;
    if (path == "scale") return Path::Scale;
    return std::nullopt;
  }

  Result<Track> decode_track(const tinygltf::Animation& anim, int sampler_index, int joint,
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

  const Model& model_;
  const std::string& name_;
};

// ---- The joint set --------------------------------------------------------------------------

// The lowest common ancestor of `seeds`, or -1 when they have none.
int common_root(const std::vector<int>& seeds, const std::vector<int>& parent) {
  std::vector<int> chain;  // seeds[0] and its ancestors, nearest first
  for (int n = seeds[0]; n >= 0; n = parent[n]) chain.push_back(n);
  std::vector<int> position(parent.size(), -1);
  for (size_t i = 0; i < chain.size(); ++i) position[chain[i]] = static_cast<int>(i);
  int best = 0;
  for (int s : seeds) {
    int n = s;
    while (n >= 0 && position[n] < 0) n = parent[n];
    if (n < 0) return -1;
    best = std::max(best, position[n]);
  }
  return chain[best];
}

// The seeds, the nodes between them and `root`, ordered depth-first from `root`.
JointSet make_joint_set(const Model& model, const std::vector<int>& seeds, int root,
                        const std::vector<int>& parent) {
  std::vector<bool> member(model.nodes.size(), false);
  member[root] = true;
  for (int s : seeds)
    for (int n = s; !member[n]; n = parent[n]) member[n] = true;
  JointSet set;
  set.joint_of.assign(model.nodes.size(), -1);
  std::vector<int> stack{root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    set.joint_of[n] = static_cast<int>(set.nodes.size());
    set.nodes.push_back(n);
    set.parents.push_back(n == root ? -1 : set.joint_of[parent[n]]);
    const std::vector<int>& kids = model.nodes[n].children;
    for (auto it = kids.rbegin(); it != kids.rend(); ++it)
      if (member[*it]) stack.push_back(*it);
  }
  return set;
}

// Joint names: node names with white space replaced by '_' (BVH names are single words), made
// non-empty and unique.
std::vector<std::string> joint_names(const Model& model, const JointSet& set) {
  std::vector<std::string> names;
  for (int n : set.nodes) {
    std::string name =
        model.nodes[n].name.empty() ? "node" + std::to_string(n) : model.nodes[n].name;
    for (char& c : name)
      if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    while (std::find(names.begin(), names.end(), name) != names.end())
      name += "_" + std::to_string(n);
    names.push_back(std::move(name));
  }
  return names;
}

// The first child of `node` that can stand for an End Site.
int end_site_node(const Model& model, int node, const JointSet& set) {
  for (int c : model.nodes[node].children) {
    const tinygltf::Node& n = model.nodes[c];
    if (set.joint_of[c] < 0 && n.children.empty() && n.mesh < 0 && n.camera < 0 && n.skin < 0)
      return c;
  }
  return -1;
}

// ---- Sampling -------------------------------------------------------------------------------

// Value of `track` at time `t` into out[0 .. width).
void sample_track(const Track& tr, double t, double* out) {
  const size_t w = static_cast<size_t>(tr.width);
  const bool cubic = tr.interpolation == Interpolation::CubicSpline;
  auto value = [&](size_t k) { return tr.values.data() + (cubic ? 3 * k + 1 : k) * w; };
  const size_t n = tr.times.size();
  const size_t k =
      static_cast<size_t>(std::upper_bound(tr.times.begin(), tr.times.end(), t) - tr.times.begin());
  // Keys k-1 and k bracket t: times[k-1] <= t < times[k].
  if (k == 0 || k == n || tr.times[k - 1] == t || tr.interpolation == Interpolation::Step) {
    const double* v = value(k == 0 ? 0 : k - 1);
    std::copy(v, v + w, out);
  } else {
    const double t0 = tr.times[k - 1], dt = tr.times[k] - t0;
    const double s = (t - t0) / dt;
    const double* a = value(k - 1);
    const double* b = value(k);
    if (!cubic && tr.path == Path::Rotation) {
      const Quat q = quat_slerp_shortest(Quat(a[3], a[0], a[1], a[2]).normalized(),
                                         Quat(b[3], b[0], b[1], b[2]).normalized(), s);
      std::copy(q.coeffs().data(), q.coeffs().data() + 4, out);
    } else if (!cubic) {
      for (size_t c = 0; c < w; ++c) out[c] = a[c] + (b[c] - a[c]) * s;
    } else {
      const double* out_tangent = tr.values.data() + (3 * (k - 1) + 2) * w;
      const double* in_tangent = tr.values.data() + (3 * k) * w;
      const double s2 = s * s, s3 = s2 * s;
      for (size_t c = 0; c < w; ++c)
        out[c] = (2 * s3 - 3 * s2 + 1) * a[c] + (s3 - 2 * s2 + s) * dt * out_tangent[c] +
                 (-2 * s3 + 3 * s2) * b[c] + (s3 - s2) * dt * in_tangent[c];
    }
  }
  if (tr.path == Path::Rotation) {
    const double norm =
        std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    for (size_t c = 0; c < 4; ++c) out[c] /= norm;
  }
}

// Frame times of the motion: the distinct key times when they are uniform, else a 30 Hz grid.
struct TimeBase {
  std::vector<double> times;
  double frame_time = 1.0 / kFallbackFps;
};

Result<TimeBase> time_base(const std::vector<Track>& tracks, const std::string& name) {
  std::vector<double> all;
  for (const Track& t : tracks) all.insert(all.end(), t.times.begin(), t.times.end());
  std::sort(all.begin(), all.end());
  std::vector<double> keys;
  for (double t : all)
    if (keys.empty() || t - keys.back() > 1e-6 * std::max(1.0, std::abs(t))) keys.push_back(t);
  TimeBase tb;
  if (keys.size() == 1) {
    tb.times = keys;
    return tb;
  }
  const double first = keys.front(), last = keys.back();
  const double dt = (last - first) / static_cast<double>(keys.size() - 1);
  bool uniform = true;
  for (size_t i = 0; i < keys.size() && uniform; ++i)
    uniform = std::abs(keys[i] - (first + static_cast<double>(i) * dt)) <= 0.01 * dt;
  if (uniform) {
    tb.times = std::move(keys);
    tb.frame_time = normalise_frame_time(dt);
    return tb;
  }
  const double steps = (last - first) * kFallbackFps;
  if (!(steps < kMaxFrames)) return Error{name, 0, "the animation is too long"};
  if (steps > kMaxResampledPerKey * static_cast<double>(keys.size()))
    return Error{name, 0,
                 "the animation's " + std::to_string(keys.size()) + " key times span " +
                     std::to_string(last - first) +
                     " s unevenly: too sparse to resample at 30 fps (broken key times?)"};
  const int count = static_cast<int>(std::floor(steps + 1e-9)) + 1;
  for (int f = 0; f < count; ++f) tb.times.push_back(first + f / kFallbackFps);
  return tb;
}

// ---- Assembly -------------------------------------------------------------------------------

// The static transform of the nodes above `root`, which must scale uniformly.
Result<Similarity> above_root(const Reader& reader, int root, const std::vector<int>& parent) {
  std::vector<int> chain;
  for (int n = parent[root]; n >= 0; n = parent[n]) chain.push_back(n);
  Similarity a;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    Result<Trs> trs = reader.node_trs(*it);
    if (!trs.ok()) return trs.error();
    const Vec3& s = trs->s;
    if (!(s.x() > 0.0) || std::abs(s.y() - s.x()) > 1e-6 * s.x() ||
        std::abs(s.z() - s.x()) > 1e-6 * s.x())
      return reader.fail("node " + std::to_string(*it) +
                         " above the skeleton has a non-uniform or negative scale " + vec_text(s));
    a.t = a.apply(trs->t);
    a.r = (a.r * trs->r).normalized();
    a.s *= s.x();
  }
  return a;
}

std::vector<Channel> layout(bool translated) {
  if (translated)
    return {Channel::Xposition, Channel::Yposition, Channel::Zposition,
            Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  return {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
}

class MotionBuilder {
 public:
  MotionBuilder(const Reader& reader, const Model& model, const JointSet& set)
      : reader_(reader), model_(model), set_(set) {}

  Result<Motion> build(const std::vector<Track>& tracks, const TimeBase& tb,
                       const Similarity& above) {
    const int joints = static_cast<int>(set_.nodes.size());
    std::vector<bool> translated(joints, false);
    translated[0] = true;
    for (const Track& t : tracks)
      if (t.path == Path::Translation) translated[t.joint] = true;
    Motion m;
    if (Status s = make_skeleton(translated, above, m.skeleton); !s.ok()) return s.error();
    m.frame_time = tb.frame_time;
    const bool with_translations =
        std::find(translated.begin() + 1, translated.end(), true) != translated.end();
    m.resize(static_cast<int>(tb.times.size()), with_translations);
    for (int f = 0; f < m.frame_count; ++f)
      if (Status s = fill_frame(m, f, tb.times[f], tracks, above); !s.ok()) return s.error();
    if (std::string problem = validate_motion(m); !problem.empty())
      return reader_.fail("the animation gives an invalid motion: " + problem);
    return m;
  }

 private:
  Status make_skeleton(const std::vector<bool>& translated, const Similarity& above,
                       Skeleton& out) {
    const std::vector<std::string> names = joint_names(model_, set_);
    for (size_t j = 0; j < set_.nodes.size(); ++j) {
      Result<Trs> trs = reader_.node_trs(set_.nodes[j]);
      if (!trs.ok()) return trs.error();
      if (!near_one(trs->s))
        return reader_.fail("joint '" + names[j] + "' has scale " + vec_text(trs->s) +
                            "; scaled joints are not supported");
      rest_.push_back(*trs);
      const Vec3 offset = j == 0 ? above.apply(trs->t) : Vec3(above.s * trs->t);
      out.add_joint(names[j], set_.parents[j], offset, layout(translated[j]));
      if (const int site = end_site_node(model_, set_.nodes[j], set_); site >= 0) {
        Result<Trs> site_trs = reader_.node_trs(site);
        if (!site_trs.ok()) return site_trs.error();
        out.end_sites[j] = above.s * site_trs->t;
      }
    }
    return Ok{};
  }

  Status fill_frame(Motion& m, int f, double t, const std::vector<Track>& tracks,
                    const Similarity& above) {
    const int joints = m.joint_count();
    std::vector<Trs> pose(rest_);
    for (const Track& tr : tracks) {
      std::array<double, 4> v{};
      sample_track(tr, t, v.data());
      Trs& p = pose[tr.joint];
      if (tr.path == Path::Rotation)
        p.r = Quat(v[3], v[0], v[1], v[2]);
      else if (tr.path == Path::Translation)
        p.t = Vec3(v[0], v[1], v[2]);
      else
        p.s = Vec3(v[0], v[1], v[2]);
    }
    for (int j = 0; j < joints; ++j) {
      if (!near_one(pose[j].s))
        return reader_.fail("joint '" + m.skeleton.names[j] + "' has an animated scale " +
                            vec_text(pose[j].s) + "; scaled joints are not supported");
      m.rotation(f, j) = j == 0 ? (above.r * pose[j].r).normalized() : pose[j].r;
      if (j == 0)
        m.root_positions[f] = above.apply(pose[j].t);
      else if (!m.translations.empty())
        m.translations[static_cast<size_t>(f) * joints + j] = above.s * pose[j].t;
    }
    return Ok{};
  }

  const Reader& reader_;
  const Model& model_;
  const JointSet& set_;
  std::vector<Trs> rest_;
};

// Parses the container with tinygltf (images are not decoded: kosei needs none).
Result<Model> load_model(std::string_view bytes, const std::string& name,
                         const std::string& base_dir) {
  if (bytes.size() >= std::numeric_limits<unsigned int>::max())
    return Error{name, 0, "file is too large"};
  if (std::all_of(bytes.begin(), bytes.end(),
                  [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }))
    return Error{name, 0, "file is empty"};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int,
                           const unsigned char*, int, void*) { return true; },
                        nullptr);
  Model model;
  std::string err, warn;
  bool ok = false;
  try {
    const auto length = static_cast<unsigned int>(bytes.size());
    ok = bytes.substr(0, 4) == "glTF"
             ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           length, base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), length, base_dir);
  } catch (const std::exception& e) {
    err = e.what();
  }
  while (!err.empty() && std::isspace(static_cast<unsigned char>(err.back()))) err.pop_back();
  if (!ok) return Error{name, 0, err.empty() ? "cannot parse the glTF file" : err};
  return model;
}

// The nodes the joint set grows from: the first skin's joints, else the animated nodes.
Result<std::vector<int>> seed_nodes(const Model& model, const Reader& reader) {
  std::vector<int> seeds;
  const int count = static_cast<int>(model.nodes.size());
  if (!model.skins.empty()) {
    seeds = model.skins[0].joints;
    for (int n : seeds)
      if (n < 0 || n >= count) return reader.fail("skin 0 names a missing node");
  } else {
    for (const tinygltf::AnimationChannel& ch : model.animations[0].channels)
      if (ch.target_node >= 0 && ch.target_node < count &&
          (ch.target_path == "translation" || ch.target_path == "rotation" ||
           ch.target_path == "scale"))
        seeds.push_back(ch.target_node);
  }
  if (seeds.empty()) return reader.fail("no skin or animated nodes");
  return seeds;
}

}  // namespace

Result<Motion> parse_gltf(std::string_view bytes, const std::string& name,
                          const std::string& base_dir) {
  Result<Model> model = load_model(bytes, name, base_dir);
  if (!model.ok()) return model.error();
  const Reader reader(*model, name);
  if (model->animations.empty()) return reader.fail("no animation");
  Result<std::vector<int>> seeds = seed_nodes(*model, reader);
  if (!seeds.ok()) return seeds.error();
  Result<std::vector<int>> parent = reader.node_parents();
  if (!parent.ok()) return parent.error();
  const int root = common_root(*seeds, *parent);
  if (root < 0) return reader.fail("the joints do not share a common root node");
  const JointSet set = make_joint_set(*model, *seeds, root, *parent);
  Result<std::vector<Track>> tracks = reader.tracks(model->animations[0], set.joint_of);
  if (!tracks.ok()) return tracks.error();
  if (tracks->empty()) return reader.fail("the first animation moves none of the joints");
  Result<TimeBase> tb = time_base(*tracks, name);
  if (!tb.ok()) return tb.error();
  Result<Similarity> above = above_root(reader, root, *parent);
  if (!above.ok()) return above.error();
  return MotionBuilder(reader, *model, set).build(*tracks, *tb, *above);
}

Result<Motion> load_gltf(const std::string& path) {
  Result<std::string> bytes = read_text_file(path);
  if (!bytes.ok()) return bytes.error();
  std::string base = std::filesystem::path(path).parent_path().string();
  return parse_gltf(*bytes, path, base.empty() ? "." : base);
}

}  // namespace kosei
