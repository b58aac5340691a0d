// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/number_format.hpp>

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <limits>

namespace libfloor::rt {
namespace {

TEST(NumberFormat, KeepsTheGivenNumberOfDecimals) {
    EXPECT_EQ(formatNumber(2.5, 2), "2.50");
    EXPECT_EQ(formatNumber(3.0, 3), "3.000");
    EXPECT_EQ(formatNumber(-12.25, 1), "-12.2") << "an exact tie rounds to even, as printf does";
    EXPECT_EQ(formatNumber(1234567.891, 2), "1234567.89");
    EXPECT_EQ(formatNumber(42.0, 0), "42");
    EXPECT_EQ(formatNumber(0.5, 0), "0");
    EXPECT_EQ(formatNumber(1.5, 0), "2");
}

TEST(NumberFormat, RoundsTheBinaryValueToTheNearestDecimal) {
    // 0.125 is exact in binary (a tie, to even); 2.675 is stored as 2.67499999..., so it rounds down.
    EXPECT_EQ(formatNumber(0.125, 2), "0.12");
    EXPECT_EQ(formatNumber(0.375, 2), "0.38");
    EXPECT_EQ(formatNumber(2.675, 2), "2.67");
    EXPECT_EQ(formatNumber(0.0049999, 2), "0.00");
    EXPECT_EQ(formatNumber(0.005000001, 2), "0.01");
    EXPECT_EQ(formatNumber(999.9996, 3), "1000.000");
}

TEST(NumberFormat, TrimsTrailingZerosWhenAsked) {
    EXPECT_EQ(formatNumber(12.5, 2, TrailingZeros::Trim), "12.5");
    EXPECT_EQ(formatNumber(3.0, 2, TrailingZeros::Trim), "3");
    EXPECT_EQ(formatNumber(0.054, 2, TrailingZeros::Trim), "0.05");
    EXPECT_EQ(formatNumber(100.0, 2, TrailingZeros::Trim), "100") << "zeros before the point stay";
    EXPECT_EQ(formatNumber(100.0, 0, TrailingZeros::Trim), "100");
    EXPECT_EQ(formatNumber(-2.25, 2, TrailingZeros::Trim), "-2.25");
}

TEST(NumberFormat, NeverWritesNegativeZero) {
    EXPECT_EQ(formatNumber(-0.0, 2), "0.00");
    EXPECT_EQ(formatNumber(-0.001, 2), "0.00");
    EXPECT_EQ(formatNumber(-0.4, 0), "0");
    EXPECT_EQ(formatNumber(-0.001, 2, TrailingZeros::Trim), "0");
    EXPECT_EQ(formatNumber(-0.006, 2), "-0.01") << "a value that does not round to zero keeps its sign";
}

TEST(NumberFormat, WritesZeroForNaNAndInfinity) {
    EXPECT_EQ(formatNumber(std::nan(""), 2), "0.00");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity(), 1), "0.0");
    EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity(), 2, TrailingZeros::Trim), "0");
}

TEST(NumberFormat, ClampsTheDecimalsAndFormatsTheLargestDouble) {
    EXPECT_EQ(formatNumber(1.5, -3), "2");
    EXPECT_EQ(formatNumber(0.1, 40).size(), std::string("0.").size() + 17);
    const std::string largest = formatNumber(std::numeric_limits<double>::max(), 2);
    EXPECT_EQ(largest.size(), 309u + 3u);
    EXPECT_EQ(largest.substr(0, 6), "179769");
    EXPECT_EQ(formatNumber(-std::numeric_limits<double>::max(), 0).size(), 310u);
}

TEST(NumberFormat, IsTheSameInEveryLocaleAndOnEveryCall) {
    const std::string first = formatNumber(1234.5678, 3);
    // A locale with a decimal comma, where the C library has one; the result must not change.
    const char* previous = std::setlocale(LC_ALL, nullptr);
    const std::string saved = previous ? previous : "C";
    const bool switched = std::setlocale(LC_ALL, "de_DE.UTF-8") != nullptr || std::setlocale(LC_ALL, "fr_FR.UTF-8") != nullptr;
    EXPECT_EQ(formatNumber(1234.5678, 3), "1234.568");
    std::setlocale(LC_ALL, saved.c_str());
    if (!switched) GTEST_LOG_(INFO) << "no decimal-comma locale installed; checked in the C locale only";
    for (int i = 0; i < 100; ++i) ASSERT_EQ(formatNumber(1234.5678, 3), first);
}

}  // namespace
}  // namespace libfloor::rt
