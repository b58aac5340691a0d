// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// `--timeout SECONDS` and `--max-memory MIB` of the commands that run the build (build, plan,
// info --nav). The input limits (docs/limits.md) refuse what is known to run away; these two are
// the guarantee for what they cannot foresee: the command stops with a message naming the option,
// the stage it was in and what it had spent, exit code 6 (ExitCode::LimitReached), and writes no
// output file.
//
// Time: a watchdog thread ends the process with std::_Exit when the deadline passes. The walkable
// surface's exact arrangement (CGAL) has no point at which it could be asked to stop, so a
// cooperative stop would wait for it; ending the process is the only bound. Files are written
// while holding the guard's lock (holdOutput), so the watchdog never ends the process while a
// temporary file of an atomic save exists.
//
// Memory: the process's data segment (heap and thread stacks, RLIMIT_DATA) is capped, so an
// allocation beyond it fails instead of the system's out-of-memory killer ending the process.
// The failure ends the process where it happens, with the message: operator new's new-handler
// and GMP's allocation functions (GMP cannot throw) do it, because unwinding from a failed
// allocation is not safe everywhere (CGAL's polygon sets, half-built when an allocation in a
// join fails, crash in their destructors). A std::bad_alloc thrown by other means (an allocator
// of TBB) reaches the command, which reports it the same way (the build names it
// "build-out-of-memory").

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <new>
#include <ostream>
#include <string>
#include <thread>
#include <utility>

namespace CLI {
class App;
}

namespace libfloor::cli {

struct ResourceLimits {
    double timeoutSeconds = 0.0;  // 0: none
    double maxMemoryMib = 0.0;    // 0: none
};

// Adds --timeout and --max-memory to `app`.
void addResourceLimitOptions(CLI::App& app, ResourceLimits& limits);

// Throws UsageError naming `command` when a value is out of range.
void checkResourceLimits(const ResourceLimits& limits, const std::string& command);

class ResourceGuard {
public:
    // Arms the limits for the rest of the guard's life. `command` prefixes the message ("build"),
    // `nothingWritten` ends it ("no bundle written"); the message goes to `err`.
    ResourceGuard(const ResourceLimits& limits, std::string command, std::string nothingWritten, std::ostream& err);
    ResourceGuard(const ResourceGuard&) = delete;
    ResourceGuard& operator=(const ResourceGuard&) = delete;
    ~ResourceGuard();

    // The stage the command is in, for the message ("[2/6] walkable-surface").
    void enterStage(std::string stage);

    // Held while printing to `err` or writing a file: the watchdog waits for it.
    std::unique_lock<std::recursive_mutex> holdOutput();

    // Called while holding the output lock, before the command's last output: the deadline no
    // longer applies, so a complete result is never thrown away.
    void disarm(const std::unique_lock<std::recursive_mutex>& held);

    bool limitsMemory() const { return m_limits.maxMemoryMib > 0.0; }

    // After a std::bad_alloc: with --max-memory, throws CommandFailure(LimitReached) with the
    // message; without it, returns (the caller rethrows or reports as before).
    void reportOutOfMemory();

    // Prints the out-of-memory message and ends the process (the new-handler and GMP's allocation).
    [[noreturn]] void exitOutOfMemory();

private:
    void watch();
    void stopWatchdog();
    // With the lock held: "mapcompiler: build: stopped by --timeout 1: ...; no bundle written".
    std::string message(bool time, const std::string& what) const;

    ResourceLimits m_limits;
    std::string m_command;
    std::string m_nothingWritten;
    std::ostream& m_err;
    std::chrono::steady_clock::time_point m_start;
    // Recursive: the hooks lock it too, and may run on a thread that holds it (an allocation while printing).
    std::recursive_mutex m_mutex;
    std::condition_variable_any m_wake;
    std::string m_stage = "start";
    bool m_disarmed = false;
    bool m_memoryArmed = false;
    unsigned long long m_previousDataLimit = 0;
    std::thread m_watchdog;
};

// Runs body(guard) under a guard armed with `limits` (arguments as ResourceGuard's). A
// std::bad_alloc that reaches here becomes the --max-memory message; without the cap it goes on.
template <class Body>
auto runWithinLimits(const ResourceLimits& limits, std::string command, std::string nothingWritten, std::ostream& err,
                     Body&& body) {
    ResourceGuard guard(limits, std::move(command), std::move(nothingWritten), err);
    try {
        return body(guard);
    } catch (const std::bad_alloc&) {
        guard.reportOutOfMemory();
        throw;
    }
}

}  // namespace libfloor::cli
