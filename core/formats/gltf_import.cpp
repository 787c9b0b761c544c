// glTF -> Motion. tinygltf parses the container; everything after that (accessor decoding in
// gltf_reader.cpp, the joint set in gltf_joint_set.cpp, the time base and sampling in
// gltf_sampling.cpp, the assembly here) checks every index and byte range, so a malformed file
// yields an error and never a crash.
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
#include "core/formats/gltf_reader.h"
#include "core/model/timebase.h"

namespace kosei {
namespace {

using tinygltf::Model;

using gltf_detail::common_root;
using gltf_detail::end_site_node;
using gltf_detail::joint_names;
using gltf_detail::JointSet;
using gltf_detail::kScaleTolerance;
using gltf_detail::make_joint_set;
using gltf_detail::Path;
using gltf_detail::Reader;
using gltf_detail::sample_track;
using gltf_detail::Similarity;
using gltf_detail::time_base;
using gltf_detail::TimeBase;
using gltf_detail::Track;
using gltf_detail::Trs;

bool near_one(const Vec3& s) {
  return (s - Vec3::Ones()).cwiseAbs().maxCoeff() <= kScaleTolerance;
}

std::string vec_text(const Vec3& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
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
    if (std::string problem = problem_of(validate_motion(m)); !problem.empty())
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
