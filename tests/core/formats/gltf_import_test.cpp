// glTF import: round trips BVH -> glTF -> Motion on the demo pair and every shared file, the
// conversions kosei-cli convert performs, and hand-made documents for joint selection, time base,
// interpolation and errors.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "core/formats/gltf_export.h"
#include "core/formats/gltf_import.h"
#include "core/formats/motion_io.h"
#include "core/model/body_map.h"
#include "core/model/motion_height.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using nlohmann::json;
using testing::base64;

// ---- Round trips ----------------------------------------------------------------------------

struct RoundTripError {
  double position = 0.0;  // largest world joint / End Site distance, relative to the height
  double rotation = 0.0;  // largest local rotation difference, radians
};

// Compares `back` (imported, in metres) with `original` scaled by `scale`. Joints are matched by
// name; frame count, frame time, hierarchy and offsets must agree.
RoundTripError compare(const Motion& original, const Motion& back, double scale) {
  RoundTripError e;
  EXPECT_EQ(back.frame_count, original.frame_count);
  EXPECT_EQ(back.frame_time, original.frame_time);
  EXPECT_EQ(back.joint_count(), original.joint_count());
  if (back.frame_count != original.frame_count || back.joint_count() != original.joint_count())
    return {1e9, 1e9};
  const int joints = original.joint_count();
  std::vector<int> map(joints);
  for (int j = 0; j < joints; ++j) {
    map[j] = back.skeleton.find(original.skeleton.names[j]);
    EXPECT_GE(map[j], 0) << original.skeleton.names[j];
    if (map[j] < 0) return {1e9, 1e9};
    const int p = original.skeleton.parents[j];
    EXPECT_EQ(back.skeleton.parents[map[j]], p < 0 ? -1 : map[p]);
    EXPECT_EQ(back.skeleton.end_sites[map[j]].has_value(),
              original.skeleton.end_sites[j].has_value());
  }
  const double height = motion_height(original, find_body_map(original.skeleton)) * scale;
  for (int f = 0; f < original.frame_count; ++f) {
    const auto pa = world_positions(original, f), pb = world_positions(back, f);
    const auto ea = end_site_positions(original, f), eb = end_site_positions(back, f);
    for (int j = 0; j < joints; ++j) {
      e.position = std::max(e.position, (pa[j] * scale - pb[map[j]]).norm() / height);
      e.position = std::max(e.position, (ea[j] * scale - eb[map[j]]).norm() / height);
      e.rotation = std::max(e.rotation,
                            quat_angle_between(original.rotation(f, j), back.rotation(f, map[j])));
    }
  }
  return e;
}

// Exports `m` to DIR/STEM.EXT, imports it and checks the round trip; prints the errors.
void expect_round_trip(const Motion& m, const std::filesystem::path& dir, const std::string& stem) {
  const double scale = gltf_units_to_metres(m);
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string path = (dir / (stem + ext)).string();
    const Status saved = save_gltf(m, path);
    ASSERT_TRUE(saved.ok()) << saved.error().what();
    const auto back = load_gltf(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    const RoundTripError e = compare(m, *back, scale);
    std::cout << stem << ext << ": position error " << e.position << " of the height, rotation "
              << e.rotation << " rad\n";
    EXPECT_LT(e.position, 1e-5) << path;
    EXPECT_LT(e.rotation, 1e-5) << path;
    EXPECT_EQ(back->translations.empty(), m.translations.empty()) << path;
  }
}

std::vector<std::string> shared_files_or_skip() {
  auto files = testing::shared_bvh_files();
  if (files.empty() && testing::in_ci()) ADD_FAILURE() << "no shared BVH files";
  return files;
}

TEST(GltfImport, RoundTripsTheDemoPair) {
  const auto dir = testing::temp_dir("gltf-import");
  for (const DemoPerformer& p : testing::cached_demo_pair())
    expect_round_trip(p.motion, dir, p.name);
}

TEST(GltfImport, RoundTripsEverySharedBvhFile) {
  const auto files = shared_files_or_skip();
  if (files.empty()) GTEST_SKIP() << "no shared BVH files";
  const auto dir = testing::temp_dir("gltf-import");
  for (const std::string& path : files) {
    const auto m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    expect_round_trip(*m, dir, std::filesystem::path(path).stem().string());
  }
}

// What `kosei-cli convert A.bvh A.glb` and `convert A.glb B.bvh` do, through the library.
TEST(GltfImport, ConvertsBvhToGlbAndBackThroughMotionIo) {
  const auto files = shared_files_or_skip();
  if (files.empty()) GTEST_SKIP() << "no shared BVH files";
  const auto dir = testing::temp_dir("gltf-convert");
  for (const std::string& path : files) {
    const std::string stem = std::filesystem::path(path).stem().string();
    const auto original = load_motion(path);
    ASSERT_TRUE(original.ok()) << original.error().what();
    const std::string glb = (dir / (stem + ".glb")).string();
    const std::string bvh = (dir / (stem + ".bvh")).string();
    ASSERT_TRUE(save_motion(*original, glb, {path}).ok());
    const auto from_glb = load_motion(glb);
    ASSERT_TRUE(from_glb.ok()) << from_glb.error().what();
    const Status saved = save_motion(*from_glb, bvh, {glb});
    ASSERT_TRUE(saved.ok()) << saved.error().what();
    const auto again = load_motion(bvh);
    ASSERT_TRUE(again.ok()) << again.error().what();
    const RoundTripError e = compare(*original, *again, gltf_units_to_metres(*original));
    std::cout << stem << ".bvh -> .glb -> .bvh: position error " << e.position
              << " of the height, rotation " << e.rotation << " rad\n";
    EXPECT_LT(e.position, 1e-5) << path;
    EXPECT_LT(e.rotation, 1e-5) << path;
    // Channel layout: 6 channels on the root and on joints whose translation is animated.
    const Skeleton& s = again->skeleton;
    for (int j = 0; j < s.joint_count(); ++j) {
      const int source = original->skeleton.find(s.names[j]);
      const bool translated = j == 0 || original->skeleton.has_position_channels(source);
      EXPECT_EQ(s.channels[j].size(), translated ? 6u : 3u) << s.names[j];
      EXPECT_EQ(s.channels[j].back(), Channel::Yrotation);
    }
  }
}

TEST(GltfImport, MotionIoDispatchesGltfExtensionsCaseInsensitively) {
  const auto dir = testing::temp_dir("gltf-io");
  const Motion& m = testing::cached_demo_pair()[0].motion;
  for (const char* name : {"a.GLB", "b.Gltf"}) {
    const std::string path = (dir / name).string();
    const Status saved = save_motion(m, path);
    ASSERT_TRUE(saved.ok()) << saved.error().what();
    const auto back = load_motion(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_EQ(back->frame_count, m.frame_count);
  }
  const auto bad = load_motion((dir / "a.fbx").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("expected .bvh, .gltf or .glb"), std::string::npos);
}

// ---- Hand-made documents --------------------------------------------------------------------

// A glTF document under construction, with float accessors in one embedded buffer.
struct Doc {
  json j = {{"asset", {{"version", "2.0"}}}, {"nodes", json::array()}};
  std::string bin;

  int node(const std::string& name, json extra = json::object()) {
    extra["name"] = name;
    j["nodes"].push_back(extra);
    return static_cast<int>(j["nodes"].size()) - 1;
  }
  void child(int parent, int c) { j["nodes"][parent]["children"].push_back(c); }

  int floats(const std::vector<float>& v, const char* type) {
    const size_t offset = bin.size();
    bin.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
    j["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", v.size() * sizeof(float)}});
    const int components = std::string(type) == "SCALAR" ? 1 : std::string(type) == "VEC3" ? 3 : 4;
    json a = {{"bufferView", j["bufferViews"].size() - 1},
              {"componentType", 5126},
              {"count", v.size() / components},
              {"type", type}};
    if (components == 1) {
      a["min"] = {*std::min_element(v.begin(), v.end())};
      a["max"] = {*std::max_element(v.begin(), v.end())};
    }
    j["accessors"].push_back(a);
    return static_cast<int>(j["accessors"].size()) - 1;
  }

  // Adds a channel of the first animation.
  void channel(int node_index, const char* path, const std::vector<float>& times,
               const std::vector<float>& values, const char* interpolation = "LINEAR") {
    if (!j.contains("animations"))
      j["animations"] = {{{"samplers", json::array()}, {"channels", json::array()}}};
    json& anim = j["animations"][0];
    const char* type = std::string(path) == "rotation" ? "VEC4" : "VEC3";
    anim["samplers"].push_back({{"input", floats(times, "SCALAR")},
                                {"output", floats(values, type)},
                                {"interpolation", interpolation}});
    anim["channels"].push_back({{"sampler", anim["samplers"].size() - 1},
                                {"target", {{"node", node_index}, {"path", path}}}});
  }

  std::string text() const {
    json out = j;
    if (!bin.empty())
      out["buffers"] = {{{"byteLength", bin.size()},
                         {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
    return out.dump();
  }

  Result<Motion> parse() const { return parse_gltf(text(), "test.gltf"); }
};

std::vector<float> quat_keys(const std::vector<Quat>& qs) {
  std::vector<float> out;
  for (const Quat& q : qs)
    out.insert(out.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                           static_cast<float>(q.z()), static_cast<float>(q.w())});
  return out;
}

TEST(GltfImport, ReportsDocumentsWithoutAnimationOrJoints) {
  Doc none;
  none.node("a");
  auto r = none.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "test.gltf: no animation");

  Doc weights_only;
  const int n = weights_only.node("a");
  weights_only.channel(n, "translation", {0.0f}, {0, 0, 0});
  weights_only.j["animations"][0]["channels"][0]["target"]["path"] = "weights";
  r = weights_only.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "test.gltf: no skin or animated nodes");
}

TEST(GltfImport, ReportsParseErrorsAndMissingFilesWithTheFileName) {
  auto r = parse_gltf("{\"asset\": {\"version\": \"2.0\"", "broken.gltf");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, "broken.gltf");
  EXPECT_FALSE(r.error().message.empty());

  r = parse_gltf(std::string("glTF\x02\0\0\0garbage", 15), "broken.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, "broken.glb");

  const std::string missing = (testing::temp_dir("gltf-import") / "missing.glb").string();
  r = load_gltf(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, missing);
}

TEST(GltfImport, RejectsMalformedAccessorsWithoutCrashing) {
  Doc d;
  const int n = d.node("a");
  d.channel(n, "rotation", {0.0f, 1.0f}, quat_keys({Quat::Identity(), Quat::Identity()}));
  Doc too_long = d;
  too_long.j["accessors"][1]["count"] = 1000;  // the output does not fit its buffer view
  EXPECT_FALSE(too_long.parse().ok());
  Doc wrong_type = d;
  wrong_type.j["accessors"][1]["type"] = "VEC3";
  EXPECT_FALSE(wrong_type.parse().ok());
  Doc decreasing = d;
  const float times[] = {1.0f, 0.0f};
  std::memcpy(decreasing.bin.data(), times, sizeof times);
  auto r = decreasing.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("strictly increasing"), std::string::npos) << r.error().what();
  Doc unknown = d;
  unknown.j["animations"][0]["samplers"][0]["interpolation"] = "BEZIER";
  EXPECT_FALSE(unknown.parse().ok());
  EXPECT_TRUE(d.parse().ok());
}

TEST(GltfImport, RejectsNodeLoopsAndSharedChildren) {
  Doc loop;
  const int a = loop.node("a"), b = loop.node("b"), c = loop.node("c");
  loop.child(c, a);
  loop.child(a, b);
  loop.child(b, a);
  loop.channel(a, "rotation", {0.0f}, quat_keys({Quat::Identity()}));
  auto r = loop.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("two parents"), std::string::npos) << r.error().what();

  Doc cycle;
  const int x = cycle.node("x"), y = cycle.node("y");
  cycle.child(x, y);
  cycle.child(y, x);
  cycle.channel(x, "rotation", {0.0f}, quat_keys({Quat::Identity()}));
  r = cycle.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("loop"), std::string::npos) << r.error().what();
}

// Skin joints listed child first are reordered depth-first; joints without a channel keep their
// node's rest rotation; a translated non-root joint gets Motion::translations and 6 channels.
TEST(GltfImport, OrdersSkinJointsDepthFirstAndUsesRestTransforms) {
  Doc d;
  const int hand = d.node("hand", {{"translation", {0.0, 0.3, 0.0}}});
  const int arm = d.node("arm", {{"translation", {0.0, 0.5, 0.0}},
                                 {"rotation", {0.0, 0.0, std::sin(0.25), std::cos(0.25)}}});
  const int hips = d.node("hips", {{"translation", {0.0, 1.0, 0.0}}});
  const int tip = d.node("tip", {{"translation", {0.0, 0.1, 0.0}}});
  d.child(hips, arm);
  d.child(arm, hand);
  d.child(hand, tip);
  d.j["skins"] = {{{"joints", {hand, arm, hips}}}};
  d.j["scenes"] = {{{"nodes", {hips}}}};
  const Quat turn(Eigen::AngleAxisd(0.8, Vec3::UnitX()));
  d.channel(hips, "rotation", {0.0f, 0.5f, 1.0f},
            quat_keys({Quat::Identity(), turn, Quat::Identity()}));
  d.channel(hand, "translation", {0.0f, 0.5f, 1.0f}, {0, 0.3f, 0, 0, 0.4f, 0, 0, 0.5f, 0});
  const auto r = d.parse();
  ASSERT_TRUE(r.ok()) << r.error().what();
  const Motion& m = *r;
  ASSERT_EQ(m.joint_count(), 3);
  EXPECT_EQ(m.skeleton.names, (std::vector<std::string>{"hips", "arm", "hand"}));
  EXPECT_EQ(m.skeleton.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(m.frame_count, 3);
  EXPECT_DOUBLE_EQ(m.frame_time, 0.5);
  EXPECT_LT(quat_angle_between(m.rotation(1, 0), turn), 1e-6);
  EXPECT_LT(quat_angle_between(m.rotation(2, 1), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()))),
            1e-12);
  EXPECT_EQ(m.root_positions[1], Vec3(0.0, 1.0, 0.0));
  ASSERT_FALSE(m.translations.empty());
  EXPECT_NEAR(m.local_translation(1, 2).y(), 0.4, 1e-7);
  EXPECT_EQ(m.local_translation(1, 1), Vec3(0.0, 0.5, 0.0));
  ASSERT_TRUE(m.skeleton.end_sites[2].has_value());
  EXPECT_NEAR((*m.skeleton.end_sites[2] - Vec3(0.0, 0.1, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(m.skeleton.channels[0].size(), 6u);
  EXPECT_EQ(m.skeleton.channels[1].size(), 3u);
  EXPECT_EQ(m.skeleton.channels[2].size(), 6u);
}

// Without a skin the joints are the animated nodes plus the nodes between them and their common
// ancestor; the static transform above that ancestor (here a rotation and a 0.01 scale, as
// centimetre rigs often carry) is folded into the root.
TEST(GltfImport, WithoutSkinUsesTheAnimatedHierarchyAndFoldsTheTransformAbove) {
  Doc d;
  const double s45 = std::sin(kPi / 8), c45 = std::cos(kPi / 8);
  const int armature = d.node("Armature", {{"rotation", {0.0, s45, 0.0, c45}},
                                           {"scale", {0.01, 0.01, 0.01}},
                                           {"translation", {1.0, 0.0, 0.0}}});
  const int root = d.node("root", {{"translation", {0.0, 100.0, 0.0}}});
  const int spine = d.node("spine", {{"translation", {0.0, 20.0, 0.0}}});
  const int head = d.node("head", {{"translation", {0.0, 30.0, 0.0}}});
  const int prop = d.node("prop", {{"translation", {0.0, 0.0, 5.0}}});
  d.child(armature, root);
  d.child(armature, prop);
  d.child(root, spine);
  d.child(spine, head);
  d.channel(root, "rotation", {0.0f, 1.0f}, quat_keys({Quat::Identity(), Quat::Identity()}));
  d.channel(head, "rotation", {0.0f, 1.0f},
            quat_keys({Quat::Identity(), Quat(Eigen::AngleAxisd(1.0, Vec3::UnitX()))}));
  const auto r = d.parse();
  ASSERT_TRUE(r.ok()) << r.error().what();
  const Motion& m = *r;
  EXPECT_EQ(m.skeleton.names, (std::vector<std::string>{"root", "spine", "head"}));
  const Quat above(Eigen::AngleAxisd(kPi / 4, Vec3::UnitY()));
  EXPECT_LT((m.root_positions[0] - Vec3(1.0, 1.0, 0.0)).norm(), 1e-12);
  EXPECT_LT(quat_angle_between(m.rotation(0, 0), above), 1e-12);
  EXPECT_LT((m.skeleton.offsets[1] - Vec3(0.0, 0.2, 0.0)).norm(), 1e-12);
  const auto world = world_positions(m, 0);
  EXPECT_LT((world[2] - Vec3(1.0, 1.5, 0.0)).norm(), 1e-12);
}

TEST(GltfImport, MakesJointNamesNonEmptyUniqueAndSingleWords) {
  Doc d;
  const int root = d.node("left arm");
  const int b = d.node("");
  const int c = d.node("left arm");
  d.child(root, b);
  d.child(root, c);
  d.j["skins"] = {{{"joints", {root, b, c}}}};
  d.channel(root, "rotation", {0.0f}, quat_keys({Quat::Identity()}));
  const auto m = d.parse();
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->skeleton.names, (std::vector<std::string>{"left_arm", "node1", "left_arm_2"}));
}

TEST(GltfImport, RejectsScaledJoints) {
  Doc d;
  const int a = d.node("a", {{"scale", {2.0, 2.0, 2.0}}});
  d.channel(a, "rotation", {0.0f}, quat_keys({Quat::Identity()}));
  auto r = d.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("scale"), std::string::npos) << r.error().what();

  Doc animated;
  const int b = animated.node("b");
  animated.channel(b, "scale", {0.0f, 1.0f}, {1, 1, 1, 1, 3, 1});
  r = animated.parse();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("animated scale"), std::string::npos) << r.error().what();

  Doc unit;  // an animated scale that stays 1 is fine
  const int c = unit.node("c");
  unit.channel(c, "scale", {0.0f, 1.0f}, {1, 1, 1, 1, 1, 1});
  EXPECT_TRUE(unit.parse().ok());
}

TEST(GltfImport, DecomposesNodeMatrices) {
  Doc d;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  json matrix = json::array();
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      matrix.push_back(c < 3 ? (row < 3 ? r(row, c) : 0.0) : (row < 3 ? 0.5 * (row + 1) : 1.0));
  const int root = d.node("root");
  const int arm = d.node("arm", {{"matrix", matrix}});
  d.child(root, arm);
  d.channel(root, "rotation", {0.0f}, quat_keys({Quat::Identity()}));
  d.j["skins"] = {{{"joints", {root, arm}}}};
  const auto m = d.parse();
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_LT((m->skeleton.offsets[1] - Vec3(0.5, 1.0, 1.5)).norm(), 1e-12);
  EXPECT_LT(quat_angle_between(m->rotation(0, 1), Quat(r)), 1e-9);
}

TEST(GltfImport, UniformKeysGiveOneFramePerKeyAtTheSnappedRate) {
  Doc d;
  const int a = d.node("a");
  std::vector<float> times, xyz;
  for (int k = 0; k < 48; ++k) {
    times.push_back(static_cast<float>(k / 24.0 + 2.0));  // starts at 2 s
    xyz.insert(xyz.end(), {static_cast<float>(k), 0, 0});
  }
  d.channel(a, "translation", times, xyz);
  d.channel(a, "rotation", {2.0f, 3.0f}, quat_keys({Quat::Identity(), Quat::Identity()}));
  const auto m = d.parse();
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->frame_count, 48);
  EXPECT_EQ(m->frame_time, 1.0 / 24.0);
  for (int f = 0; f < 48; ++f) EXPECT_EQ(m->root_positions[f].x(), f);
}

TEST(GltfImport, StepHoldsEachKeyAndNonUniformKeysResampleAt30Hz) {
  Doc d;
  const int a = d.node("a");
  const Quat q1(Eigen::AngleAxisd(1.0, Vec3::UnitY()));
  d.channel(a, "rotation", {0.0f, 0.1f, 0.25f, 1.0f},
            quat_keys({Quat::Identity(), q1, Quat::Identity(), q1}), "STEP");
  d.channel(a, "translation", {0.0f, 0.1f, 0.25f, 1.0f}, {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0});
  const auto m = d.parse();
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->frame_count, 31);
  EXPECT_DOUBLE_EQ(m->frame_time, 1.0 / 30.0);
  for (int f = 0; f < m->frame_count; ++f) {
    const double t = f / 30.0;
    const Quat expected = t < 0.1f    ? Quat::Identity()
                          : t < 0.25f ? q1
                          : t < 1.0f  ? Quat::Identity()
                                      : q1;
    EXPECT_LT(quat_angle_between(m->rotation(f, 0), expected), 1e-6) << "frame " << f;
    const double x = t < 0.1    ? t / 0.1
                     : t < 0.25 ? 1.0 + (t - 0.1) / 0.15
                                : 2.0 + (t - 0.25) / 0.75;
    EXPECT_NEAR(m->root_positions[f].x(), x, 1e-5) << "frame " << f;
  }
}

// Found by fuzz/fuzz_gltf: three uneven key times spanning a day would be resampled into 2.6
// million frames (gigabytes); such key times are refused before anything is allocated.
TEST(GltfImport, RefusesKeyTimesTooSparseToResample) {
  Doc d;
  const int a = d.node("a");
  d.channel(a, "translation", {0.0f, 1.0f, 86400.0f}, {0, 0, 0, 1, 0, 0, 2, 0, 0});
  const auto m = d.parse();
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().what().find("too sparse to resample"), std::string::npos) << m.error().what();
}

// Hermite interpolation with the exact derivatives reproduces a cubic: x(t) = t^3.
TEST(GltfImport, SamplesCubicSplinesWithTheirTangents) {
  Doc d;
  const int a = d.node("a");
  const std::vector<float> times = {0.0f, 0.3f, 1.0f, 1.2f};
  std::vector<float> values;
  for (float t : times) {
    const float slope = 3 * t * t, x = t * t * t;
    values.insert(values.end(), {slope, 0, 0, x, 0, 0, slope, 0, 0});  // in, value, out
  }
  d.channel(a, "translation", times, values, "CUBICSPLINE");
  const auto m = d.parse();
  ASSERT_TRUE(m.ok()) << m.error().what();
  ASSERT_EQ(m->frame_count, 37);  // 1.2 s at 30 Hz
  for (int f = 0; f < m->frame_count; ++f) {
    const double t = f / 30.0;
    EXPECT_NEAR(m->root_positions[f].x(), t * t * t, 1e-5) << "frame " << f;
  }
}

TEST(GltfImport, AppliesSparseAccessorValues) {
  Doc d;
  const int a = d.node("a");
  d.channel(a, "translation", {0.0f, 1.0f, 2.0f}, {0, 0, 0, 0, 0, 0, 0, 0, 0});
  // Replace element 1 of the output accessor (index 1) by (4, 5, 6).
  const std::uint32_t index = 1;
  const size_t index_view = d.j["bufferViews"].size();
  d.j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", d.bin.size()}, {"byteLength", 4}});
  d.bin.append(reinterpret_cast<const char*>(&index), 4);
  const float value[] = {4, 5, 6};
  d.j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", d.bin.size()}, {"byteLength", 12}});
  d.bin.append(reinterpret_cast<const char*>(value), sizeof value);
  d.j["accessors"][1]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", index_view}, {"componentType", 5125}}},
      {"values", {{"bufferView", index_view + 1}}}};
  const auto m = d.parse();
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->root_positions[0], Vec3::Zero());
  EXPECT_EQ(m->root_positions[1], Vec3(4, 5, 6));
  EXPECT_EQ(m->root_positions[2], Vec3::Zero());
  d.j["accessors"][1]["sparse"]["count"] = 2;  // more than its buffer views hold
  EXPECT_FALSE(d.parse().ok());
}

TEST(GltfImport, LoadsExternalBuffersNextToTheFile) {
  Doc d;
  const int a = d.node("a");
  d.channel(a, "rotation", {0.0f, 1.0f}, quat_keys({Quat::Identity(), Quat::Identity()}));
  const auto dir = testing::temp_dir("gltf-import");
  json j = d.j;
  j["buffers"] = {{{"byteLength", d.bin.size()}, {"uri", "data.bin"}}};
  std::ofstream(dir / "data.bin", std::ios::binary) << d.bin;
  std::ofstream(dir / "external.gltf") << j.dump();
  const auto m = load_gltf((dir / "external.gltf").string());
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->frame_count, 2);
}

}  // namespace
}  // namespace kosei
