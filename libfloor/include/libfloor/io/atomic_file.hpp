// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace libfloor {

// Writes `bytes` to `path` so that readers see either the old file or the complete new one:
// a temporary file in the same directory, flushed and synced, then renamed over the target.
// Returns false and sets `error` (naming the path and the system's reason) on failure.
bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string* error = nullptr);

// Reads a whole file; nullopt and `error` set when it cannot be read.
std::optional<std::string> readFile(const std::string& path, std::string* error = nullptr);

}  // namespace libfloor
