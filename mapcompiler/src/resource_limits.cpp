// SPDX-License-Identifier: GPL-3.0-or-later
#include "resource_limits.hpp"

#include "command_error.hpp"
#include "output.hpp"

#include <libfloor/io/number_format.hpp>

#include <CLI/CLI.hpp>

#include <gmp.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>

#if defined(__linux__)
#include <sys/resource.h>
#endif

namespace libfloor::cli {

namespace {

constexpr double kMaxTimeoutSeconds = 7.0 * 24.0 * 3600.0;
constexpr double kMinMemoryMib = 16.0;  // below it not even the libraries' start fits
constexpr double kMaxMemoryMib = 1048576.0;

// A sanitizer's shadow memory is data too (terabytes reserved at start), and its allocator
// aborts instead of calling the new-handler: a data cap cannot work under one.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// The guard whose limits are armed; the new-handler and GMP hooks have no other way to find it.
std::atomic<ResourceGuard*> g_active{nullptr};
std::new_handler g_previousNewHandler = nullptr;
void* (*g_previousAllocate)(size_t) = nullptr;
void* (*g_previousReallocate)(void*, size_t, size_t) = nullptr;
void (*g_previousFree)(void*, size_t) = nullptr;

double peakResidentMib() {
#if defined(__linux__)
    rusage usage{};
    if (::getrusage(RUSAGE_SELF, &usage) == 0) return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
#endif
    return 0.0;
}

// GMP has no way to report a failed allocation but to end the process (its default prints and
// aborts); this one ends it with the --max-memory message instead.
void* gmpAllocate(size_t bytes) {
    void* p = std::malloc(bytes);
    if (p == nullptr) {
        if (ResourceGuard* guard = g_active.load()) guard->exitOutOfMemory();
        std::abort();
    }
    return p;
}

void* gmpReallocate(void* old, size_t, size_t bytes) {
    void* p = std::realloc(old, bytes);
    if (p == nullptr) {
        if (ResourceGuard* guard = g_active.load()) guard->exitOutOfMemory();
        std::abort();
    }
    return p;
}

void gmpFree(void* p, size_t) { std::free(p); }

// Called by operator new when malloc fails, before it would throw std::bad_alloc. Unwinding is not
// safe from every allocation: CGAL's polygon sets, left half-built by a std::bad_alloc in the
// middle of a join, crash in their destructors. So the limit ends the process where it is reached.
void onNewFailure() {
    if (ResourceGuard* guard = g_active.load()) guard->exitOutOfMemory();
    throw std::bad_alloc();
}

#if defined(__linux__)
bool setDataLimit(rlim_t bytes, std::string* error) {
    rlimit limit{};
    if (::getrlimit(RLIMIT_DATA, &limit) != 0) {
        *error = "cannot read the data size limit";
        return false;
    }
    if (limit.rlim_max != RLIM_INFINITY && bytes > limit.rlim_max) {
        *error = "the system allows at most " + std::to_string(limit.rlim_max / 1048576) + " MiB";
        return false;
    }
    limit.rlim_cur = bytes;
    if (::setrlimit(RLIMIT_DATA, &limit) != 0) {
        *error = "the system refuses to set the data size limit";
        return false;
    }
    return true;
}
#endif

}  // namespace

void addResourceLimitOptions(CLI::App& app, ResourceLimits& limits) {
    app.add_option("--timeout", limits.timeoutSeconds,
                   "Stop with exit code 6 when the command takes longer than this many seconds (0: no limit)")
        ->capture_default_str();
    app.add_option("--max-memory", limits.maxMemoryMib,
                   "Stop with exit code 6 when the process's data (heap and thread stacks) would exceed this many "
                   "MiB (0: no limit)")
        ->capture_default_str();
}

void checkResourceLimits(const ResourceLimits& limits, const std::string& command) {
    if (!(limits.timeoutSeconds == 0.0 || (limits.timeoutSeconds > 0.0 && limits.timeoutSeconds <= kMaxTimeoutSeconds)))
        throw UsageError(command + ": --timeout must be 0 (no limit) or up to 604800 seconds (a week), not " +
                         formatNumber(limits.timeoutSeconds));
    if (!(limits.maxMemoryMib == 0.0 || (limits.maxMemoryMib >= kMinMemoryMib && limits.maxMemoryMib <= kMaxMemoryMib)))
        throw UsageError(command + ": --max-memory must be 0 (no limit) or between 16 and 1048576 MiB, not " +
                         formatNumber(limits.maxMemoryMib));
#if !defined(__linux__)
    if (limits.maxMemoryMib > 0.0) throw UsageError(command + ": --max-memory is available on Linux only");
#endif
    if (kSanitized && limits.maxMemoryMib > 0.0)
        throw UsageError(command + ": --max-memory is not available in a sanitizer build (its shadow memory counts as data)");
}

ResourceGuard::ResourceGuard(const ResourceLimits& limits, std::string command, std::string nothingWritten, std::ostream& err)
    : m_limits(limits), m_command(std::move(command)), m_nothingWritten(std::move(nothingWritten)), m_err(err),
      m_start(std::chrono::steady_clock::now()) {
    if (m_limits.timeoutSeconds <= 0.0 && m_limits.maxMemoryMib <= 0.0) return;
    g_active.store(this);
    // The watchdog first: its stack is data too, and must not be what the cap refuses.
    if (m_limits.timeoutSeconds > 0.0) m_watchdog = std::thread([this] { watch(); });
    if (m_limits.maxMemoryMib > 0.0) {
#if defined(__linux__)
        rlimit previous{};
        ::getrlimit(RLIMIT_DATA, &previous);
        m_previousDataLimit = previous.rlim_cur;
        std::string error;
        if (!setDataLimit(static_cast<rlim_t>(std::llround(m_limits.maxMemoryMib * 1048576.0)), &error)) {
            stopWatchdog();
            g_active.store(nullptr);
            throw CommandFailure(ExitCode::UsageError, m_command + ": --max-memory " + formatNumber(m_limits.maxMemoryMib) + ": " + error);
        }
        m_memoryArmed = true;
#endif
        mp_get_memory_functions(&g_previousAllocate, &g_previousReallocate, &g_previousFree);
        mp_set_memory_functions(gmpAllocate, gmpReallocate, gmpFree);
        g_previousNewHandler = std::set_new_handler(onNewFailure);
    }
}

void ResourceGuard::stopWatchdog() {
    {
        const std::lock_guard lock(m_mutex);
        m_disarmed = true;
    }
    m_wake.notify_all();
    if (m_watchdog.joinable()) m_watchdog.join();
}

ResourceGuard::~ResourceGuard() {
    stopWatchdog();
    if (m_limits.maxMemoryMib > 0.0) {
        std::set_new_handler(g_previousNewHandler);
        mp_set_memory_functions(g_previousAllocate, g_previousReallocate, g_previousFree);
    }
#if defined(__linux__)
    if (m_memoryArmed) {
        std::string ignored;
        setDataLimit(static_cast<rlim_t>(m_previousDataLimit), &ignored);
    }
#endif
    ResourceGuard* self = this;
    g_active.compare_exchange_strong(self, nullptr);
}

void ResourceGuard::enterStage(std::string stage) {
    const std::lock_guard lock(m_mutex);
    m_stage = std::move(stage);
}

std::unique_lock<std::recursive_mutex> ResourceGuard::holdOutput() { return std::unique_lock(m_mutex); }

void ResourceGuard::disarm(const std::unique_lock<std::recursive_mutex>&) {
    m_disarmed = true;
    m_wake.notify_all();
}

std::string ResourceGuard::message(bool time, const std::string& what) const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const std::string option = time ? "--timeout " + formatNumber(m_limits.timeoutSeconds) + " (seconds)"
                                    : "--max-memory " + formatNumber(m_limits.maxMemoryMib) + " (MiB)";
    return m_command + ": stopped by " + option + ": " + what + " in stage " + m_stage + " after " + libfloor::formatNumber(elapsed, 2) +
           " s, peak resident memory " + libfloor::formatNumber(peakResidentMib(), 0) + " MiB; " + m_nothingWritten;
}

void ResourceGuard::reportOutOfMemory() {
    if (!limitsMemory()) return;
    const std::lock_guard lock(m_mutex);
#if defined(__linux__)
    // The command ends here: lift the cap so that the message itself can be made.
    if (m_memoryArmed) {
        std::string ignored;
        setDataLimit(static_cast<rlim_t>(m_previousDataLimit), &ignored);
        m_memoryArmed = false;
    }
#endif
    throw CommandFailure(ExitCode::LimitReached, message(false, "out of memory"));
}

void ResourceGuard::exitOutOfMemory() {
    const std::lock_guard lock(m_mutex);
#if defined(__linux__)
    if (m_memoryArmed) {
        std::string ignored;
        setDataLimit(static_cast<rlim_t>(m_previousDataLimit), &ignored);
    }
#endif
    m_err << "mapcompiler: " << message(false, "out of memory") << '\n' << std::flush;
    std::_Exit(toInt(ExitCode::LimitReached));
}

void ResourceGuard::watch() {
    std::unique_lock lock(m_mutex);
    const auto deadline = m_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(m_limits.timeoutSeconds));
    if (m_wake.wait_until(lock, deadline, [this] { return m_disarmed; })) return;
    // The lock is held: no file is being written, so no temporary of an atomic save exists.
    m_err << "mapcompiler: " << message(true, "still running") << '\n' << std::flush;
    std::_Exit(toInt(ExitCode::LimitReached));
}

}  // namespace libfloor::cli
