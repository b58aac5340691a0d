// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/number_format.hpp>

#include "decimal_text.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

std::string formatNumber(double value, int decimals, TrailingZeros zeros) {
    if (!std::isfinite(value)) value = 0.0;
    decimals = std::clamp(decimals, 0, 17);
    // The largest double has 309 digits before the point.
    char buffer[360];
    std::string text(buffer, decimal::formatFixed(buffer, buffer + sizeof buffer, value, decimals));
    if (zeros == TrailingZeros::Trim && text.find('.') != std::string::npos) {
        while (text.back() == '0') text.pop_back();
        if (text.back() == '.') text.pop_back();
    }
    // A negative value that rounds to zero reads "-0.00": drop the sign.
    if (text.front() == '-' && text.find_first_not_of("0.", 1) == std::string::npos) text.erase(0, 1);
    return text;
}

}  // namespace libfloor::rt
