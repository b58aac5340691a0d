// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/logs/log_read_result.hpp>

namespace libfloor::rt {

std::string_view toString(LogSkipReason reason) noexcept {
    switch (reason) {
    case LogSkipReason::TooFewFields: return "too-few-fields";
    case LogSkipReason::TooManyFields: return "too-many-fields";
    case LogSkipReason::BadTimestamp: return "bad-timestamp";
    case LogSkipReason::NotANumber: return "not-a-number";
    case LogSkipReason::NotFinite: return "not-finite";
    case LogSkipReason::BadValue: return "bad-value";
    }
    return "unknown";
}

std::string_view toString(LogReadStatus status) noexcept {
    switch (status) {
    case LogReadStatus::Ok: return "ok";
    case LogReadStatus::CannotOpen: return "cannot-open";
    case LogReadStatus::ReadFailed: return "read-failed";
    case LogReadStatus::Empty: return "empty";
    case LogReadStatus::NotThisFormat: return "not-this-format";
    case LogReadStatus::VersionTooNew: return "version-too-new";
    }
    return "unknown";
}

void LogReadStats::skip(std::size_t line, LogSkipReason reason) {
    ++skippedLines;
    ++skippedByReason[reason];
    if (firstSkipped.size() < kMaxListedSkips) firstSkipped.push_back({line, reason});
}

std::size_t LogReadStats::skipped(LogSkipReason reason) const noexcept {
    const auto it = skippedByReason.find(reason);
    return it == skippedByReason.end() ? 0 : it->second;
}

}  // namespace libfloor::rt
