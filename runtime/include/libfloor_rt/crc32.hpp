// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace libfloor::rt {

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as in zlib and PNG); `seed` continues a
// previous call's result.
std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t seed = 0) noexcept;

}  // namespace libfloor::rt
