// SPDX-License-Identifier: Apache-2.0
#pragma once

// Runs a loop over particles on a fixed set of worker threads (thesis L9532: prediction and
// evaluation in parallel). The range is split into one contiguous chunk per thread; the body
// must write only to its own indices, so the result does not depend on the split. Threads are
// started once and wait between loops, because starting threads per update would cost more
// than a whole update of a few thousand particles.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace libfloor::rt {

class ParallelRunner {
public:
    // `threads` 0: one per hardware thread; 1: everything on the calling thread.
    explicit ParallelRunner(unsigned threads = 1);
    ~ParallelRunner();
    ParallelRunner(const ParallelRunner&) = delete;
    ParallelRunner& operator=(const ParallelRunner&) = delete;

    unsigned threadCount() const noexcept { return m_threads; }

    // body(begin, end) over [0, count), in up to threadCount() chunks; returns when all are done.
    // Chunks smaller than `minChunk` are not worth a thread. If a chunk throws, the others still
    // run to their end before the first exception is raised again here: the workers hold the
    // body and what it refers to until then.
    void run(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body, std::size_t minChunk = 256);

private:
    void work(unsigned index);

    unsigned m_threads = 1;
    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(std::size_t, std::size_t)>* m_body = nullptr;
    std::size_t m_count = 0;
    unsigned m_chunks = 0;
    unsigned m_pending = 0;
    std::exception_ptr m_failure;  // the first a worker threw in the running loop
    std::size_t m_generation = 0;
    bool m_stop = false;
};

}  // namespace libfloor::rt
