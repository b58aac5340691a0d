// SPDX-License-Identifier: GPL-3.0-or-later
#include "ilc_floor_elevation.hpp"

#include <charconv>

namespace libfloor {

std::optional<double> ilcFloorElevation(std::string_view floorName, double floorHeight) {
    if (floorName.size() < 2) return std::nullopt;
    const char letter = floorName.front();
    const std::string_view digits = floorName.substr(1);
    if (digits.front() < '1' || digits.front() > '9') return std::nullopt;  // no "F0", "F01", "F-1"
    int number = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (ec != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
    if (letter == 'F' || letter == 'f') return (number - 1) * floorHeight;
    if (letter == 'B' || letter == 'b') return -number * floorHeight;
    return std::nullopt;
}

}  // namespace libfloor
