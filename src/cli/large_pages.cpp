// cli/large_pages.cpp — the `ccm` program's global operator new: blocks of 2 MiB and more are
// offered to the kernel for transparent huge pages (docs/threads.md#memory-and-page-faults).
//
// Why: a run touches tens of megabytes of fresh memory once (LSD's scaled image and seed list,
// the coverage's per-pixel arrays, the pictures), and on Linux each 4 KiB page costs a fault
// on first touch, which is about a quarter of a 4-megapixel run on a virtual machine. With
// madvise(MADV_HUGEPAGE) a 2 MiB region faults once, and its TLB entry covers 512 times as
// much. The outputs do not change: this decides only how memory is mapped.
//
// Only the command-line program does this; the library allocates through whatever operator new
// the program it is linked into has. Elsewhere (other systems, sanitizer builds, whose runtimes
// bring their own allocator and checks) this file defines nothing and the standard operator new
// is used.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/sanitized.hpp"

#include <cstddef>

#if defined(__linux__) && !defined(CCM_SANITIZED)

#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>
#include <unistd.h>

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;  // x86-64 and aarch64 (4 KiB base pages)

// Asks for huge pages in the pages of [p, p + size). The kernel then backs every 2 MiB-aligned
// stretch of them with a single huge page on its first touch. Advice only: when the kernel has
// huge pages off or none free, the pages are ordinary ones, as without this call; the advice
// stays on the pages when malloc hands them out again, which only asks the same for them.
void advise_huge_pages(void* p, std::size_t size) {
    const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(p) & ~(page - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + size + page - 1) & ~(page - 1);
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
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
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

#endif
