// SPDX-License-Identifier: Apache-2.0
// Ten full turns on a simulated turntable in the three poses of thesis table 6.6 (flat,
// landscape 45°, portrait 45°) at its three rates (62.7, 122.5, 234.0 °/s), counter-clockwise
// then clockwise, as in the thesis's table 6.7 experiment.
#include <libfloor_rt/sensors/angles.hpp>
#include <libfloor_rt/sensors/turn_detector.hpp>

#include "synthetic_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace libfloor::rt {
namespace {

struct TurnResult {
    double ccwDeg = 0.0;    // after ten counter-clockwise turns
    double backDeg = 0.0;   // after ten clockwise turns more
    double rawZDeg = 0.0;   // naive integration of the gyroscope's z axis over the first part
    double tiltDeg = 0.0;
};

// `pose`: device → world rotation of the phone on the turntable.
TurnResult turnTable(const Quaternion& pose, double rateDegS, std::uint64_t seed) {
    test::Noise noise(seed);
    TurnDetector turns;
    TurnResult r;
    const Quaternion toDevice = conjugate(pose);
    const Vector3 gravityDevice = rotate(toDevice, {0.0, 0.0, 9.80665});
    double t = 0.0;
    const auto run = [&](double seconds, double rateRadS) {
        const Vector3 omegaDevice = rotate(toDevice, {0.0, 0.0, rateRadS});
        const double end = t + seconds;
        while (t < end) {
            const Vector3 a = gravityDevice + Vector3{0.1 * noise.normal(), 0.1 * noise.normal(), 0.1 * noise.normal()};
            const Vector3 w = omegaDevice + Vector3{0.005 * noise.normal(), 0.005 * noise.normal(), 0.005 * noise.normal()};
            turns.pushAccelerometer(t, a);
            turns.pushGyroscope(t, w);
            const double dt = noise.uniform(0.008, 0.012);
            r.rawZDeg += w[2] * dt * kRadToDeg;
            t += dt;
        }
    };
    const double rate = rateDegS * kDegToRad;
    run(2.0, 0.0);
    r.rawZDeg = 0.0;
    run(3600.0 / rateDegS, rate);
    r.ccwDeg = turns.totalHeadingChange() * kRadToDeg;
    const double rawAfterCcw = r.rawZDeg;
    r.tiltDeg = turns.orientation().tiltRad() * kRadToDeg;
    run(1.0, 0.0);
    run(3600.0 / rateDegS, -rate);
    r.backDeg = turns.totalHeadingChange() * kRadToDeg;
    r.rawZDeg = rawAfterCcw;
    return r;
}

TEST(SensorTurnDetector, TenTurnsInTheThreePosesOfTable66WithinTwoPercent) {
    const Quaternion flat{};
    const Quaternion landscape45 = fromAxisAngle({0.0, 1.0, 0.0}, 45.0 * kDegToRad);  // rolled about the long axis
    const Quaternion portrait45 = fromAxisAngle({1.0, 0.0, 0.0}, 45.0 * kDegToRad);   // top edge tilted up
    const struct { const char* name; Quaternion pose; double tilt; } poses[] = {
        {"flat", flat, 0.0}, {"landscape 45", landscape45, 45.0}, {"portrait 45", portrait45, 45.0}};
    std::uint64_t seed = 1;
    for (const auto& p : poses) {
        for (const double rate : {62.7, 122.5, 234.0}) {
            const TurnResult r = turnTable(p.pose, rate, seed++);
            EXPECT_NEAR(r.ccwDeg, 3600.0, 0.02 * 3600.0) << p.name << " at " << rate;
            EXPECT_NEAR(r.backDeg, 0.0, 0.02 * 3600.0) << p.name << " at " << rate;
            EXPECT_NEAR(r.tiltDeg, p.tilt, 2.0) << p.name;
            if (p.tilt > 0.0) {
                // What tilt compensation is for: the raw z axis reads cos 45° of the turn (≈2546°).
                EXPECT_NEAR(r.rawZDeg, 3600.0 * std::cos(45.0 * kDegToRad), 40.0) << p.name;
            }
        }
    }
}

TEST(SensorTurnDetector, TakeReturnsTheChangeSinceTheLastTake) {
    TurnDetector turns;
    double t = 0.0;
    for (int i = 0; i < 100; ++i, t += 0.01) {
        turns.pushAccelerometer(t, {0.0, 0.0, 9.81});
        turns.pushGyroscope(t, {0.0, 0.0, std::numbers::pi / 2.0});  // 90°/s for 1 s
    }
    EXPECT_NEAR(turns.takeHeadingChange() * kRadToDeg, 89.1, 0.2);  // 99 intervals
    EXPECT_DOUBLE_EQ(turns.takeHeadingChange(), 0.0);
    turns.pushGyroscope(t, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
    turns.pushGyroscope(t - 1.0, {0.0, 0.0, 1.0});  // time going back: ignored
    EXPECT_DOUBLE_EQ(turns.takeHeadingChange(), 0.0);
    EXPECT_EQ(turns.orientation().ignoredSamples(), 2u);
}

}  // namespace
}  // namespace libfloor::rt
