#include "core/contacts/blend_contacts.h"

#include <gtest/gtest.h>

namespace kosei {
namespace {

// Flags of `frames` frames set on [first, last].
std::vector<std::uint8_t> flags_on(int frames, int first, int last) {
  std::vector<std::uint8_t> f(static_cast<size_t>(frames), 0);
  for (int i = first; i <= last; ++i) f[i] = 1;
  return f;
}

TEST(BlendContacts, FollowTheBoundaryMapPiecewiseLinearly) {
  // Performer 0: 101 frames, boundaries 0, 50, 100. The blend stretches the first segment to 100
  // frames and squeezes the second to 25: blend boundaries 0, 100, 125. All weight on performer 0.
  const std::vector<std::vector<std::uint8_t>> flags = {flags_on(101, 20, 30), flags_on(101, 0, 0)};
  const std::vector<int> frames = {0, 0, 50, 40, 100, 90};
  const std::vector<double> boundaries = {0, 100, 125};
  const std::vector<double> weights = {1, 0, 1, 0, 1, 0};
  const auto out = transfer_contact_flags(flags, frames, boundaries, weights, 2, 126);
  // Frame t of the first segment reads performer frame round(t / 2) (halves away from zero):
  // t = 39 reads 20, t = 61 reads 31, so the contact is [39, 60].
  EXPECT_EQ(out, flags_on(126, 39, 60));
  // A contact in the second segment: performer frames [60, 80] -> blend 100 + (f - 50) / 2.
  const std::vector<std::vector<std::uint8_t>> late = {flags_on(101, 60, 80), flags_on(91, 0, 0)};
  EXPECT_EQ(transfer_contact_flags(late, frames, boundaries, weights, 2, 126),
            flags_on(126, 105, 115));
}

TEST(BlendContacts, WeightedShareDecides) {
  // Three performers, identical timing (the identity map), contacts on different frames.
  const int n = 10;
  const std::vector<std::vector<std::uint8_t>> flags = {flags_on(n, 0, 5), flags_on(n, 3, 9),
                                                        flags_on(n, 4, 4)};
  const std::vector<int> frames = {0, 0, 0, 9, 9, 9};
  const std::vector<double> boundaries = {0, 9};
  // Weights 0.4, 0.4, 0.2: in contact where at least half the weight is.
  const std::vector<double> w = {0.4, 0.4, 0.2, 0.4, 0.4, 0.2};
  EXPECT_EQ(transfer_contact_flags(flags, frames, boundaries, w, 3, n), flags_on(n, 3, 5));
  // All on performer 1: its contacts.
  const std::vector<double> one = {0, 1, 0, 0, 1, 0};
  EXPECT_EQ(transfer_contact_flags(flags, frames, boundaries, one, 3, n), flags[1]);
  // Extrapolated weights are clamped: {1.5, -0.5, 0} counts as performer 0 alone.
  const std::vector<double> ex = {1.5, -0.5, 0, 1.5, -0.5, 0};
  EXPECT_EQ(transfer_contact_flags(flags, frames, boundaries, ex, 3, n), flags[0]);
}

TEST(BlendContacts, AnEqualBlendTakesTheContactsOfTheFirstPerformer) {
  // Two performers with the identity map, contacts on overlapping frames. Just above 0.5 the
  // blend has performer 0's contacts, just below performer 1's; exactly 0.5 is the limit from
  // above (the heaviest, first of equals), not the union of both.
  const int n = 10;
  const std::vector<std::vector<std::uint8_t>> flags = {flags_on(n, 0, 5), flags_on(n, 3, 9)};
  const std::vector<int> frames = {0, 0, 9, 9};
  const std::vector<double> boundaries = {0, 9};
  auto at = [&](double w) {
    const std::vector<double> weights = {w, 1.0 - w, w, 1.0 - w};
    return transfer_contact_flags(flags, frames, boundaries, weights, 2, n);
  };
  EXPECT_EQ(at(0.5 + 1e-9), flags[0]);
  EXPECT_EQ(at(0.5), flags[0]);
  EXPECT_EQ(at(0.5 - 1e-9), flags[1]);
}

TEST(BlendContacts, WeightsInterpolateAlongASegment) {
  // Performer 0 in contact everywhere, 1 nowhere; weights go from all-0 to all-1 across the
  // segment: in contact from the middle on (share >= 0.5).
  const int n = 11;
  const std::vector<std::vector<std::uint8_t>> flags = {flags_on(n, 0, n - 1), flags_on(n, 0, -1)};
  const std::vector<int> frames = {0, 0, 10, 10};
  const std::vector<double> boundaries = {0, 10};
  const std::vector<double> w = {0, 1, 1, 0};
  EXPECT_EQ(transfer_contact_flags(flags, frames, boundaries, w, 2, n), flags_on(n, 5, 10));
}

}  // namespace
}  // namespace kosei
