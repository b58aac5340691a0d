// SPDX-License-Identifier: Apache-2.0
#pragma once

// Output helpers shared by the floor-localize subcommands.

#include <string>
#include <string_view>

namespace libfloor::rt::tool {

// Writes `text` next to `path` and renames it over the target, so a reader never sees half a
// file and a failed write leaves the old one. On failure `error` says what went wrong.
bool saveAtomically(const std::string& path, std::string_view text, std::string& error);

// `s` as a JSON string literal, quotes included.
std::string jsonString(std::string_view s);

}  // namespace libfloor::rt::tool
