// SPDX-License-Identifier: Apache-2.0
#pragma once

// Doubles to and from decimal text, private to the runtime: std::to_chars and std::from_chars
// where the standard library has them for floating point (libstdc++), and the same results from
// the C library where it does not (libc++ of Emscripten 3.1.6, which the browser build uses; its
// C library is musl, always in the "C" locale). Both paths round correctly, so a number reads and
// prints the same on every platform. FLOOR_DECIMAL_TEXT_C_LIBRARY selects the C library's path
// everywhere (tests/runtime/plots/test_decimal_text.cpp compares the two).

#include <string_view>

namespace libfloor::rt::decimal {

// The whole of `text` as one number the way std::from_chars (chars_format::general) reads it: no
// leading blanks or '+', no hexadecimal; "inf" and "nan" read (callers check std::isfinite).
// False when it is not exactly one number or lies outside the range of double.
bool parseWhole(std::string_view text, double& out) noexcept;

// Writes `value` at `first` as std::to_chars(first, last, value) does: the fewest significant
// digits that read back to the same double, fixed or scientific, whichever is shorter (fixed on a
// tie). Returns the end, or nullptr when [first, last) is too short (32 characters always do).
char* formatShortest(char* first, char* last, double value) noexcept;

// `value` with `decimals` digits after the point (0 to 17), as
// std::to_chars(first, last, value, std::chars_format::fixed, decimals); nullptr when too short.
char* formatFixed(char* first, char* last, double value, int decimals) noexcept;

}  // namespace libfloor::rt::decimal
