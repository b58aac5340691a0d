// SPDX-License-Identifier: Apache-2.0
// Thesis table A.1 (fs = 100 Hz) reproduced from the cut-off frequencies by the bilinear
// transform. The printed table is legible in the thesis text (L13465-13513); Q = 1/sqrt(2)
// reproduces its 4 decimals for the low- and high-pass, Q = 1.5 for the band-pass.
#include <libfloor_rt/sensors/biquad.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace libfloor::rt {
namespace {

void expectTable(const BiquadCoefficients& c, double a1, double a2, double b0, double b1, double b2) {
    constexpr double kHalfLastDigit = 0.5e-4;
    EXPECT_NEAR(c.a1, a1, kHalfLastDigit);
    EXPECT_NEAR(c.a2, a2, kHalfLastDigit);
    EXPECT_NEAR(c.b0, b0, kHalfLastDigit);
    EXPECT_NEAR(c.b1, b1, kHalfLastDigit);
    EXPECT_NEAR(c.b2, b2, kHalfLastDigit);
}

TEST(SensorBiquad, ReproducesThesisTableA1) {
    expectTable(designLowPass(100.0, 3.0), -1.7347, 0.7660, 0.0078, 0.0156, 0.0078);       // IIR low-pass, HLL low stages
    expectTable(designBandPass(100.0, 2.0, 1.5), -1.9047, 0.9198, 0.0401, 0.0000, -0.0401);  // IIR band-pass
    expectTable(designHighPass(100.0, 1.0), -1.9112, 0.9150, 0.9565, -1.9131, 0.9565);     // HLL high stage
}

TEST(SensorBiquad, GainsAreWhereTheDesignSaysAndSettlingRemovesTheTransient) {
    EXPECT_NEAR(dcGain(designLowPass(100.0, 3.0)), 1.0, 1e-12);
    EXPECT_NEAR(dcGain(designHighPass(100.0, 1.0)), 0.0, 1e-12);
    // A 2 Hz sine through the band-pass centred at 2 Hz keeps its amplitude.
    Biquad bp(designBandPass(100.0, 2.0, 1.5));
    double peak = 0.0;
    for (int n = 0; n < 2000; ++n) {
        const double y = bp.process(std::sin(2.0 * std::numbers::pi * 2.0 * n / 100.0));
        if (n > 1000) peak = std::max(peak, std::abs(y));
    }
    EXPECT_NEAR(peak, 1.0, 0.01);
    // Settled at 9.81 the high-pass outputs 0 from the first sample on.
    Biquad hp(designHighPass(100.0, 1.0));
    hp.settleTo(9.81);
    EXPECT_NEAR(hp.process(9.81), 0.0, 1e-12);
}

}  // namespace
}  // namespace libfloor::rt
