// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The textual forms of radio identities: BSSIDs/MACs and iBeacon UUIDs.

#include <optional>
#include <string>
#include <string_view>

namespace libfloor::validation {

// Six hex pairs separated by ':' (either case).
bool isWellFormedMac(std::string_view text);

// The lower-case "aa:bb:cc:dd:ee:ff" form when the text holds exactly twelve hex digits,
// separated by ':' or '-' or '.' or not at all ("AA-BB-CC-DD-EE-FF", "aabbccddeeff"); nullopt otherwise.
std::optional<std::string> normalizedMac(std::string_view text);

// 8-4-4-4-12 hex digits separated by '-' (either case).
bool isWellFormedUuid(std::string_view text);

}  // namespace libfloor::validation
