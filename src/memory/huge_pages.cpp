#include "memory/huge_pages.hpp"

#include <sys/mman.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <utility>

namespace pourpack::detail {

namespace {

// The populating thread's queue. Never destroyed (the thread is detached
// and may still run while the process exits), so it lives on the heap.
struct Prefaulter {
    std::mutex mutex;
    std::condition_variable wake;
    std::deque<std::pair<std::uintptr_t, std::size_t>> ranges;
    bool running = false;

    void serve() {
        for (;;) {
            std::pair<std::uintptr_t, std::size_t> r;
            {
                std::unique_lock lock(mutex);
                wake.wait(lock, [&] { return !ranges.empty(); });
                r = ranges.front();
                ranges.pop_front();
            }
#ifdef MADV_POPULATE_WRITE
            // In slices of 2 MiB, so that a range freed meanwhile costs
            // little: a failure (range gone, no kernel support) is ignored.
            constexpr std::size_t kSlice = std::size_t{2} << 20;
            for (std::size_t done = 0; done < r.second; done += kSlice) {
                const std::size_t k = r.second - done < kSlice ? r.second - done : kSlice;
                if (::madvise(reinterpret_cast<void*>(r.first + done), k, MADV_POPULATE_WRITE) != 0) break;
            }
#endif
        }
    }
};

Prefaulter& prefaulter() {
    static Prefaulter* const p = new Prefaulter;  // never freed, see above
    return *p;
}

}  // namespace

void prefault_async(const void* data, std::size_t bytes) noexcept {
#ifdef MADV_POPULATE_WRITE
    // Whole pages inside the range only: madvise needs an aligned start.
    constexpr std::uintptr_t kPage = 4096;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kPage - 1) & ~(kPage - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kPage - 1);
    if (last <= first || last - first < (std::uintptr_t{1} << 20)) return;  // small: not worth a thread
    try {
        Prefaulter& p = prefaulter();
        std::lock_guard lock(p.mutex);
        if (!p.running) {
            std::thread([&p] { p.serve(); }).detach();
            p.running = true;
        }
        p.ranges.emplace_back(first, last - first);
        p.wake.notify_one();
    } catch (...) {
        // No thread or no memory for the queue: the pages fault on first use.
    }
#else
    (void)data;
    (void)bytes;
#endif
}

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
