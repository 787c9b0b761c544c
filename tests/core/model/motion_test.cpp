#include "core/model/motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/formats/bvh.h"
#include "core/model/body_map.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

bool same_bits(const Transform& a, const Transform& b) {
  return std::memcmp(a.rotation.coeffs().data(), b.rotation.coeffs().data(), 4 * sizeof(double)) ==
             0 &&
         std::memcmp(a.translation.data(), b.translation.data(), 3 * sizeof(double)) == 0;
}

TEST(Motion, WithAncestorsListsEveryAncestorOnceParentsFirst) {
  const Motion& m = testing::cached_demo_pair()[0].motion;
  const Skeleton& s = m.skeleton;
  const BodyMap map = find_body_map(s);
  const std::array<int, 3> joints = {map.joint(BodyPart::LeftHand), map.joint(BodyPart::LeftHand),
                                     map.joint(BodyPart::RightFoot)};
  const std::vector<int> chain = with_ancestors(s, joints);
  for (size_t k = 1; k < chain.size(); ++k) EXPECT_LT(chain[k - 1], chain[k]);
  for (int j : joints)
    for (int a = j; a >= 0; a = s.parents[a])
      EXPECT_NE(std::find(chain.begin(), chain.end(), a), chain.end()) << s.names[a];
  EXPECT_LT(chain.size(), static_cast<size_t>(s.joint_count()));
  EXPECT_TRUE(with_ancestors(s, std::vector<int>{}).empty());
}

TEST(Motion, ForwardKinematicsOfSomeJointsEqualsTheWholeSkeletonsBitForBit) {
  // The demo (rest offsets) and Bandai (animated joint translations) skeletons.
  std::vector<Motion> motions = {testing::cached_demo_pair()[1].motion};
  const std::string bandai = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  if (Result<Motion> b = load_bvh(bandai); b.ok()) motions.push_back(std::move(b.value()));
  for (const Motion& m : motions) {
    const BodyMap map = find_body_map(m.skeleton);
    const std::array<int, 2> hips = {map.chains[static_cast<int>(BodyPart::LeftFoot)].front(),
                                     map.chains[static_cast<int>(BodyPart::RightHand)].back()};
    const std::vector<int> chain = with_ancestors(m.skeleton, hips);
    std::vector<Transform> all, some;
    for (int f = 0; f < m.frame_count; f += 7) {
      world_transforms(m, f, all);
      world_transforms_of(m, f, chain, some);
      ASSERT_EQ(some.size(), all.size());
      for (int j : chain) ASSERT_TRUE(same_bits(some[j], all[j])) << m.skeleton.names[j] << f;
    }
  }
}

TEST(Motion, ValidationAcceptsRotationsWithin1e6OfUnitLength) {
  Motion m = testing::cached_demo_pair()[0].motion;
  ASSERT_EQ(problem_of(validate_motion(m)), "");
  const Quat q = m.rotations[5];
  for (double scale : {1.0 + 0.99e-6, 1.0 - 0.99e-6}) {
    m.rotations[5] = Quat(q.coeffs() * scale);
    EXPECT_EQ(problem_of(validate_motion(m)), "") << scale - 1.0;
  }
  for (double scale : {1.0 + 1.01e-6, 1.0 - 1.01e-6, 2.0}) {
    m.rotations[5] = Quat(q.coeffs() * scale);
    EXPECT_EQ(problem_of(validate_motion(m)), "non-unit rotation") << scale - 1.0;
  }
  m.rotations[5] = Quat(std::nan(""), 0.0, 0.0, 0.0);
  EXPECT_EQ(problem_of(validate_motion(m)), "non-unit rotation");
}

}  // namespace
}  // namespace kosei
