// ccm/detail/parallel.hpp — fork-join over numbered work items, for the stages' `threads`
// options (docs/threads.md). Like fp_contract_off.hpp it serves ccm's own .cpp files only and is
// not installed.
//
// Determinism: the items are fixed by the caller, never by the thread count (e.g. bands of a
// fixed number of rows), each item writes only its own outputs, and whatever is combined across
// items is combined by the caller afterwards in item order. Which thread runs an item then
// cannot change a bit of the result, for any number of threads.
//
// No global state: threads are started per call and joined before it returns (a stage runs
// for milliseconds, starting a thread costs microseconds). A thread the system cannot start (a
// limit on threads, no address space left for its stack) is done without: the threads that did
// start, the calling one among them, take every item, with the same result (start_workers).
// Works with -fno-exceptions: nothing here throws (there std::thread cannot report a thread
// that fails to start, and ends the program, as any failed allocation does there). With
// exceptions, one that leaves fn on a worker (std::bad_alloc: the library does not throw
// otherwise) would end the program on that thread; it is kept instead, the other workers stop
// taking items, and it is rethrown on the calling thread after the join, as if the items had
// run there.
//
// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace ccm::detail {

/// Starts `thread` running f; false, with `thread` left as it was, when the system cannot start
/// one (std::thread reports it as std::system_error: a limit on threads, no room for a stack).
/// The callers then do the work on the threads they have, with the same result. Built without
/// exceptions std::thread cannot report it and ends the program instead.
template <typename F>
bool try_start_thread(std::thread& thread, F&& f) {
#if defined(__cpp_exceptions)
    try {
        thread = std::thread(std::forward<F>(f));
    } catch (const std::system_error&) {
        return false;
    }
#else
    thread = std::thread(std::forward<F>(f));
#endif
    return true;
}

/// Starts fn(t) for t = 1 .. count - 1, each on a thread of its own, until the system cannot start
/// one (try_start_thread); returns the threads started, for the caller to join. The caller is
/// worker 0 and takes, with the workers that started, the work of the ones that did not. fn is
/// copied into every thread.
template <typename Fn>
std::vector<std::thread> start_workers(std::size_t count, const Fn& fn) {
    std::vector<std::thread> started;
    started.reserve(count > 1 ? count - 1 : 0);
    for (std::size_t t = 1; t < count; ++t) {
        std::thread thread;
        if (!try_start_thread(thread, [fn, t] { fn(t); })) break;
        started.push_back(std::move(thread));
    }
    return started;
}

/// Rows per band when a stage splits an image into row bands: fixed, so that the bands (and any
/// per-band partial result) are the same for every thread count.
inline constexpr std::size_t kRowsPerBand = 32;

/// Number of bands of kRowsPerBand rows covering `rows` rows.
inline std::size_t band_count(std::size_t rows) { return (rows + kRowsPerBand - 1) / kRowsPerBand; }

/// Number of threads parallel_for(threads, count, ...) runs on.
inline std::size_t worker_count(int threads, std::size_t count) {
    return std::min<std::size_t>(threads > 1 ? static_cast<std::size_t>(threads) : 1, count);
}

/// Calls fn(i, worker) once for every item i in [0, count), on worker_count(threads, count)
/// threads numbered 0 .. worker_count - 1 (worker 0 is the calling thread; threads <= 1 runs
/// everything on it, in order), so that fn can use per-worker scratch memory. Items are handed
/// out in increasing order by a shared counter. fn must be safe to call concurrently for
/// different items and workers.
template <typename Fn>
void parallel_for(int threads, std::size_t count, const Fn& fn) {
    const std::size_t workers = worker_count(threads, count);
    if (workers <= 1) {
        for (std::size_t i = 0; i < count; ++i) fn(i, std::size_t{0});
        return;
    }
    std::atomic<std::size_t> next{0};
#if defined(__cpp_exceptions)
    std::exception_ptr failure;  // the first exception out of fn, written under `failed`
    std::atomic<bool> failed{false};
    auto work = [&](std::size_t worker) {
        try {
            for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) fn(i, worker);
        } catch (...) {
            if (!failed.exchange(true)) failure = std::current_exception();
            next.store(count);  // the others stop at their next item
        }
    };
#else
    auto work = [&](std::size_t worker) {
        for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) fn(i, worker);
    };
#endif
    std::vector<std::thread> pool = start_workers(workers, work);  // the ones started take every item
    work(0);
    for (std::thread& t : pool) t.join();
#if defined(__cpp_exceptions)
    if (failure) std::rethrow_exception(failure);
#endif
}

}  // namespace ccm::detail
