// SPDX-License-Identifier: Apache-2.0
#pragma once

// What a sensor-log reader returns. Readers never throw and never stop at a damaged line: they
// skip it and count why (per reason, plus the first few line numbers for messages). Lines whose
// time goes back are kept and counted; the events are then sorted by time (stable).

#include <libfloor_rt/sensors/sensor_events.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor::rt {

enum class LogSkipReason {
    TooFewFields,
    TooManyFields,
    BadTimestamp,  // not a number, not finite or negative
    NotANumber,    // a value that must be a number is not one
    NotFinite,     // a NaN or infinite value
    BadValue,      // a number or text outside what the field allows (RSSI > 0, bad MAC, ...)
};

// Stable names ("too-few-fields", ...) for messages and JSON.
std::string_view toString(LogSkipReason reason) noexcept;

struct LogSkippedLine {
    std::size_t line = 0;  // 1-based
    LogSkipReason reason = LogSkipReason::TooFewFields;
};

struct LogReadStats {
    std::size_t totalLines = 0;
    std::size_t commentLines = 0;  // header and comment lines
    std::size_t blankLines = 0;
    std::size_t events = 0;
    std::size_t ignoredRecords = 0;  // well-formed records of types the reader does not use
    std::size_t skippedLines = 0;
    std::size_t outOfOrder = 0;      // records earlier than the one before (kept, then sorted)
    std::map<LogSkipReason, std::size_t> skippedByReason;
    std::map<std::string, std::size_t> ignoredByType;
    std::vector<LogSkippedLine> firstSkipped;  // at most kMaxListedSkips
    static constexpr std::size_t kMaxListedSkips = 16;

    void skip(std::size_t line, LogSkipReason reason);
    std::size_t skipped(LogSkipReason reason) const noexcept;
};

enum class LogReadStatus {
    Ok,
    CannotOpen,     // missing or unreadable file
    ReadFailed,     // the stream failed part way
    Empty,          // no lines at all
    NotThisFormat,  // the header the format requires is missing
    VersionTooNew,  // a native log of a newer major version
};

std::string_view toString(LogReadStatus status) noexcept;

struct LogReadResult {
    LogReadStatus status = LogReadStatus::Ok;
    std::string error;  // what went wrong when status != Ok, naming the source
    SensorEventLog log;
    LogReadStats stats;
    bool ok() const noexcept { return status == LogReadStatus::Ok; }
};

}  // namespace libfloor::rt
