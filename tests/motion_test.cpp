#include "core/motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_data.h"

namespace kosei {
namespace {

TEST(Motion, ValidationAcceptsRotationsWithin1e6OfUnitLength) {
  Motion m = testing::cached_demo_pair()[0].motion;
  ASSERT_EQ(validate_motion(m), "");
  const Quat q = m.rotations[5];
  for (double scale : {1.0 + 0.99e-6, 1.0 - 0.99e-6}) {
    m.rotations[5] = Quat(q.coeffs() * scale);
    EXPECT_EQ(validate_motion(m), "") << scale - 1.0;
  }
  for (double scale : {1.0 + 1.01e-6, 1.0 - 1.01e-6, 2.0}) {
    m.rotations[5] = Quat(q.coeffs() * scale);
    EXPECT_EQ(validate_motion(m), "non-unit rotation") << scale - 1.0;
  }
  m.rotations[5] = Quat(std::nan(""), 0.0, 0.0, 0.0);
  EXPECT_EQ(validate_motion(m), "non-unit rotation");
}

}  // namespace
}  // namespace kosei
