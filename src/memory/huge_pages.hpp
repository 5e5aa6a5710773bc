// Large arrays backed by transparent huge pages (2 MiB) where the kernel
// offers them. The deposition touches its disc records and grid cells at
// random near the pile's surface and fills the packing once; with 4 KiB pages
// that is one page fault per 4 KiB on first touch and a TLB entry per 4 KiB.
// On a virtual machine a fault costs microseconds: at 10^6 discs the faults
// took a third of the deposition time (see docs/performance.md). Asking for
// huge pages (madvise MADV_HUGEPAGE, the way glibc's malloc.hugetlb tunable
// does) is only a hint: where THP is off or unsupported nothing changes, and
// the results never depend on it.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace pourpack::detail {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// Asks for huge pages over the 2 MiB-aligned part of [data, data + bytes).
/// Call it before the memory is first written; a no-op for small ranges.
void advise_huge_pages(const void* data, std::size_t bytes) noexcept;

/// Asks a thread of its own to fault in the pages of [data, data + bytes)
/// (madvise MADV_POPULATE_WRITE: page tables only, no byte changes, so it
/// may run while the caller writes there, and even after the range is
/// freed). The pour writes its arrays front to back at a few tens of MB a
/// second; on a virtual machine each first touch of a page costs about 2 ms
/// per MB, which the populating thread then pays on the other core. A hint:
/// without kernel support (Linux < 5.14) nothing happens; results never
/// depend on it.
void prefault_async(const void* data, std::size_t bytes) noexcept;

/// std::allocator, except that blocks of 2 MiB or more are 2 MiB-aligned and
/// advised as huge pages, so a growing std::vector stays on huge pages, and
/// faulted in ahead of use (prefault_async).
template <class T>
struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() noexcept = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) return std::allocator<T>{}.allocate(n);
        void* p = ::operator new(bytes, std::align_val_t{kHugePage});
        advise_huge_pages(p, bytes);
        prefault_async(p, bytes);
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < kHugePage) return std::allocator<T>{}.deallocate(p, n);
        ::operator delete(p, std::align_val_t{kHugePage});
    }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace pourpack::detail
