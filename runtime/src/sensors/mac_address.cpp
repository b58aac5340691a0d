// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/mac_address.hpp>

namespace libfloor::rt {

namespace {
int hexValue(char c) noexcept {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}
}  // namespace

std::optional<std::uint64_t> parseMacAddress(std::string_view text) noexcept {
    if (text.size() != 17) return std::nullopt;
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < 6; ++i) {
        const int hi = hexValue(text[3 * i]);
        const int lo = hexValue(text[3 * i + 1]);
        if (hi < 0 || lo < 0) return std::nullopt;
        if (i < 5 && text[3 * i + 2] != ':' && text[3 * i + 2] != '-') return std::nullopt;
        value = (value << 8) | static_cast<std::uint64_t>(hi * 16 + lo);
    }
    return value;
}

}  // namespace libfloor::rt
