// SPDX-License-Identifier: Apache-2.0
#include "decimal_text.hpp"

#include <charconv>
#include <cstddef>
#include <system_error>

#if !defined(__cpp_lib_to_chars) || defined(FLOOR_DECIMAL_TEXT_C_LIBRARY)
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#endif

namespace libfloor::rt::decimal {

#if defined(__cpp_lib_to_chars) && !defined(FLOOR_DECIMAL_TEXT_C_LIBRARY)

bool parseWhole(std::string_view text, double& out) noexcept {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out, std::chars_format::general);
    return ec == std::errc{} && ptr == end;
}

char* formatShortest(char* first, char* last, double value) noexcept {
    const auto [ptr, ec] = std::to_chars(first, last, value);
    return ec == std::errc{} ? ptr : nullptr;
}

char* formatFixed(char* first, char* last, double value, int decimals) noexcept {
    const auto [ptr, ec] = std::to_chars(first, last, value, std::chars_format::fixed, decimals);
    return ec == std::errc{} ? ptr : nullptr;
}

#else  // the C library's correctly rounded strtod and printf, in the "C" locale

namespace {

char* copyOut(const char* text, std::size_t size, char* first, char* last) noexcept {
    if (size > static_cast<std::size_t>(last - first)) return nullptr;
    std::memcpy(first, text, size);
    return first + size;
}

}  // namespace

bool parseWhole(std::string_view text, double& out) noexcept {
    if (text.empty() || text.size() > 400) return false;
    const char c = text.front();
    if (c == '+' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') return false;
    if (text.find_first_of("xX") != std::string_view::npos) return false;  // strtod reads hex, from_chars does not
    char buffer[401];
    std::memcpy(buffer, text.data(), text.size());
    buffer[text.size()] = '\0';
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(buffer, &end);
    // Out of range as from_chars has it: overflow, or underflow to zero (a subnormal result reads).
    if (end != buffer + text.size() || (errno == ERANGE && (v == 0.0 || v - v != 0.0))) return false;
    out = v;
    return true;
}

char* formatShortest(char* first, char* last, double value) noexcept {
    char text[40];
    if (value != value || value - value != 0.0) {  // nan, inf: as to_chars writes them
        const int n = std::snprintf(text, sizeof text, "%g", value);
        return copyOut(text, static_cast<std::size_t>(n), first, last);
    }
    // The fewest significant digits that read back to `value`: %.*e rounds correctly.
    int digits = 1;
    for (; digits < 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*e", digits - 1, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    std::snprintf(text, sizeof text, "%.*e", digits - 1, value);
    // text: [-]d[.ddd]e±XX. Split into sign, digit string and decimal exponent.
    const char* p = text;
    std::string sign, mantissa;
    if (*p == '-') sign = *p++;
    for (; *p != 'e'; ++p)
        if (*p != '.') mantissa += *p;
    const int exponent = std::atoi(p + 1);
    const std::string scientific = sign + mantissa.substr(0, 1) + (mantissa.size() > 1 ? "." + mantissa.substr(1) : "") + p;
    std::string fixed = sign;
    const int n = static_cast<int>(mantissa.size());
    if (exponent >= n - 1) {
        // An integer: as long as the digits padded with zeros, but the exact digits are nearer
        // the value, which to_chars prefers ("53165205877497296", not "...300").
        char integer[330];
        std::snprintf(integer, sizeof integer, "%.0f", std::fabs(value));
        fixed += integer;
    } else if (exponent >= 0) {
        fixed += mantissa.substr(0, static_cast<std::size_t>(exponent + 1)) + "." + mantissa.substr(static_cast<std::size_t>(exponent + 1));
    } else {
        fixed += "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + mantissa;
    }
    const std::string& shorter = fixed.size() <= scientific.size() ? fixed : scientific;
    return copyOut(shorter.data(), shorter.size(), first, last);
}

char* formatFixed(char* first, char* last, double value, int decimals) noexcept {
    char text[400];
    const int n = std::snprintf(text, sizeof text, "%.*f", decimals, value);
    if (n < 0 || static_cast<std::size_t>(n) >= sizeof text) return nullptr;
    return copyOut(text, static_cast<std::size_t>(n), first, last);
}

#endif

}  // namespace libfloor::rt::decimal
