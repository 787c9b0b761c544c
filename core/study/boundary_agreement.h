// How well two sets of segment boundaries agree: the measure behind every stability figure of
// the segmentation (issue 12), e.g. a take's stop times analysed with two different partners.
#pragma once

#include <span>

namespace kosei {

// A one-to-one matching of `found` boundaries against `reference` boundaries.
struct BoundaryAgreement {
  int matched = 0;  // pairs within the tolerance, each boundary in at most one pair
  int found = 0;
  int reference = 0;
  // matched / found (1 when nothing was found: no false boundary).
  double precision() const { return found > 0 ? static_cast<double>(matched) / found : 1.0; }
  // matched / reference (1 when there is nothing to find).
  double recall() const { return reference > 0 ? static_cast<double>(matched) / reference : 1.0; }
  // 2 matched / (found + reference): the harmonic mean of both; 1 when both are empty.
  double f1() const { return found + reference > 0 ? 2.0 * matched / (found + reference) : 1.0; }
};

// The largest one-to-one matching of two sorted (non-decreasing) sets of boundary times in which
// matched times differ by at most `tolerance` (same units, >= 0). Two pointers: the earlier of
// two unmatched times that cannot pair is dropped, which is optimal on a line (an exchange
// argument: pairing the earliest compatible times never prevents a later pair).
BoundaryAgreement match_boundaries(std::span<const double> found, std::span<const double> reference,
                                   double tolerance);

}  // namespace kosei
