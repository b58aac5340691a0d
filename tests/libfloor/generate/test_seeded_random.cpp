// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/seeded_random.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace libfloor {
namespace {

TEST(SeededRandom, SameSeedSameSequence) {
    SeededRandom a(42);
    SeededRandom b(42);
    SeededRandom c(43);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const double x = a.gaussian();
        EXPECT_EQ(x, b.gaussian());
        differs = differs || x != c.gaussian();
    }
    EXPECT_TRUE(differs);
}

TEST(SeededRandom, UniformStaysInRangeAndIndexIsUnbiasedEnough) {
    SeededRandom random(5);
    int counts[3] = {0, 0, 0};
    for (int i = 0; i < 30000; ++i) {
        const double u = random.uniform(-2.0, 3.0);
        ASSERT_GE(u, -2.0);
        ASSERT_LT(u, 3.0);
        ++counts[random.index(3)];
    }
    for (int count : counts) EXPECT_NEAR(count, 10000, 400);
}

TEST(SeededRandom, GaussianHasZeroMeanAndUnitDeviation) {
    SeededRandom random(9);
    const int n = 200000;
    double sum = 0.0;
    double sumSquares = 0.0;
    for (int i = 0; i < n; ++i) {
        const double g = random.gaussian();
        sum += g;
        sumSquares += g * g;
    }
    const double mean = sum / n;
    EXPECT_NEAR(mean, 0.0, 0.01);
    EXPECT_NEAR(std::sqrt(sumSquares / n - mean * mean), 1.0, 0.01);
}

}  // namespace
}  // namespace libfloor
