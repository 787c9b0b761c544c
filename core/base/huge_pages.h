// Transparent huge pages and prefaulting for large arrays written once, right after they are
// allocated.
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

// Maps the whole pages inside `bytes` writable before they are first written (Linux 5.14+:
// madvise MADV_POPULATE_WRITE), in one system call instead of one page fault per page. On the
// project's build machine (a virtual machine, where a fault costs microseconds) it cut the
// decomposition of the salsa pair (two 1.65 MB style arrays) from 12.4 to 8.9 ms. A hint like
// advise_huge_pages(): the contents are unchanged (fresh pages read as zero either way), and on
// other systems or older kernels it does nothing. Call it after advise_huge_pages() so that the
// whole huge pages are populated as huge pages.
void populate_pages(std::span<std::byte> bytes);

}  // namespace kosei
