// BVH export: import -> export -> import reproduces the motion on every shared file, keeps each
// joint's channel layout, and writes Euler angles that are continuous from frame to frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "core/base/file_io.h"
#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// Vertical extent of the joints, the largest over all frames (max over frames of max y - min y).
double height(const Motion& m) {
  return testing::vertical_extent(m);
}

// Largest distance between corresponding world joint and End Site positions. Joints of `b` are
// matched to `a` by name (the exporter may reorder joints into depth-first order).
double max_world_error(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.joint_count(), b.joint_count());
  std::vector<int> map(a.joint_count());
  for (int j = 0; j < a.joint_count(); ++j) map[j] = b.skeleton.find(a.skeleton.names[j]);
  double worst = 0.0;
  for (int f = 0; f < std::min(a.frame_count, b.frame_count); ++f) {
    const auto pa = world_positions(a, f), pb = world_positions(b, f);
    const auto ea = end_site_positions(a, f), eb = end_site_positions(b, f);
    for (int j = 0; j < a.joint_count(); ++j) {
      if (map[j] < 0) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, (pa[j] - pb[map[j]]).norm());
      worst = std::max(worst, (ea[j] - eb[map[j]]).norm());
    }
  }
  return worst;
}

std::vector<std::string> shared_files_or_skip() {
  auto files = testing::shared_bvh_files();
  if (files.empty() && testing::in_ci()) ADD_FAILURE() << "no shared BVH files";
  return files;
}

TEST(BvhRoundTrip, ReproducesWorldPositionsOnEverySharedFile) {
  const auto files = shared_files_or_skip();
  if (files.empty()) GTEST_SKIP() << "no shared BVH files";
  for (const std::string& path : files) {
    const auto original = load_bvh(path);
    ASSERT_TRUE(original.ok()) << original.error().what();
    const auto again = parse_bvh(bvh_text(*original), "exported.bvh");
    ASSERT_TRUE(again.ok()) << again.error().what();
    EXPECT_EQ(again->frame_time, original->frame_time);
    EXPECT_EQ(again->translations.empty(), original->translations.empty());
    const double h = height(*original);
    const double error = max_world_error(*original, *again) / h;
    std::cout << std::filesystem::path(path).filename().string() << ": height " << h
              << ", round-trip max error " << error << " of the height\n";
    EXPECT_LT(error, 1e-6) << path;
  }
}

TEST(BvhRoundTrip, KeepsHierarchyChannelOrderAndPositionValues) {
  const auto files = shared_files_or_skip();
  if (files.empty()) GTEST_SKIP() << "no shared BVH files";
  for (const std::string& path : files) {
    const auto text = read_text_file(path);
    ASSERT_TRUE(text.ok()) << text.error().what();
    const auto in = parse_bvh_text(*text, path);
    ASSERT_TRUE(in.ok()) << in.error().what();
    const auto out = parse_bvh_text(bvh_text(*parse_bvh(*text, path)), "exported.bvh");
    ASSERT_TRUE(out.ok()) << out.error().what();
    const Skeleton &a = in->skeleton, &b = out->skeleton;
    EXPECT_EQ(a.names, b.names) << path;
    EXPECT_EQ(a.parents, b.parents) << path;
    EXPECT_EQ(a.channels, b.channels) << path;  // per joint, in the file's order
    EXPECT_EQ(a.offsets, b.offsets) << path;    // bit-exact: shortest round-trip numbers
    EXPECT_EQ(a.end_sites, b.end_sites) << path;
    EXPECT_EQ(out->frame_count, in->frame_count);
    ASSERT_EQ(out->values.size(), in->values.size());
    // Position channels come back bit for bit.
    size_t column = 0;
    for (int j = 0; j < a.joint_count(); ++j) {
      for (Channel c : a.channels[j]) {
        if (!channel_is_rotation(c)) {
          for (int f = 0; f < in->frame_count; ++f) {
            const size_t i = static_cast<size_t>(f) * in->channel_count + column;
            ASSERT_EQ(out->values[i], in->values[i]) << path << " frame " << f;
          }
        }
        ++column;
      }
    }
  }
}

// The largest change of any exported rotation channel between consecutive frames, in degrees.
double largest_angle_step(const BvhFile& file) {
  double worst = 0.0;
  size_t column = 0;
  for (int j = 0; j < file.skeleton.joint_count(); ++j) {
    for (Channel c : file.skeleton.channels[j]) {
      if (channel_is_rotation(c)) {
        for (int f = 1; f < file.frame_count; ++f) {
          const size_t i = static_cast<size_t>(f) * file.channel_count + column;
          worst = std::max(worst, std::abs(file.values[i] - file.values[i - file.channel_count]));
        }
      }
      ++column;
    }
  }
  return worst;
}

TEST(BvhRoundTrip, ExportedEulerAnglesNeverJumpMoreThanHalfATurn) {
  const auto files = shared_files_or_skip();
  if (files.empty()) GTEST_SKIP() << "no shared BVH files";
  for (const std::string& path : files) {
    const auto m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    const auto out = parse_bvh_text(bvh_text(*m), "exported.bvh");
    ASSERT_TRUE(out.ok()) << out.error().what();
    const double step = largest_angle_step(*out);
    std::cout << std::filesystem::path(path).filename().string() << ": largest exported angle step "
              << step << " degrees\n";
    EXPECT_LE(step, 180.0) << path;
  }
}

// A joint spinning 5 degrees per frame for 200 frames (1000 degrees) is written as 0, 5, 10, ...,
// 995 degrees, never wrapped back into [-180, 180].
TEST(BvhRoundTrip, ContinuousSpinIsWrittenUnwrapped) {
  Motion m;
  m.skeleton.add_joint("root", -1, Vec3::Zero(),
                       {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
  m.skeleton.add_joint("arm", 0, Vec3(1, 0, 0), {Channel::Yrotation, Channel::Zrotation});
  m.skeleton.end_sites[1] = Vec3(1, 0, 0);
  m.resize(200, false);
  for (int f = 0; f < m.frame_count; ++f) {
    m.rotation(f, 0) = quat_from_euler({Axis::Z, Axis::X, Axis::Y},
                                       {deg_to_rad(10), deg_to_rad(20), deg_to_rad(5.0 * f)}, 3);
    m.rotation(f, 1) = quat_axis_angle(Axis::Y, deg_to_rad(-7.0 * f));
  }
  const auto out = parse_bvh_text(bvh_text(m), "spin.bvh");
  ASSERT_TRUE(out.ok()) << out.error().what();
  for (int f = 0; f < m.frame_count; ++f) {
    const double* row = out->values.data() + static_cast<size_t>(f) * 5;
    EXPECT_NEAR(row[0], 10.0, 1e-9) << f;
    EXPECT_NEAR(row[1], 20.0, 1e-9) << f;
    EXPECT_NEAR(row[2], 5.0 * f, 1e-9) << f;
    EXPECT_NEAR(row[3], -7.0 * f, 1e-9) << f;
    EXPECT_NEAR(row[4], 0.0, 1e-9) << f;
  }
  const auto again = parse_bvh(bvh_text(m), "spin.bvh");
  EXPECT_LT(max_world_error(m, *again), 1e-12);
}

TEST(BvhRoundTrip, WritesTabsLfAndTheFrameTimeExactly) {
  Motion m;
  m.skeleton.add_joint(
      "root", -1, Vec3(0, 1, 0),
      {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Xrotation});
  m.skeleton.add_joint("tip", 0, Vec3(0, 0.1, 0), {});
  m.skeleton.end_sites[1] = Vec3(0, 0.05, 0);
  m.frame_time = 1.0 / 120.0;
  m.resize(2, false);
  m.root_positions[1] = Vec3(0.5, 1.25, -3e-7);
  const std::string text = bvh_text(m);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find("  "), std::string::npos);  // indentation is tabs, never spaces
  EXPECT_EQ(text,
            "HIERARCHY\n"
            "ROOT root\n"
            "{\n"
            "\tOFFSET 0 1 0\n"
            "\tCHANNELS 4 Xposition Yposition Zposition Xrotation\n"
            "\tJOINT tip\n"
            "\t{\n"
            "\t\tOFFSET 0 0.1 0\n"
            "\t\tCHANNELS 0\n"
            "\t\tEnd Site\n"
            "\t\t{\n"
            "\t\t\tOFFSET 0 0.05 0\n"
            "\t\t}\n"
            "\t}\n"
            "}\n"
            "MOTION\n"
            "Frames: 2\n"
            "Frame Time: 0.008333333333333333\n"
            "0 1 0 0\n"
            "0.5 1.25 -3e-07 0\n");
  const auto again = parse_bvh(text, "x.bvh");
  ASSERT_TRUE(again.ok()) << again.error().what();
  EXPECT_EQ(again->frame_time, 1.0 / 120.0);
  EXPECT_EQ(again->root_positions[1], m.root_positions[1]);
  m.frame_time = 0.011;  // not a standard rate: kept as it is
  EXPECT_EQ(parse_bvh(bvh_text(m), "x.bvh")->frame_time, 0.011);
}

TEST(BvhRoundTrip, LowerPrecisionStaysClose) {
  const std::string path = testing::shared_data("cmu-salsa/61_10_scaled.bvh");
  KOSEI_REQUIRE_FILE(path);
  const auto m = load_bvh(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  BvhWriteOptions options;
  options.precision = 6;
  const std::string short_text = bvh_text(*m, options);
  EXPECT_LT(short_text.size(), bvh_text(*m).size());
  const auto again = parse_bvh(short_text, "short.bvh");
  ASSERT_TRUE(again.ok()) << again.error().what();
  const double error = max_world_error(*m, *again) / height(*m);
  EXPECT_LT(error, 1e-4);
  EXPECT_GT(error, 1e-12);  // the option really changed the numbers
}

// Joint indices that are topologically sorted but not in pre-order (0: root, 1: a, 2: b, 3: child
// of a) are written depth-first; the channel columns follow the written order.
TEST(BvhRoundTrip, NonPreorderSkeletonIsWrittenDepthFirst) {
  Motion m;
  const std::vector<Channel> zxy = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  m.skeleton.add_joint("root", -1, Vec3::Zero(),
                       {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                        Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
  m.skeleton.add_joint("a", 0, Vec3(1, 0, 0), zxy);
  m.skeleton.add_joint("b", 0, Vec3(-1, 0, 0), zxy);
  m.skeleton.add_joint("a_child", 1, Vec3(0, 1, 0), zxy);
  m.skeleton.end_sites[3] = Vec3(0, 0.5, 0);
  m.resize(3, false);
  for (int f = 0; f < 3; ++f) {
    m.root_positions[f] = Vec3(f, 1, 2);
    for (int j = 0; j < 4; ++j)
      m.rotation(f, j) = quat_from_euler({Axis::X, Axis::Y, Axis::Z}, {0.1 * j, 0.2 * f, -0.3}, 3);
  }
  const auto again = parse_bvh(bvh_text(m), "order.bvh");
  ASSERT_TRUE(again.ok()) << again.error().what();
  EXPECT_EQ(again->skeleton.names, (std::vector<std::string>{"root", "a", "a_child", "b"}));
  EXPECT_LT(max_world_error(m, *again), 1e-12);
}

TEST(BvhRoundTrip, SaveBvhWritesALoadableFileAndRefusesInvalidMotions) {
  const std::string path = testing::shared_data("bandai-styles/dataset-2_walk_feminine_001.bvh");
  KOSEI_REQUIRE_FILE(path);
  const auto m = load_bvh(path);
  ASSERT_TRUE(m.ok()) << m.error().what();
  const auto dir = testing::temp_dir("bvh-save");
  const std::string out = (dir / "walk.bvh").string();
  ASSERT_TRUE(save_bvh(*m, out).ok());
  const auto again = load_bvh(out);
  ASSERT_TRUE(again.ok()) << again.error().what();
  EXPECT_LT(max_world_error(*m, *again) / height(*m), 1e-9);

  Motion bad = *m;
  bad.rotations[5] = Quat(2, 0, 0, 0);
  const std::string bad_path = (dir / "bad.bvh").string();
  const Status s = save_bvh(bad, bad_path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().what(), bad_path + ": cannot save an invalid motion: non-unit rotation");
  EXPECT_FALSE(std::filesystem::exists(bad_path));
}

}  // namespace
}  // namespace kosei
