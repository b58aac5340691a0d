// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/barometric_altimeter.hpp>

#include "synthetic_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace libfloor::rt {
namespace {

TEST(SensorBarometer, StandardAtmosphereMatchesThesisTable23) {
    EXPECT_NEAR(pressureFromAltitude(0.0), 1013.25, 1e-9);
    EXPECT_NEAR(pressureFromAltitude(200.0), 989.56, 0.01);
    EXPECT_NEAR(pressureFromAltitude(400.0), 966.53, 0.01);
    EXPECT_NEAR(pressureFromAltitude(600.0), 944.13, 0.01);
    EXPECT_NEAR(pressureSensitivity(0.0), -0.120, 0.0005);
    EXPECT_NEAR(1.0 / std::abs(pressureSensitivity(200.0)), 8.56, 0.01);
    EXPECT_NEAR(1.0 / std::abs(pressureSensitivity(600.0)), 9.05, 0.01);
    EXPECT_NEAR(altitudeFromPressure(pressureFromAltitude(123.4, 990.0), 990.0), 123.4, 1e-9);
}

// 10 s standing (the first 3 s with the start-up jump of about a floor), a climb of 0.3 m/s
// for 20 s (6 m), then standing; 25 Hz, 0.01 hPa noise.
TEST(SensorBarometer, RampGivesTheClimbWithTheSmoothingDelay) {
    test::Noise noise(5);
    BarometricAltimeter altimeter;
    const double base = 1000.0;
    int outputsDuringStartup = 0;
    double maxRampError = 0.0;
    std::optional<AltitudeReading> last;
    for (int i = 0; i < 25 * 50; ++i) {
        const double t = i / 25.0;
        double h = 0.0;
        if (t > 10.0) h = 0.3 * std::min(t - 10.0, 20.0);
        double p = pressureFromAltitude(h, base) + 0.01 * noise.normal();
        if (t < 3.0) p += 0.4;  // start-up artefact (≈3.4 m)
        const auto r = altimeter.pushPressure(t, p);
        if (t < 5.0) {
            outputsDuringStartup += r.has_value();
            continue;
        }
        ASSERT_TRUE(r);
        last = r;
        // On the steady part of the ramp the smoothed altitude lags by exactly τ.
        if (t > 10.0 + 5.0 && t < 30.0) {
            const double expected = 0.3 * (t - 10.0 - altimeter.delayS());
            maxRampError = std::max(maxRampError, std::abs(r->relativeAltitudeM - expected));
        }
    }
    EXPECT_EQ(outputsDuringStartup, 0);
    EXPECT_LT(maxRampError, 0.25);
    ASSERT_TRUE(last);
    EXPECT_NEAR(last->relativeAltitudeM, 6.0, 0.15);
    EXPECT_FALSE(altimeter.pushPressure(100.0, std::nan("")));
    EXPECT_FALSE(altimeter.pushPressure(10.0, 1000.0));  // time going back
}

}  // namespace
}  // namespace libfloor::rt
