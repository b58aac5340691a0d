// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The Wi-Fi component's one parallel loop: body(rangeBegin, rangeEnd) over disjoint pieces of
// [begin, end), no piece longer than `grain` indices. Normally TBB's parallel_for over a
// blocked_range, as it always was. Built with FLOOR_PARALLEL_STD_THREADS (the tsan preset only),
// the pieces run on std::thread workers instead: Debian's libtbb is not instrumented, so under
// ThreadSanitizer TBB's hand-offs are invisible and every loop is reported; with plain threads
// TSan sees the start, the claims and the join, and checks the loop bodies themselves. Every
// caller writes only its own indices, so both give the same bits for any thread count.
// An exception from a body reaches the caller, as with TBB; pieces not yet started are skipped.

#include <algorithm>
#include <cstddef>

#ifdef FLOOR_PARALLEL_STD_THREADS
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>
#else
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace libfloor::detail {

template <typename Body>
void parallelFor(std::size_t begin, std::size_t end, std::size_t grain, const Body& body) {
    if (end <= begin) return;
    grain = std::max<std::size_t>(grain, 1);
#ifdef FLOOR_PARALLEL_STD_THREADS
    const std::size_t pieces = (end - begin + grain - 1) / grain;
    const std::size_t workers = std::min<std::size_t>(std::max(std::thread::hardware_concurrency(), 2u), pieces);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&] {
        for (std::size_t piece = next.fetch_add(1); piece < pieces && !failed.load(); piece = next.fetch_add(1)) {
            const std::size_t from = begin + piece * grain;
            try {
                body(from, std::min(end, from + grain));
            } catch (...) {
                const std::lock_guard lock(errorMutex);
                if (!error) error = std::current_exception();
                failed.store(true);
            }
        }
    };
    std::vector<std::thread> threads;
    threads.reserve(workers - 1);
    try {
        for (std::size_t t = 1; t < workers; ++t) threads.emplace_back(work);
    } catch (...) {
        failed.store(true);
        for (std::thread& thread : threads) thread.join();
        throw;
    }
    work();  // The caller takes pieces too, as it does under TBB.
    for (std::thread& thread : threads) thread.join();
    if (error) std::rethrow_exception(error);
#else
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, grain),
                      [&](const tbb::blocked_range<std::size_t>& range) { body(range.begin(), range.end()); });
#endif
}

}  // namespace libfloor::detail
