#include "core/model/motion_height.h"

#include <gtest/gtest.h>

#include "core/demo/demo.h"
#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

TEST(MotionHeight, DemoPerformersHaveTheirBuiltInHeights) {
  const auto pair = generate_demo_pair();
  const double a = motion_height(pair[0].motion, find_body_map(pair[0].motion.skeleton));
  const double b = motion_height(pair[1].motion, find_body_map(pair[1].motion.skeleton));
  // A stands about 1.72 m with straight knees; dancing bends them a little.
  EXPECT_GT(a, 1.60);
  EXPECT_LT(a, 1.75);
  // B is built 9.5% taller.
  EXPECT_NEAR(b / a, 1.095, 0.03);
}

TEST(MotionHeight, RaisedArmsDoNotCount) {
  Skeleton s;
  s.add_joint("Hips", -1, Vec3(0, 1, 0), {});
  s.add_joint("Head", 0, Vec3(0, 0.7, 0), {});
  s.add_joint("LeftFoot", 0, Vec3(0.1, -1, 0), {});
  const int hand = s.add_joint("LeftHand", 0, Vec3(0.3, 0.2, 0), {});
  Motion m;
  m.skeleton = s;
  m.resize(10, false);
  // The arm points straight up in every frame: 1.2 m above the hips, above the head.
  for (int f = 0; f < 10; ++f) m.rotation(f, hand) = Quat::Identity();
  m.skeleton.offsets[hand] = Vec3(0.1, 1.2, 0);
  EXPECT_NEAR(motion_height(m, find_body_map(m.skeleton)), 1.7, 1e-12);
}

TEST(MotionHeight, SalsaDancersAreAbout118Tall) {
  for (const char* name : {"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"}) {
    const std::string path = testing::shared_data(name);
    KOSEI_REQUIRE_FILE(path);
    auto m = load_bvh(path);
    ASSERT_TRUE(m.ok()) << m.error().what();
    const double h = motion_height(*m, find_body_map(m->skeleton));
    EXPECT_GT(h, 1.10) << name;
    EXPECT_LT(h, 1.25) << name;
  }
}

}  // namespace
}  // namespace kosei
