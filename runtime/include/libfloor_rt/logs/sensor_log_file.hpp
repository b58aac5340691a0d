// SPDX-License-Identifier: Apache-2.0
#pragma once

// One entry point for every log format the runtime reads, with format detection.

#include <libfloor_rt/logs/log_read_result.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace libfloor::rt {

enum class LogFormat { Native, Ilc, Ipin };

std::string_view toString(LogFormat format) noexcept;           // "native", "ilc", "ipin"
std::optional<LogFormat> logFormatFromName(std::string_view name) noexcept;

// From the first non-blank line: the native header, an ILC '#\t' header or "\tTYPE_" record,
// or an IPIN '%' comment or "TYPE;" record.
std::optional<LogFormat> detectLogFormat(std::string_view text) noexcept;
// The same from the file's first 8 KiB; none when it cannot be read or is no known format.
std::optional<LogFormat> detectLogFormatOfFile(const std::string& path);

// Reads any supported log as sensor events (ILC: through readIlcWalk and toSensorEvents; its
// skipped lines are reported with the nearest LogSkipReason). Without a format it is detected.
LogReadResult readSensorLogFile(const std::string& path, std::optional<LogFormat> format = std::nullopt);

}  // namespace libfloor::rt
