// cli/sanitized.hpp — CCM_SANITIZED is defined when the program is built with AddressSanitizer,
// ThreadSanitizer or MemorySanitizer (GCC's and Clang's own feature tests). Their runtimes
// replace malloc and operator new, so the `ccm` program then leaves memory alone: no operator
// new of its own (large_pages.cpp) and no malloc_trim (whose arena walk is glibc's, not theirs).
// SPDX-License-Identifier: MIT
#pragma once

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define CCM_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CCM_SANITIZED 1
#endif
