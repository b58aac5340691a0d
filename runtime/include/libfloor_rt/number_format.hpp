// SPDX-License-Identifier: Apache-2.0
#pragma once

// Numbers as text for the runtime's SVG plots, JSON figures and messages: fixed-point with a
// chosen number of decimals. The same bytes in every locale and on every platform (std::to_chars,
// or where the standard library lacks it for doubles, as Emscripten's does, printf in the C
// library's "C" locale: both round the exact binary value to the nearest decimal), so that the
// same input gives the same file.
//
//   formatNumber(2.5, 2)                       "2.50"
//   formatNumber(2.5, 2, TrailingZeros::Trim)  "2.5"
//   formatNumber(-0.001, 2)                    "0.00"  (never "-0", "-0.00")
//   formatNumber(NaN or ±inf, 1)               "0.0"   (a plot or report needs a number)
//
// libfloor formats its numbers with this too (libfloor/io/number_format.hpp).

#include <string>

namespace libfloor::rt {

enum class TrailingZeros {
    Keep,  // always `decimals` digits after the point: "3.10", "3.00"
    Trim,  // zeros after the last non-zero digit and a bare point dropped: "3.1", "3"
};

// `decimals` is clamped to [0, 17].
std::string formatNumber(double value, int decimals, TrailingZeros zeros = TrailingZeros::Keep);

}  // namespace libfloor::rt
