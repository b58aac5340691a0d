// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/number_format.hpp>

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <limits>
#include <string>

namespace libfloor {
namespace {

// formatNumber is the runtime's (tests/runtime/plots/test_number_format.cpp); formatExact is libfloor's own.
TEST(NumberFormat, ExactIsTheShortestRoundTripAndShowsWhatIsNotFinite) {
    EXPECT_EQ(formatExact(3.0), "3");
    EXPECT_EQ(formatExact(0.1), "0.1");
    EXPECT_EQ(formatExact(-2.5), "-2.5");
    EXPECT_EQ(formatExact(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(formatExact(1e300), "1e+300");
    EXPECT_EQ(formatExact(-0.0), "0");
    EXPECT_EQ(formatExact(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(formatExact(-std::numeric_limits<double>::quiet_NaN()), "nan") << "no \"-nan\"";
    EXPECT_EQ(formatExact(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(formatExact(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(std::stod(formatExact(0.1 + 0.2)), 0.1 + 0.2) << "reads back as the same double";
}

}  // namespace
}  // namespace libfloor
