// Transparent huge pages for large arrays written once, right after they are allocated.
#pragma once

#include <cstddef>
#include <span>

namespace kosei {

// Asks the kernel to back the 2 MiB-aligned whole 2 MiB pages inside `bytes` with transparent
// huge pages (Linux: madvise MADV_HUGEPAGE), before they are first written: writing a fresh
// array then takes one page fault per 2 MiB instead of one per 4 KiB, which matters where a page
// fault is expensive (virtual machines: on the project's build machine writing 100 MB takes
// about 300 ms in 4 KiB pages and under 10 ms in huge pages). A hint: the contents are unchanged,
// pages already written keep their size, and it does nothing on other systems, when the kernel's
// mode is "never", or when `bytes` holds no whole aligned 2 MiB page.
void advise_huge_pages(std::span<std::byte> bytes);

}  // namespace kosei
