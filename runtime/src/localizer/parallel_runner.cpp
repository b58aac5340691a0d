// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/parallel_runner.hpp>

#include <algorithm>

namespace libfloor::rt {

namespace {

std::pair<std::size_t, std::size_t> chunkRange(std::size_t count, unsigned chunks, unsigned index) {
    return {count * index / chunks, count * (index + 1) / chunks};
}

}  // namespace

ParallelRunner::ParallelRunner(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    m_threads = std::min(threads, 64u);
    for (unsigned i = 1; i < m_threads; ++i) m_workers.emplace_back([this, i] { work(i); });
}

ParallelRunner::~ParallelRunner() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_workers) t.join();
}

void ParallelRunner::run(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body, std::size_t minChunk) {
    if (count == 0) return;
    const unsigned chunks =
        static_cast<unsigned>(std::clamp<std::size_t>(count / std::max<std::size_t>(1, minChunk), 1, m_threads));
    if (chunks == 1) {
        body(0, count);
        return;
    }
    {
        std::lock_guard lock(m_mutex);
        m_body = &body;
        m_count = count;
        m_chunks = chunks;
        m_pending = chunks - 1;
        ++m_generation;
    }
    m_wake.notify_all();
    const auto [begin, end] = chunkRange(count, chunks, 0);
    std::exception_ptr failure;
    try {
        body(begin, end);
    } catch (...) {
        failure = std::current_exception();
    }
    std::unique_lock lock(m_mutex);
    m_done.wait(lock, [this] { return m_pending == 0; });
    m_body = nullptr;
    if (!failure) failure = m_failure;
    m_failure = nullptr;
    lock.unlock();
    if (failure) std::rethrow_exception(failure);
}

void ParallelRunner::work(unsigned index) {
    std::size_t seen = 0;
    for (;;) {
        std::unique_lock lock(m_mutex);
        m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
        if (m_stop) return;
        seen = m_generation;
        if (index >= m_chunks) continue;  // this loop uses fewer threads
        const auto* body = m_body;
        const auto [begin, end] = chunkRange(m_count, m_chunks, index);
        lock.unlock();
        std::exception_ptr failure;
        try {
            (*body)(begin, end);
        } catch (...) {  // would end the process on this thread; the caller raises it instead
            failure = std::current_exception();
        }
        lock.lock();
        if (failure && !m_failure) m_failure = failure;
        if (--m_pending == 0) m_done.notify_one();
    }
}

}  // namespace libfloor::rt
