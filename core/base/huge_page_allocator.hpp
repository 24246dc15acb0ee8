// Large cv::Mat buffers on transparent huge pages. A first forward of the simplifier at 1024²
// touches about 250 MB of fresh blobs; on this project's VMs each 4 KiB page fault costs a
// hypervisor exit, and the faults were a third of `paint`'s wall time (docs/benchmarks.md,
// "The simplifier's first forward"). Buffers of at least kHugePageMinBytes are mapped with
// mmap and advised MADV_HUGEPAGE (one fault per 2 MiB where the kernel's THP mode is
// "madvise" or "always"); smaller ones go to OpenCV's own allocator. Data are unchanged either way.
//
// use_huge_pages_for_large_mats() installs it as OpenCV's default Mat allocator for the whole
// process (the app mains call it first thing); (false) puts OpenCV's own back, for comparison.
// Mats keep the allocator that made them, so either switch is safe at any time.
#pragma once

#include <cstddef>

namespace suiboku {

inline constexpr std::size_t kHugePageMinBytes = std::size_t{2} << 20;

void use_huge_pages_for_large_mats(bool on = true);

// Bytes currently held in huge-page-advised mappings by the allocator (for tests).
std::size_t huge_page_mapped_bytes();

}  // namespace suiboku
