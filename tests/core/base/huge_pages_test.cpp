#include "core/base/huge_pages.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <span>
#include <vector>

namespace kosei {
namespace {

TEST(HugePages, AdviceLeavesTheContentsAlone) {
  // 6 MiB (whole 2 MiB pages inside, wherever the array starts), a few bytes, and nothing.
  std::vector<double> big(std::size_t{6} << 17);
  for (std::size_t i = 0; i < big.size(); i += 1000) big[i] = static_cast<double>(i);
  advise_huge_pages(std::as_writable_bytes(std::span<double>(big)));
  for (std::size_t i = 0; i < big.size(); ++i)
    ASSERT_EQ(big[i], i % 1000 == 0 ? static_cast<double>(i) : 0.0) << i;
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = 0.5 * static_cast<double>(i);
  EXPECT_EQ(big.back(), 0.5 * static_cast<double>(big.size() - 1));
  std::vector<std::byte> small(10, std::byte{7});
  advise_huge_pages(small);
  EXPECT_EQ(small, std::vector<std::byte>(10, std::byte{7}));
  advise_huge_pages({});
}

}  // namespace
}  // namespace kosei
