// SPDX-License-Identifier: GPL-3.0-or-later
#include "hardware_address.hpp"

#include <array>
#include <cstddef>

namespace libfloor::validation {
namespace {

bool isHexDigit(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

char toLower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Hex groups of the given lengths separated by exactly one `separator`.
template <std::size_t N>
bool matchesGroups(std::string_view text, const std::array<std::size_t, N>& groups, char separator) {
    std::size_t at = 0;
    for (std::size_t g = 0; g < N; ++g) {
        if (g > 0) {
            if (at >= text.size() || text[at] != separator) return false;
            ++at;
        }
        for (std::size_t i = 0; i < groups[g]; ++i, ++at) {
            if (at >= text.size() || !isHexDigit(text[at])) return false;
        }
    }
    return at == text.size();
}

}  // namespace

bool isWellFormedMac(std::string_view text) {
    return matchesGroups(text, std::array<std::size_t, 6>{2, 2, 2, 2, 2, 2}, ':');
}

std::optional<std::string> normalizedMac(std::string_view text) {
    std::string digits;
    for (char c : text) {
        if (isHexDigit(c)) digits += toLower(c);
        else if (c != ':' && c != '-' && c != '.' && c != ' ') return std::nullopt;
    }
    if (digits.size() != 12) return std::nullopt;
    std::string normalized;
    for (std::size_t i = 0; i < digits.size(); i += 2) {
        if (i > 0) normalized += ':';
        normalized += digits.substr(i, 2);
    }
    return normalized;
}

bool isWellFormedUuid(std::string_view text) {
    return matchesGroups(text, std::array<std::size_t, 5>{8, 4, 4, 4, 12}, '-');
}

}  // namespace libfloor::validation
