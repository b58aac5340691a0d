// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Numbers as text for SVG pictures, JSON figures and text reports: fixed-point with a chosen
// number of decimals. The same bytes in every locale and on every platform (std::to_chars, which
// rounds the exact binary value to the nearest decimal), so that the same input gives the same file.
//
//   formatNumber(2.5, 2)                       "2.50"
//   formatNumber(2.5, 2, TrailingZeros::Trim)  "2.5"
//   formatNumber(-0.001, 2)                    "0.00"  (never "-0", "-0.00")
//   formatNumber(NaN or ±inf, 1)               "0.0"   (a picture or report needs a number)
//   formatExact(0.1)                           "0.1"   (the value as given, shortest form)
//
// The runtime has its own copy (libfloor_rt/number_format.hpp): it uses nothing of libfloor.

#include <string>

namespace libfloor {

enum class TrailingZeros {
    Keep,  // always `decimals` digits after the point: "3.10", "3.00"
    Trim,  // zeros after the last non-zero digit and a bare point dropped: "3.1", "3"
};

// `decimals` is clamped to [0, 17].
std::string formatNumber(double value, int decimals, TrailingZeros zeros = TrailingZeros::Keep);

// A value as given, for reports and messages that echo the input: the shortest text that reads
// back as the same double ("0.1", "1234.5", "1e+300"), "0" for both zeros, and "nan", "inf",
// "-inf" for what is not finite (a message about a bad value shows it).
std::string formatExact(double value);

}  // namespace libfloor
