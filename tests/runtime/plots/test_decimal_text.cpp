// SPDX-License-Identifier: Apache-2.0
// decimal_text.hpp's two paths give the same text and the same doubles: the C library's (compiled
// here under another namespace, as Emscripten's build uses it) against std::to_chars/from_chars.

#include "decimal_text.hpp"

// Everything decimal_text.cpp includes, before the macro that renames its namespace.
#include <cerrno>
#include <cmath>
#include <charconv>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

#define FLOOR_DECIMAL_TEXT_C_LIBRARY 1
#define decimal decimal_c
#include "decimal_text.cpp"  // NOLINT(bugprone-suspicious-include): the fallback, renamed
#undef decimal

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace {

using namespace libfloor::rt;

std::string shortest(char* (*format)(char*, char*, double) noexcept, double v) {
    char buffer[40];
    char* end = format(buffer, buffer + sizeof buffer, v);
    return end ? std::string(buffer, end) : std::string("<none>");
}

TEST(DecimalText, ShortestIsTheSameOnBothPaths) {
    std::mt19937_64 random(7);
    const double samples[] = {0.0, -0.0, 1.0, -1.5, 0.1, 1e22, 1e21, 123456789012345678.0, 5e-324, 2.2250738585072014e-308,
                              std::numeric_limits<double>::max(), 1e-7, 0.001, 100.0, 1e16, 9007199254740993.0, 3.2, -40.5};
    for (const double v : samples) EXPECT_EQ(shortest(decimal_c::formatShortest, v), shortest(decimal::formatShortest, v)) << v;
    int compared = 0;
    for (int i = 0; i < 200000; ++i) {
        const double v = std::bit_cast<double>(random());
        if (v != v || v - v != 0.0) continue;  // nan, inf
        ASSERT_EQ(shortest(decimal_c::formatShortest, v), shortest(decimal::formatShortest, v)) << std::hexfloat << v;
        ++compared;
    }
    // Log values: sensor readings with few digits, as the simulator writes them.
    std::uniform_real_distribution<double> reading(-200.0, 200.0);
    for (int i = 0; i < 100000; ++i) {
        const double v = reading(random);
        ASSERT_EQ(shortest(decimal_c::formatShortest, v), shortest(decimal::formatShortest, v)) << v;
    }
    EXPECT_GT(compared, 190000);
}

TEST(DecimalText, FixedIsTheSameOnBothPaths) {
    std::mt19937_64 random(8);
    std::uniform_real_distribution<double> value(-1e6, 1e6);
    for (int i = 0; i < 50000; ++i) {
        const double v = i % 2 ? value(random) : value(random) * 1e-6;
        for (int decimals = 0; decimals <= 17; decimals += 3) {
            char a[400], b[400];
            char* ea = decimal_c::formatFixed(a, a + sizeof a, v, decimals);
            char* eb = decimal::formatFixed(b, b + sizeof b, v, decimals);
            ASSERT_TRUE(ea && eb);
            ASSERT_EQ(std::string(a, static_cast<std::size_t>(ea - a)), std::string(b, static_cast<std::size_t>(eb - b))) << v << " " << decimals;
        }
    }
}

TEST(DecimalText, ParsingAcceptsAndRejectsTheSame) {
    const char* texts[] = {"1", "-2.5", "0.1", "1e3", "1E-3", "12.", ".5", "-.5", "007", "inf", "-inf", "nan", "infinity",
                           "+1", " 1", "1 ", "", "-", ".", "e3", "1e", "1e+", "0x10", "0X1p3", "1,5", "1e999", "-1e999",
                           "1e-400", "2.2250738585072014e-308", "4.9e-324", "179769313486231570000000000000000000000000000000000"
                           "00000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
                           "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
                           "000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000"
                           "00", "3.14159265358979323846264338327950288"};
    for (const char* text : texts) {
        double a = -7.0, b = -7.0;
        const bool okA = decimal_c::parseWhole(text, a), okB = decimal::parseWhole(text, b);
        EXPECT_EQ(okA, okB) << "'" << text << "'";
        if (okA && okB && a == a) EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << "'" << text << "'";
    }
    std::mt19937_64 random(9);
    for (int i = 0; i < 100000; ++i) {
        const double v = std::bit_cast<double>(random());
        if (v != v || v - v != 0.0) continue;
        char buffer[40];
        const char* end = decimal::formatShortest(buffer, buffer + sizeof buffer, v);
        double back = 0.0;
        ASSERT_TRUE(decimal_c::parseWhole(std::string_view(buffer, static_cast<std::size_t>(end - buffer)), back));
        ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v));
    }
}

}  // namespace
