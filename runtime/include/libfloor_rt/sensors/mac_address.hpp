// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace libfloor::rt {

// "aa:bb:cc:dd:ee:ff" (or with '-', any case) as a 48-bit number; nothing if malformed.
std::optional<std::uint64_t> parseMacAddress(std::string_view text) noexcept;

}  // namespace libfloor::rt
