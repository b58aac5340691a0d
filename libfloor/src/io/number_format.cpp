// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/number_format.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace libfloor {

std::string formatNumber(double value, int decimals, TrailingZeros zeros) {
    if (!std::isfinite(value)) value = 0.0;
    decimals = std::clamp(decimals, 0, 17);
    // The largest double has 309 digits before the point.
    char buffer[360];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    std::string text(buffer, result.ptr);
    if (zeros == TrailingZeros::Trim && text.find('.') != std::string::npos) {
        while (text.back() == '0') text.pop_back();
        if (text.back() == '.') text.pop_back();
    }
    // A negative value that rounds to zero reads "-0.00": drop the sign.
    if (text.front() == '-' && text.find_first_not_of("0.", 1) == std::string::npos) text.erase(0, 1);
    return text;
}

std::string formatExact(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (value == 0.0) return "0";  // also for -0, which is noise in a report
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

}  // namespace libfloor
