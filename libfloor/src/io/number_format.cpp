// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/number_format.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace libfloor {

std::string formatExact(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (value == 0.0) return "0";  // also for -0, which is noise in a report
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

}  // namespace libfloor
