// cli/large_pages.cpp — the `ccm` program's global operator new: fresh memory is mapped in large
// pieces (docs/threads.md#memory-and-page-faults); and the malloc thresholds that keep freed
// blocks for reuse (keep_freed_blocks_for_reuse).
//
// Why: a run touches tens of megabytes of fresh memory once (LSD's scaled image and seed list,
// the coverage's lists, the pictures), and on Linux each 4 KiB page costs a fault
// on first touch, which was about a quarter of a 4-megapixel run on a virtual machine. Two
// kinds of advice to the kernel cut that down:
// - blocks of 2 MiB and more are marked for transparent huge pages (madvise MADV_HUGEPAGE): a
//   2 MiB region faults once, and its TLB entry covers 512 times as much;
// - memory that is surely fresh (what the heap grows by, and blocks of 128 KiB and more, which
//   malloc usually maps on their own) is faulted in by one call (MADV_POPULATE_WRITE) instead
//   of a fault per page: the kernel does the same work without a trap for every 4 KiB, which
//   on a virtual machine is most of a fault's cost.
// The outputs do not change: this decides only how and when memory is mapped. Memory a block
// reserves but never uses is now resident too, which raises the peak a little (docs/threads.md).
//
// Only the command-line program does this; the library allocates through whatever operator new
// the program it is linked into has. Elsewhere (other systems, sanitizer builds, whose runtimes
// bring their own allocator and checks) this file defines nothing and the standard operator new
// is used.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"
#include "cli/sanitized.hpp"

#include <cstddef>

#if defined(__GLIBC__) && !defined(CCM_SANITIZED)
#include <malloc.h>
#endif

// glibc maps a block of its mmap threshold or more on its own and unmaps it when it is freed,
// and gives the top of the heap back beyond its trim threshold: the pages go back to the system,
// and the next stage faults fresh ones in. Its first threshold is 128 KiB, raised to the size of
// the largest mapped block freed so far (and the trim threshold to twice that): so the first
// large blocks of a run, LSD's, were mapped and unmapped, and the triangulation and the merge
// after it faulted in about 290 fresh pages on brick (512 x 512), 6 with the fixed thresholds
// here. Every block under 4 MiB now comes from the heap and stays there when freed (the trim
// threshold, 8 MiB, is where release_free_memory in cmd_run.cpp trims too): brick's whole run
// faults 1,441 pages instead of 1,607, and peaks at 8.5 MB instead of 7.9. A larger block keeps
// a mapping of its own, so that its pages go back as soon as it is freed: with 32 MiB, the
// colour JPEG of eveningglow peaked at 54.8 MB instead of 40.9 (stb_image's buffers stayed in
// the heap); with 4 MiB at 42.3, and the 8192 x 8192 photo at 441.7 MB instead of 438.4.
void ccm::cli::keep_freed_blocks_for_reuse() {
#if defined(__GLIBC__) && !defined(CCM_SANITIZED)
    constexpr int kKeptBelow = 4 << 20;
    mallopt(M_MMAP_THRESHOLD, kKeptBelow);
    mallopt(M_TRIM_THRESHOLD, 2 * kKeptBelow);
#endif
}

#if defined(__linux__) && !defined(CCM_SANITIZED)

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>
#include <unistd.h>

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;  // x86-64 and aarch64 (4 KiB base pages)

// Asks for huge pages in the pages of [p, p + size). The kernel then backs every 2 MiB-aligned
// stretch of them with a single huge page on its first touch. Advice only: when the kernel has
// huge pages off or none free, the pages are ordinary ones, as without this call.
void advise_huge_pages(void* p, std::size_t size) {
    const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(p) & ~(page - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + size + page - 1) & ~(page - 1);
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// Takes the advice back from the pages wholly inside [p, p + size), a block being freed: malloc
// hands its room out again in small pieces, and once a trim has given those pages back, touching
// one of them would fault in a whole 2 MiB page. (The pages it shares with its neighbours keep
// theirs.)
void forget_huge_pages(void* p, std::size_t size) {
    const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + size) & ~(page - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_NOHUGEPAGE);
}

// Faults in the pages of [begin, end) that lie wholly inside it, in one call. Advice only: a
// kernel before Linux 5.14 does not know it (EINVAL) and the pages fault on first touch as
// before. The value is Linux's, for C libraries whose headers predate it.
#if defined(MADV_POPULATE_WRITE)
constexpr int kPopulateWrite = MADV_POPULATE_WRITE;
#else
constexpr int kPopulateWrite = 23;
#endif
void populate(std::uintptr_t begin, std::uintptr_t end) {
    const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    begin = (begin + page - 1) & ~(page - 1);
    end &= ~(page - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, kPopulateWrite);
}

// Blocks from this size on are populated when they are handed out: from 4 MiB on glibc maps them
// on their own (keep_freed_blocks_for_reuse), so their pages are fresh; a smaller one comes from
// the heap, where some of its pages may be fresh too (given back by a trim), and populating the
// pages already there costs only the call.
constexpr std::size_t kFreshBlock = std::size_t{128} << 10;

// The end of the heap when it was last looked at.
std::atomic<std::uintptr_t> heap_seen_end{0};

// Populates what the heap (malloc's sbrk arena) gained since it was last looked at: those pages
// are fresh. sbrk(0) only reads the current end. When the heap has shrunk (its top given back),
// the end is taken as it is and the growth from there is populated. Threads that race here at
// worst populate the same pages twice.
void populate_heap_growth() {
    const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(sbrk(0));
    if (end == heap_seen_end.load(std::memory_order_relaxed)) return;  // most calls: no write to share
    const std::uintptr_t seen = heap_seen_end.exchange(end, std::memory_order_relaxed);
    if (seen != 0 && end > seen) populate(seen, end);
}

}  // namespace

// The replaceable allocation function and its matching deallocation functions (the array and
// nothrow forms of the standard library call these). On failure, as the standard one: the
// new-handler while there is one, then std::bad_alloc (or, built without exceptions, abort).
void* operator new(std::size_t size) {
    if (size == 0) size = 1;
    for (;;) {
        if (void* p = std::malloc(size)) {
            if (size >= kHugePage) advise_huge_pages(p, size);
            if (size >= kFreshBlock)
                populate(reinterpret_cast<std::uintptr_t>(p), reinterpret_cast<std::uintptr_t>(p) + size);
            populate_heap_growth();
            return p;
        }
        const std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) {
#if defined(__cpp_exceptions)
            throw std::bad_alloc();
#else
            std::abort();
#endif
        }
        handler();
    }
}

void operator delete(void* p) noexcept { std::free(p); }
// The standard library's containers free through this one, with the block's size.
void operator delete(void* p, std::size_t size) noexcept {
    if (p != nullptr && size >= kHugePage) forget_huge_pages(p, size);
    std::free(p);
}

#endif
