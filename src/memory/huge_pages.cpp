#include "memory/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace pourpack::detail {

void advise_huge_pages(const void* data, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
    const std::uintptr_t last = (begin + bytes) & ~(std::uintptr_t{kHugePage} - 1);
    // Failure (no THP in this kernel, a range not from mmap) just leaves the
    // default pages: nothing to report.
    if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

}  // namespace pourpack::detail
