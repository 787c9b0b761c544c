// One-to-one matching of boundary times within a tolerance.
#include "core/study/boundary_agreement.h"

#include <gtest/gtest.h>

#include <vector>

namespace kosei {
namespace {

TEST(BoundaryAgreement, IdenticalSetsAgreeFully) {
  const std::vector<double> a = {0.5, 1.0, 2.0};
  const BoundaryAgreement m = match_boundaries(a, a, 0.0);
  EXPECT_EQ(m.matched, 3);
  EXPECT_DOUBLE_EQ(m.precision(), 1.0);
  EXPECT_DOUBLE_EQ(m.recall(), 1.0);
  EXPECT_DOUBLE_EQ(m.f1(), 1.0);
}

TEST(BoundaryAgreement, EachBoundaryMatchesAtMostOnce) {
  // Two found boundaries near one reference: one pair, one false boundary.
  const std::vector<double> found = {1.00, 1.04};
  const std::vector<double> reference = {1.02};
  const BoundaryAgreement m = match_boundaries(found, reference, 0.05);
  EXPECT_EQ(m.matched, 1);
  EXPECT_DOUBLE_EQ(m.precision(), 0.5);
  EXPECT_DOUBLE_EQ(m.recall(), 1.0);
  EXPECT_DOUBLE_EQ(m.f1(), 2.0 / 3.0);
}

TEST(BoundaryAgreement, TheToleranceIsInclusiveAndSymmetric) {
  const std::vector<double> a = {1.0, 3.0};
  const std::vector<double> b = {1.1, 2.9};
  EXPECT_EQ(match_boundaries(a, b, 0.1 + 1e-12).matched, 2);
  EXPECT_EQ(match_boundaries(b, a, 0.1 + 1e-12).matched, 2);
  EXPECT_EQ(match_boundaries(a, b, 0.09).matched, 0);
}

TEST(BoundaryAgreement, GreedyPairingIsOptimalOnALine) {
  // Pairing 1.0 with 1.04 first would leave 1.06 without a partner; the two-pointer matching
  // pairs 0.98-1.0 and 1.04-1.06 instead.
  const std::vector<double> found = {0.98, 1.04};
  const std::vector<double> reference = {1.0, 1.06};
  EXPECT_EQ(match_boundaries(found, reference, 0.03).matched, 2);
  // A shifted copy of many boundaries matches entirely.
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(0.2 * i);
    y.push_back(0.2 * i + 0.04);
  }
  EXPECT_EQ(match_boundaries(x, y, 0.05).matched, 50);
}

TEST(BoundaryAgreement, EmptySetsHaveNoFalseOrMissedBoundaries) {
  const std::vector<double> none;
  const std::vector<double> some = {1.0};
  EXPECT_DOUBLE_EQ(match_boundaries(none, none, 0.1).f1(), 1.0);
  const BoundaryAgreement missed = match_boundaries(none, some, 0.1);
  EXPECT_DOUBLE_EQ(missed.precision(), 1.0);
  EXPECT_DOUBLE_EQ(missed.recall(), 0.0);
  EXPECT_DOUBLE_EQ(missed.f1(), 0.0);
}

}  // namespace
}  // namespace kosei
