// glTF export: the document layout load_gltf and viewers rely on, the skinned body mesh, and the
// Khronos validator (zero errors and zero warnings) on the demo pair and every shared BVH file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "core/formats/gltf_export.h"
#include "core/model/body_map.h"
#include "core/model/body_mesh.h"
#include "core/model/motion_height.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using nlohmann::json;

const std::array<DemoPerformer, 2>& demo_pair() {
  return testing::cached_demo_pair();
}

// ---- An independent reader of exported files ------------------------------------------------

struct GltfFile {
  json doc;
  std::string bin;
};

std::uint32_t u32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

std::string base64_decode(const std::string& text) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(alphabet, c);
    if (c == '=' || p == nullptr) break;
    acc = (acc << 6) | static_cast<std::uint32_t>(p - alphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFFu);
    }
  }
  return out;
}

GltfFile decode(const std::string& bytes, GltfContainer container) {
  GltfFile f;
  if (container == GltfContainer::Glb) {
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(u32(bytes, 4), 2u);
    EXPECT_EQ(u32(bytes, 8), bytes.size());
    const std::uint32_t json_length = u32(bytes, 12);
    EXPECT_EQ(json_length % 4, 0u);
    EXPECT_EQ(u32(bytes, 16), 0x4E4F534Au);
    f.doc = json::parse(bytes.substr(20, json_length));
    const size_t bin_at = 20 + json_length;
    EXPECT_EQ(u32(bytes, bin_at) % 4, 0u);
    EXPECT_EQ(u32(bytes, bin_at + 4), 0x004E4942u);
    f.bin = bytes.substr(bin_at + 8, u32(bytes, bin_at));
  } else {
    f.doc = json::parse(bytes);
    const std::string uri = f.doc["buffers"][0]["uri"];
    const std::string prefix = "data:application/octet-stream;base64,";
    EXPECT_EQ(uri.substr(0, prefix.size()), prefix);
    f.bin = base64_decode(uri.substr(prefix.size()));
  }
  return f;
}

// Values of a tightly packed accessor of floats (or unsigned shorts, converted).
std::vector<double> values(const GltfFile& f, int accessor) {
  const json& a = f.doc["accessors"][accessor];
  const json& v = f.doc["bufferViews"][a["bufferView"].get<int>()];
  const size_t offset = v["byteOffset"];
  const size_t length = v["byteLength"];
  std::vector<double> out;
  if (a["componentType"] == 5126) {
    for (size_t i = 0; i < length; i += 4) {
      float x = 0;
      std::memcpy(&x, f.bin.data() + offset + i, 4);
      out.push_back(x);
    }
  } else {
    EXPECT_EQ(a["componentType"], 5123);
    for (size_t i = 0; i < length; i += 2) {
      std::uint16_t x = 0;
      std::memcpy(&x, f.bin.data() + offset + i, 2);
      out.push_back(x);
    }
  }
  return out;
}

GltfFile export_demo(GltfContainer container) {
  const auto bytes = gltf_file_bytes(demo_pair()[0].motion, container);
  EXPECT_TRUE(bytes.ok()) << bytes.error().what();
  return decode(*bytes, container);
}

// ---- The Khronos validator ------------------------------------------------------------------

struct ValidatorRun {
  int exit_code = -1;
  json summary;
  std::string output;
};

// Why the validator cannot run here, or "" when it can.
std::string validator_missing() {
  const std::filesystem::path script(KOSEI_GLTF_VALIDATOR);
  if (!std::filesystem::exists(script)) return "missing " + script.string();
  if (!std::filesystem::exists(script.parent_path() / "node_modules" / "gltf-validator"))
    return "gltf-validator is not installed in " + script.parent_path().string();
  if (std::system("command -v node >/dev/null 2>&1") != 0) return "node is not installed";
  return {};
}

// Skips (developer machine) or fails (CI) the current test when the validator cannot run.
#define KOSEI_REQUIRE_VALIDATOR()                                    \
  do {                                                               \
    if (const std::string why = validator_missing(); !why.empty()) { \
      if (::kosei::testing::in_ci()) FAIL() << why;                  \
      GTEST_SKIP() << why;                                           \
    }                                                                \
  } while (0)

ValidatorRun validate(const std::string& path) {
  const std::string command =
      "node '" + std::string(KOSEI_GLTF_VALIDATOR) + "' '" + path + "' 2>&1";
  ValidatorRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const size_t brace = r.output.find('{');
  if (brace != std::string::npos)
    r.summary = json::parse(r.output.substr(brace), nullptr, /*allow_exceptions=*/false);
  return r;
}

// Exports `motion` to `path`, validates it and expects zero errors and zero warnings.
void expect_valid_export(const Motion& motion, const std::string& path) {
  const Status saved = save_gltf(motion, path);
  ASSERT_TRUE(saved.ok()) << saved.error().what();
  const ValidatorRun r = validate(path);
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_EQ(r.summary["numErrors"], 0) << r.output;
  EXPECT_EQ(r.summary["numWarnings"], 0) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::cout << std::filesystem::path(path).filename().string() << ": " << r.summary["numErrors"]
            << " errors, " << r.summary["numWarnings"] << " warnings, " << r.summary["numInfos"]
            << " infos, " << r.summary["numHints"] << " hints\n";
}

// ---- Tests ----------------------------------------------------------------------------------

TEST(GltfExport, RefusesInvalidMotionsAndUnits) {
  Motion broken = demo_pair()[0].motion;
  broken.rotations[3] = Quat(2.0, 0.0, 0.0, 0.0);
  auto r = gltf_file_bytes(broken, GltfContainer::Glb);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("invalid motion"), std::string::npos) << r.error().what();

  Motion empty = demo_pair()[0].motion;
  empty.resize(0, false);
  r = gltf_file_bytes(empty, GltfContainer::Glb);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("without frames"), std::string::npos);

  for (double units : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    GltfExportOptions options;
    options.units_to_metres = units;
    EXPECT_FALSE(gltf_file_bytes(demo_pair()[0].motion, GltfContainer::Gltf, options).ok());
  }

  const auto dir = testing::temp_dir("gltf-export");
  const std::string path = (dir / "no-such-dir" / "a.glb").string();
  const Status saved = save_gltf(demo_pair()[0].motion, path);
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().file, path);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(GltfExport, InfersCentimetresFromTheStandingHeight) {
  const Motion& metres = demo_pair()[0].motion;
  EXPECT_EQ(gltf_units_to_metres(metres), 1.0);
  Motion centimetres = metres;
  for (Vec3& o : centimetres.skeleton.offsets) o *= 100.0;
  for (auto& site : centimetres.skeleton.end_sites)
    if (site) *site *= 100.0;
  for (Vec3& p : centimetres.root_positions) p *= 100.0;
  EXPECT_EQ(gltf_units_to_metres(centimetres), 0.01);

  for (const std::string& path : testing::shared_bvh_files()) {
    const auto m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    const bool bandai = path.find("bandai") != std::string::npos;
    EXPECT_EQ(gltf_units_to_metres(*m), bandai ? 0.01 : 1.0) << path;
  }
}

TEST(GltfExport, WritesTheSkeletonAsNodesWithFirstFramePose) {
  const Motion& m = demo_pair()[0].motion;
  const GltfFile f = export_demo(GltfContainer::Glb);
  EXPECT_EQ(f.doc["asset"]["version"], "2.0");
  EXPECT_EQ(f.doc["asset"]["generator"], "kosei");
  const json& nodes = f.doc["nodes"];
  const int joints = m.joint_count();
  for (int j = 0; j < joints; ++j) {
    const json& n = nodes[j];
    EXPECT_EQ(n["name"], m.skeleton.names[j]);
    const Vec3 t(n["translation"][0], n["translation"][1], n["translation"][2]);
    EXPECT_LT((t - m.local_translation(0, j)).norm(), 1e-12) << m.skeleton.names[j];
    const Quat q(n["rotation"][3], n["rotation"][0], n["rotation"][1], n["rotation"][2]);
    EXPECT_LT(quat_angle_between(q, m.rotation(0, j)), 1e-9);
    for (const json& c : n.value("children", json::array())) {
      const int child = c;
      if (child < joints) {
        EXPECT_EQ(m.skeleton.parents[child], j);
      } else {
        ASSERT_TRUE(m.skeleton.end_sites[j].has_value());
        EXPECT_EQ(nodes[child]["name"], m.skeleton.names[j] + "_end");
      }
    }
  }
  for (int j = 1; j < joints; ++j) {
    int parents = 0;
    for (int p = 0; p < joints; ++p)
      for (const json& c : nodes[p].value("children", json::array())) parents += c == j;
    EXPECT_EQ(parents, 1) << m.skeleton.names[j];
  }
  const int body = static_cast<int>(nodes.size()) - 1;
  EXPECT_EQ(nodes[body]["mesh"], 0);
  EXPECT_EQ(nodes[body]["skin"], 0);
  EXPECT_FALSE(nodes[body].contains("translation"));
  EXPECT_EQ(f.doc["scenes"][0]["nodes"], json::array({0, body}));
  EXPECT_EQ(f.doc["skins"][0]["joints"].size(), static_cast<size_t>(joints));
}

TEST(GltfExport, AnimatesEveryJointWithContinuousQuaternionsAndIncreasingTimes) {
  const Motion& m = demo_pair()[0].motion;
  const GltfFile f = export_demo(GltfContainer::Glb);
  const json& anim = f.doc["animations"][0];
  std::vector<int> rotation_channels(m.joint_count(), 0), translation_channels(m.joint_count(), 0);
  for (const json& ch : anim["channels"]) {
    const json& sampler = anim["samplers"][ch["sampler"].get<int>()];
    EXPECT_EQ(sampler["interpolation"], "LINEAR");
    const int node = ch["target"]["node"];
    ASSERT_LT(node, m.joint_count());
    const std::vector<double> times = values(f, sampler["input"]);
    ASSERT_EQ(times.size(), static_cast<size_t>(m.frame_count));
    for (int k = 0; k < m.frame_count; ++k) {
      EXPECT_EQ(times[k], static_cast<float>(k * m.frame_time));
      if (k > 0) {
        ASSERT_GT(times[k], times[k - 1]);
      }
    }
    const json& input = f.doc["accessors"][sampler["input"].get<int>()];
    EXPECT_EQ(input["min"][0], times.front());
    EXPECT_EQ(input["max"][0], times.back());
    const std::vector<double> out = values(f, sampler["output"]);
    if (ch["target"]["path"] == "rotation") {
      ++rotation_channels[node];
      for (int k = 0; k < m.frame_count; ++k) {
        const Quat q(out[4 * k + 3], out[4 * k], out[4 * k + 1], out[4 * k + 2]);
        EXPECT_LT(quat_angle_between(q, m.rotation(k, node)), 1e-6);
        if (k > 0) {
          const Quat prev(out[4 * k - 1], out[4 * k - 4], out[4 * k - 3], out[4 * k - 2]);
          EXPECT_GE(quat_dot(q, prev), 0.0) << "sign flip at key " << k;
        }
      }
    } else {
      ASSERT_EQ(ch["target"]["path"], "translation");
      ++translation_channels[node];
      for (int k = 0; k < m.frame_count; ++k)
        EXPECT_LT((Vec3(out[3 * k], out[3 * k + 1], out[3 * k + 2]) - m.root_positions[k]).norm(),
                  1e-6);
    }
  }
  for (int j = 0; j < m.joint_count(); ++j) {
    EXPECT_EQ(rotation_channels[j], 1) << m.skeleton.names[j];
    EXPECT_EQ(translation_channels[j], j == 0 ? 1 : 0) << m.skeleton.names[j];
  }
}

// Motions may store q and -q on alternate frames (the same rotation); linear interpolation of
// such keys would swing the long way round, so the exporter flips them onto one hemisphere.
TEST(GltfExport, MakesQuaternionSignsContinuous) {
  Motion m = demo_pair()[0].motion;
  for (int f = 1; f < m.frame_count; f += 2)
    for (Quat& q : m.pose(f)) q = Quat(-q.coeffs());
  const auto bytes = gltf_file_bytes(m, GltfContainer::Glb);
  ASSERT_TRUE(bytes.ok()) << bytes.error().what();
  const GltfFile f = decode(*bytes, GltfContainer::Glb);
  const json& anim = f.doc["animations"][0];
  int rotations = 0;
  for (const json& ch : anim["channels"]) {
    if (ch["target"]["path"] != "rotation") continue;
    ++rotations;
    const std::vector<double> q = values(f, anim["samplers"][ch["sampler"].get<int>()]["output"]);
    for (size_t k = 4; k < q.size(); k += 4) {
      const double dot =
          q[k] * q[k - 4] + q[k + 1] * q[k - 3] + q[k + 2] * q[k - 2] + q[k + 3] * q[k - 1];
      ASSERT_GE(dot, 0.0) << "node " << ch["target"]["node"] << " key " << k / 4;
    }
  }
  EXPECT_EQ(rotations, m.joint_count());
}

TEST(GltfExport, AlignsBufferViewsAndBoundsPositions) {
  for (GltfContainer c : {GltfContainer::Glb, GltfContainer::Gltf}) {
    const GltfFile f = export_demo(c);
    EXPECT_EQ(f.doc["buffers"][0]["byteLength"], f.bin.size());
    for (const json& v : f.doc["bufferViews"]) {
      EXPECT_EQ(v["byteOffset"].get<size_t>() % 4, 0u);
      EXPECT_LE(v["byteOffset"].get<size_t>() + v["byteLength"].get<size_t>(), f.bin.size());
    }
    const json& primitive = f.doc["meshes"][0]["primitives"][0];
    const int position = primitive["attributes"]["POSITION"];
    const std::vector<double> p = values(f, position);
    const json& a = f.doc["accessors"][position];
    for (int c3 = 0; c3 < 3; ++c3) {
      double lo = p[c3], hi = p[c3];
      for (size_t i = c3; i < p.size(); i += 3) lo = std::min(lo, p[i]), hi = std::max(hi, p[i]);
      EXPECT_EQ(a["min"][c3], lo);
      EXPECT_EQ(a["max"][c3], hi);
    }
  }
}

TEST(GltfExport, GltfAndGlbHoldTheSameDocumentAndBuffer) {
  GltfFile glb = export_demo(GltfContainer::Glb);
  GltfFile text = export_demo(GltfContainer::Gltf);
  EXPECT_EQ(glb.bin, text.bin);
  text.doc["buffers"][0].erase("uri");
  EXPECT_EQ(glb.doc, text.doc);
}

// Skinning the exported mesh with the motion's pose at any frame carries each bone's box along
// with the joints: the end of a box keeps its distance to the joint it points at. This holds only
// when the inverse bind matrices match the bind pose the mesh was built in.
TEST(GltfExport, SkinnedBodyFollowsTheSkeleton) {
  const Motion& m = demo_pair()[0].motion;
  const GltfFile f = export_demo(GltfContainer::Glb);
  const json& attributes = f.doc["meshes"][0]["primitives"][0]["attributes"];
  const std::vector<double> pos = values(f, attributes["POSITION"]);
  const std::vector<double> joints = values(f, attributes["JOINTS_0"]);
  const std::vector<double> weights = values(f, attributes["WEIGHTS_0"]);
  const std::vector<double> ibm = values(f, f.doc["skins"][0]["inverseBindMatrices"]);
  const size_t vertices = pos.size() / 3;
  ASSERT_EQ(joints.size(), 4 * vertices);
  for (size_t v = 0; v < vertices; ++v) {
    EXPECT_EQ(weights[4 * v], 1.0);
    EXPECT_EQ(joints[4 * v + 1] + joints[4 * v + 2] + joints[4 * v + 3], 0.0);
    EXPECT_LT(joints[4 * v], m.joint_count());
  }
  // Bind pose: identity rotations with the first frame's translations.
  Motion rest = m;
  for (Quat& q : rest.rotations) q = Quat::Identity();
  const auto bind = world_positions(rest, 0);
  for (int frame : {0, m.frame_count / 2, m.frame_count - 1}) {
    std::vector<Transform> xf;
    world_transforms(m, frame, xf);
    std::vector<Vec3> skinned(vertices);
    for (size_t v = 0; v < vertices; ++v) {
      const int j = static_cast<int>(joints[4 * v]);
      Eigen::Matrix4d inverse_bind;
      for (int k = 0; k < 16; ++k) inverse_bind(k % 4, k / 4) = ibm[16 * j + k];
      const Eigen::Affine3d world = Eigen::Translation3d(xf[j].translation) * xf[j].rotation;
      const Eigen::Vector4d p(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0);
      skinned[v] = (world.matrix() * inverse_bind * p).head<3>();
    }
    for (int c = 1; c < m.joint_count(); ++c) {
      const int p = m.skeleton.parents[c];
      double bind_gap = std::numeric_limits<double>::infinity();
      double posed_gap = bind_gap;
      for (size_t v = 0; v < vertices; ++v) {
        if (static_cast<int>(joints[4 * v]) != p) continue;
        const Vec3 at_bind(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
        bind_gap = std::min(bind_gap, (at_bind - bind[c]).norm());
        posed_gap = std::min(posed_gap, (skinned[v] - xf[c].translation).norm());
      }
      ASSERT_TRUE(std::isfinite(bind_gap)) << "no box from the parent of " << m.skeleton.names[c];
      EXPECT_NEAR(posed_gap, bind_gap, 1e-5) << m.skeleton.names[c] << " at frame " << frame;
    }
  }
}

TEST(BodyMesh, OneOutwardBoxPerBoneTipAndBareLeaf) {
  BodyMeshInput in;
  in.parents = {-1, 0, 1, 0, 0};
  in.positions = {Vec3(0, 1, 0), Vec3(0, 1.5, 0), Vec3(0, 2, 0), Vec3(0.3, 1, 0), Vec3(0, 1, 0)};
  in.tips = {std::nullopt, std::nullopt, Vec3(0, 2.2, 0), std::nullopt, std::nullopt};
  in.bone_from_parent = {true, true, true, false, true};
  const BodyMesh mesh = make_body_mesh(in);
  // Bones 0->1 and 1->2, the tip of 2, and a cube on the bare leaf 3; no bone 0->3 (animated
  // translation) and none 0->4 (zero length); joint 4 is a bare leaf too, so it gets a cube.
  ASSERT_EQ(mesh.vertex_count(), 5 * 24);
  ASSERT_EQ(mesh.indices.size(), 5u * 36u);
  EXPECT_EQ(std::count(mesh.joints.begin(), mesh.joints.end(), 0), 24);
  EXPECT_EQ(std::count(mesh.joints.begin(), mesh.joints.end(), 1), 24);
  EXPECT_EQ(std::count(mesh.joints.begin(), mesh.joints.end(), 2), 24);
  EXPECT_EQ(std::count(mesh.joints.begin(), mesh.joints.end(), 3), 24);
  EXPECT_EQ(std::count(mesh.joints.begin(), mesh.joints.end(), 4), 24);
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec3& a = mesh.positions[mesh.indices[t]];
    const Vec3& b = mesh.positions[mesh.indices[t + 1]];
    const Vec3& c = mesh.positions[mesh.indices[t + 2]];
    const Vec3& n = mesh.normals[mesh.indices[t]];
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_GT((b - a).cross(c - a).dot(n), 0.0) << "triangle " << t / 3 << " is wound inwards";
    EXPECT_EQ(mesh.joints[mesh.indices[t]], mesh.joints[mesh.indices[t + 2]]);
  }
  // Each box is convex, so all its vertices lie behind each of its face planes.
  for (size_t box = 0; box < 5; ++box)
    for (size_t face = 0; face < 6; ++face) {
      const size_t v0 = box * 24 + face * 4;
      for (size_t v = box * 24; v < box * 24 + 24; ++v)
        EXPECT_LE((mesh.positions[v] - mesh.positions[v0]).dot(mesh.normals[v0]), 1e-12);
    }
  EXPECT_EQ(make_body_mesh(BodyMeshInput{}).vertex_count(), 0);
}

TEST(GltfExport, KeyTimesStayStrictlyIncreasingOnLongClips) {
  Motion m;
  m.skeleton.add_joint("root", -1, Vec3::Zero(), {});
  m.frame_time = 1.0 / 120.0;
  m.resize(120 * 60 * 45, false);  // 45 minutes
  const auto bytes = gltf_file_bytes(m, GltfContainer::Glb);
  ASSERT_TRUE(bytes.ok()) << bytes.error().what();
  const GltfFile f = decode(*bytes, GltfContainer::Glb);
  const std::vector<double> times = values(f, f.doc["animations"][0]["samplers"][0]["input"]);
  ASSERT_EQ(times.size(), static_cast<size_t>(m.frame_count));
  for (size_t k = 1; k < times.size(); ++k) ASSERT_GT(times[k], times[k - 1]) << k;
}

TEST(GltfValidator, ReportsErrorsInABrokenFile) {
  KOSEI_REQUIRE_VALIDATOR();
  const auto dir = testing::temp_dir("gltf-validator");
  const std::string path = (dir / "broken.gltf").string();
  std::ofstream(path) << R"({"asset":{"version":"2.0"},"nodes":[{"mesh":5}]})";
  const ValidatorRun r = validate(path);
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_GT(r.summary["numErrors"].get<int>(), 0);
  EXPECT_EQ(r.exit_code, 1);
}

TEST(GltfValidator, AcceptsTheDemoPairAsGlbAndGltf) {
  KOSEI_REQUIRE_VALIDATOR();
  const auto dir = testing::temp_dir("gltf-validator");
  for (const DemoPerformer& p : demo_pair())
    for (const char* ext : {".glb", ".gltf"})
      expect_valid_export(p.motion, (dir / (p.name + ext)).string());
}

TEST(GltfValidator, AcceptsEverySharedBvhFileAsGlbAndGltf) {
  KOSEI_REQUIRE_VALIDATOR();
  const auto files = testing::shared_bvh_files();
  if (files.empty()) {
    if (testing::in_ci()) FAIL() << "no shared BVH files";
    GTEST_SKIP() << "no shared BVH files";
  }
  const auto dir = testing::temp_dir("gltf-validator");
  for (const std::string& path : files) {
    const auto m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    const std::string stem = std::filesystem::path(path).stem().string();
    for (const char* ext : {".glb", ".gltf"})
      expect_valid_export(*m, (dir / (stem + ext)).string());
  }
}

TEST(GltfValidator, SalsaExportSummaryTimeAndSize) {
  KOSEI_REQUIRE_VALIDATOR();
  const std::string path = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const auto m = load_bvh(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  const auto dir = testing::temp_dir("gltf-validator");
  const std::string out = (dir / "salsa.glb").string();
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(save_gltf(*m, out).ok());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const ValidatorRun r = validate(out);
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_EQ(r.summary["numErrors"], 0);
  EXPECT_EQ(r.summary["numWarnings"], 0);
  std::cout << "salsa.glb: " << std::filesystem::file_size(out) << " bytes, exported in " << ms
            << " ms; validator: " << r.summary["numErrors"] << " errors, "
            << r.summary["numWarnings"] << " warnings, " << r.summary["numInfos"] << " infos, "
            << r.summary["numHints"] << " hints\n";
  for (const json& issue : r.summary["issues"])
    std::cout << "  " << issue["severity"].get<std::string>() << " "
              << issue["code"].get<std::string>() << " " << issue["pointer"].get<std::string>()
              << "\n";
}

}  // namespace
}  // namespace kosei
