// SPDX-License-Identifier: Apache-2.0
// libfloor_rt/portable_math.hpp: close to the C library's functions, C's answers at the special
// values, and the same bits on every platform (the checksum below is what the 64-bit, 32-bit and
// WebAssembly builds all compute).
#include <libfloor_rt/portable_math.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace {

namespace pm = libfloor::rt::portable;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Distance in units in the last place between two finite doubles: their bits as integers, with
// the negative ones mirrored so that the integers are in the order of the doubles.
std::uint64_t ulpsBetween(double a, double b) {
    if (a == b) return 0;
    const auto ordered = [](double v) {
        const auto i = std::bit_cast<std::int64_t>(v);
        return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
    };
    const std::int64_t x = ordered(a), y = ordered(b);
    return x > y ? static_cast<std::uint64_t>(x) - static_cast<std::uint64_t>(y)
                 : static_cast<std::uint64_t>(y) - static_cast<std::uint64_t>(x);
}

// A reproducible sweep of `count` points over [lo, hi] (no random engine: the points themselves
// must be the same on every platform).
template <typename Check>
void sweep(double lo, double hi, int count, Check check) {
    for (int i = 0; i <= count; ++i) check(lo + (hi - lo) * (static_cast<double>(i) / count) + 1e-7 * (i % 7));
}

struct Worst {
    std::uint64_t ulps = 0;
    double at = 0.0;
    void see(double x, double ours, double reference) {
        const std::uint64_t d = ulpsBetween(ours, reference);
        if (d > ulps) {
            ulps = d;
            at = x;
        }
    }
};

TEST(PortableMath, StaysWithinThreeUlpsOfTheCLibrary) {
    struct Case {
        const char* name;
        std::function<double(double)> ours, reference;
        double lo, hi;
    };
    const Case cases[] = {
        {"exp", [](double x) { return pm::exp(x); }, [](double x) { return std::exp(x); }, -700.0, 700.0},
        {"exp", [](double x) { return pm::exp(x); }, [](double x) { return std::exp(x); }, -1.0, 1.0},
        {"log", [](double x) { return pm::log(x); }, [](double x) { return std::log(x); }, 1e-6, 4.0},
        {"log", [](double x) { return pm::log(x); }, [](double x) { return std::log(x); }, 1.0, 1e12},
        {"log10", [](double x) { return pm::log10(x); }, [](double x) { return std::log10(x); }, 1e-3, 1e6},
        {"sin", [](double x) { return pm::sin(x); }, [](double x) { return std::sin(x); }, -10.0, 10.0},
        {"sin", [](double x) { return pm::sin(x); }, [](double x) { return std::sin(x); }, -1e5, 1e5},
        {"cos", [](double x) { return pm::cos(x); }, [](double x) { return std::cos(x); }, -10.0, 10.0},
        {"cos", [](double x) { return pm::cos(x); }, [](double x) { return std::cos(x); }, -1e5, 1e5},
        {"atan", [](double x) { return pm::atan(x); }, [](double x) { return std::atan(x); }, -4.0, 4.0},
        {"atan", [](double x) { return pm::atan(x); }, [](double x) { return std::atan(x); }, -1e6, 1e6},
        {"atan2(y, 0.7)", [](double y) { return pm::atan2(y, 0.7); }, [](double y) { return std::atan2(y, 0.7); }, -5.0, 5.0},
        {"atan2(0.3, x)", [](double x) { return pm::atan2(0.3, x); }, [](double x) { return std::atan2(0.3, x); }, -5.0, 5.0},
        {"asin", [](double x) { return pm::asin(x); }, [](double x) { return std::asin(x); }, -1.0, 1.0},
        {"acos", [](double x) { return pm::acos(x); }, [](double x) { return std::acos(x); }, -1.0, 1.0},
        {"pow(x, 0.19)", [](double x) { return pm::pow(x, 0.19); }, [](double x) { return std::pow(x, 0.19); }, 0.5, 2.0},
        {"pow(0.998, y)", [](double y) { return pm::pow(0.998, y); }, [](double y) { return std::pow(0.998, y); }, 0.0, 100.0},
        {"hypot(x, 3.3)", [](double x) { return pm::hypot(x, 3.3); }, [](double x) { return std::hypot(x, 3.3); }, -50.0, 50.0},
    };
    for (const Case& c : cases) {
        Worst worst;
        sweep(c.lo, c.hi, 200000, [&](double x) { worst.see(x, c.ours(x), c.reference(x)); });
        EXPECT_LE(worst.ulps, 3u) << c.name << " over [" << c.lo << ", " << c.hi << "] at " << worst.at;
    }
}

TEST(PortableMath, GivesCsAnswersAtTheSpecialValues) {
    EXPECT_EQ(pm::exp(0.0), 1.0);
    EXPECT_EQ(pm::exp(-kInf), 0.0);
    EXPECT_EQ(pm::exp(kInf), kInf);
    EXPECT_EQ(pm::exp(710.0), kInf);
    EXPECT_EQ(pm::exp(-746.0), 0.0);
    EXPECT_GT(pm::exp(-745.0), 0.0);  // the smallest subnormal
    EXPECT_TRUE(std::isnan(pm::exp(kNaN)));
    EXPECT_EQ(pm::log(1.0), 0.0);
    EXPECT_EQ(pm::log(0.0), -kInf);
    EXPECT_EQ(pm::log(kInf), kInf);
    EXPECT_TRUE(std::isnan(pm::log(-1.0)));
    EXPECT_NEAR(pm::log(std::numeric_limits<double>::denorm_min()), std::log(std::numeric_limits<double>::denorm_min()), 1e-12);
    for (int k = -5; k <= 22; ++k) EXPECT_EQ(pm::log10(std::pow(10.0, k)), k) << "10^" << k;  // ticks rely on it
    EXPECT_EQ(pm::pow(10.0, -3.0), 0.001);
    EXPECT_EQ(pm::pow(-2.0, 3.0), -8.0);
    EXPECT_EQ(pm::pow(-0.0, -3.0), -kInf);
    EXPECT_EQ(pm::pow(0.0, 2.0), 0.0);
    EXPECT_EQ(pm::pow(kNaN, 0.0), 1.0);
    EXPECT_EQ(pm::pow(1.0, kNaN), 1.0);
    EXPECT_EQ(pm::pow(0.5, kInf), 0.0);
    EXPECT_EQ(pm::pow(2.0, -kInf), 0.0);
    EXPECT_TRUE(std::isnan(pm::pow(-8.0, 1.0 / 3.0)));
    EXPECT_EQ(pm::sin(0.0), 0.0);
    EXPECT_TRUE(std::signbit(pm::sin(-0.0)));
    EXPECT_EQ(pm::cos(0.0), 1.0);
    EXPECT_TRUE(std::isnan(pm::sin(kInf)));
    EXPECT_TRUE(std::isnan(pm::cos(kNaN)));
    const double farOut = pm::sin(1e300);
    EXPECT_TRUE(farOut >= -1.0 && farOut <= 1.0);
    EXPECT_EQ(pm::atan2(0.0, -0.0), pm::atan2(0.0, -1.0));
    EXPECT_DOUBLE_EQ(pm::atan2(0.0, -1.0), std::acos(-1.0));
    EXPECT_TRUE(std::signbit(pm::atan2(-0.0, 1.0)));
    EXPECT_DOUBLE_EQ(pm::atan2(kInf, -kInf), 3.0 * std::atan(1.0));
    EXPECT_DOUBLE_EQ(pm::atan2(-1.0, 0.0), -2.0 * std::atan(1.0));
    EXPECT_EQ(pm::atan2(1.0, kInf), 0.0);
    EXPECT_TRUE(std::isnan(pm::atan2(kNaN, 1.0)));
    EXPECT_TRUE(std::isnan(pm::asin(1.5)));
    EXPECT_EQ(pm::acos(1.0), 0.0);
    EXPECT_DOUBLE_EQ(pm::asin(1.0), 2.0 * std::atan(1.0));
    EXPECT_EQ(pm::hypot(3.0, 4.0), 5.0);
    EXPECT_EQ(pm::hypot(kNaN, kInf), kInf);
    EXPECT_TRUE(std::isnan(pm::hypot(kNaN, 1.0)));
    EXPECT_DOUBLE_EQ(pm::hypot(1e300, 1e300), std::sqrt(2.0) * 1e300);
    EXPECT_DOUBLE_EQ(pm::hypot(1e-300, 1e-300), std::sqrt(2.0) * 1e-300);
    EXPECT_EQ(pm::hypot(1e200, 1e-200), 1e200);
}

// FNV-1a over the bits of every function on a fixed sweep. Each build (x86-64, 32-bit x86 with
// SSE arithmetic, WebAssembly) must compute the same value; a C library's functions would not.
TEST(PortableMath, GivesTheSameBitsOnEveryPlatform) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    const auto mix = [&](double v) {
        hash ^= std::bit_cast<std::uint64_t>(v);
        hash *= 0x100000001b3ull;
    };
    sweep(-40.0, 40.0, 20000, [&](double x) {
        double s = 0.0, c = 0.0;
        pm::sincos(x, s, c);
        mix(s);
        mix(c);
        mix(pm::exp(x));
        mix(pm::log(std::abs(x) + 1e-3));
        mix(pm::log10(std::abs(x) + 1e-3));
        mix(pm::atan2(x, 1.7));
        mix(pm::atan(x));
        mix(pm::asin(x / 40.0));
        mix(pm::acos(x / 40.0));
        mix(pm::pow(std::abs(x) + 0.5, 0.19));
        mix(pm::hypot(x, 2.5));
    });
    EXPECT_EQ(hash, 11524139788546708661ull) << std::hex << "checksum 0x" << hash;
}

}  // namespace
