#include "core/base/huge_pages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace kosei {

void advise_huge_pages(std::span<std::byte> bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(bytes.data());
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes.size()) & ~(kHugePage - 1);
  // A failure (an old kernel, THP compiled out) leaves ordinary pages: nothing to report.
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)bytes;
#endif
}

void populate_pages(std::span<std::byte> bytes) {
#if defined(__linux__)
  // MADV_POPULATE_WRITE is 23 in Linux's uapi; older C libraries do not name it. An older kernel
  // refuses it with EINVAL, which leaves the pages to be faulted in as they are written.
  constexpr int kPopulateWrite = 23;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(bytes.data());
  const std::uintptr_t first = (begin + page - 1) & ~(page - 1);
  const std::uintptr_t last = (begin + bytes.size()) & ~(page - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, kPopulateWrite);
#else
  (void)bytes;
#endif
}

}  // namespace kosei
