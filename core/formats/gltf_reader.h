// Internal to glTF import (gltf_*.cpp): the decoded tracks and transforms, the reader of a parsed
// model, the joint set and the sampling. tinygltf stays in the .cpp files: its types are only
// declared here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math.h"
#include "core/base/result.h"

namespace tinygltf {
class Model;
struct Accessor;
struct Animation;
}  // namespace tinygltf

namespace kosei::gltf_detail {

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

// Reads what the Motion needs from a parsed model; every error names the file.
class Reader {
 public:
  Reader(const Model& model, const std::string& name) : model_(model), name_(name) {}

  Error fail(const std::string& message) const { return Error{name_, 0, message}; }

  // The bytes of buffer view `index`, checked against its buffer.
  Result<std::string_view> view_bytes(int index) const;

  // Accessor `index` as doubles (count * components values); `components` must match its type.
  Result<std::vector<double>> accessor(int index, int components, const std::string& what) const;

  // Rest transform of node `node` (a valid index): its TRS, or its matrix decomposed.
  Result<Trs> node_trs(int node) const;

  // Parent node of every node (-1 for roots); errors on a node with two parents or a loop.
  Result<std::vector<int>> node_parents() const;

  // The decoded channels of `anim` that move a node with joint_of[node] >= 0.
  Result<std::vector<Track>> tracks(const tinygltf::Animation& anim,
                                    const std::vector<int>& joint_of) const;

 private:
  static size_t component_size(int type);

  static void decode(std::string_view bytes, size_t offset, size_t stride, int type,
                     bool normalized, std::vector<double>& out, int components);

  Status apply_sparse(const tinygltf::Accessor& a, const std::string& label,
                      std::vector<double>& out, int components) const;

  Result<Trs> from_matrix(const std::vector<double>& m, const std::string& label) const;

  static std::optional<Path> parse_path(const std::string& path);

  Result<Track> decode_track(const tinygltf::Animation& anim, int sampler_index, int joint,
                             Path path) const;

  const Model& model_;
  const std::string& name_;
};

// ---- The joint set (gltf_joint_set.cpp) -----------------------------------------------------

// The lowest common ancestor of `seeds`, or -1 when they have none.
int common_root(const std::vector<int>& seeds, const std::vector<int>& parent);

// The seeds, the nodes between them and `root`, ordered depth-first from `root`.
JointSet make_joint_set(const Model& model, const std::vector<int>& seeds, int root,
                        const std::vector<int>& parent);

// Joint names: node names with white space replaced by '_' (BVH names are single words), made
// non-empty and unique.
std::vector<std::string> joint_names(const Model& model, const JointSet& set);

// The first child of `node` that can stand for an End Site.
int end_site_node(const Model& model, int node, const JointSet& set);

// ---- Sampling (gltf_sampling.cpp) -----------------------------------------------------------

// Value of `track` at time `t` into out[0 .. width).
void sample_track(const Track& tr, double t, double* out);

// Frame times of the motion: the distinct key times when they are uniform, else a 30 Hz grid.
struct TimeBase {
  std::vector<double> times;
  double frame_time = 1.0 / kFallbackFps;
};

Result<TimeBase> time_base(const std::vector<Track>& tracks, const std::string& name);

}  // namespace kosei::gltf_detail
