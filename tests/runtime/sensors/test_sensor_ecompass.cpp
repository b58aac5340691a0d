// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/angles.hpp>
#include <libfloor_rt/sensors/ecompass.hpp>
#include <libfloor_rt/sensors/quaternion.hpp>

#include <gtest/gtest.h>

namespace libfloor::rt {
namespace {

// World frame x east, y north, z up; a field of 20 µT north and 40 µT down (inclination ≈63°).
constexpr Vector3 kField{0.0, 20.0, -40.0};

// The phone walks towards azimuth `azimuthDeg` (clockwise from north), top edge forward,
// tilted up by `tiltDeg` for viewing.
Quaternion phonePose(double azimuthDeg, double tiltDeg) {
    const Quaternion yaw = fromAxisAngle({0.0, 0.0, 1.0}, -azimuthDeg * kDegToRad);
    const Quaternion tilt = fromAxisAngle({1.0, 0.0, 0.0}, tiltDeg * kDegToRad);
    return yaw * tilt;
}

TEST(SensorECompass, TiltCompensatedHeadingInThePlanFrame) {
    for (const double northDeg : {90.0, 30.0}) {
        for (const double azimuth : {0.0, 45.0, 100.0, 200.0, 315.0}) {
            for (const double tilt : {0.0, 30.0, 50.0}) {
                ECompassConfig config;
                config.northAngleRad = northDeg * kDegToRad;
                ECompass compass(config);
                const Quaternion pose = phonePose(azimuth, tilt);
                const Vector3 up = rotate(conjugate(pose), {0.0, 0.0, 1.0});
                const auto r = compass.pushMagnetometer(0.0, rotate(conjugate(pose), kField), up, 0.0);
                ASSERT_TRUE(r);
                EXPECT_NEAR(angleDifference(r->azimuthRad, azimuth * kDegToRad), 0.0, 1e-9);
                EXPECT_NEAR(angleDifference(r->headingRad, (northDeg - azimuth) * kDegToRad), 0.0, 1e-9);
                EXPECT_NEAR(r->magnitudeUt, norm(kField), 1e-9);
            }
        }
    }
}

TEST(SensorECompass, StableOnlyAfterThreeUndisturbedSeconds) {
    ECompass compass;
    const Quaternion pose = phonePose(30.0, 40.0);
    const Vector3 up = rotate(conjugate(pose), {0.0, 0.0, 1.0});
    const Vector3 field = rotate(conjugate(pose), kField);
    std::optional<CompassReading> r;
    for (int i = 0; i <= 290; ++i) r = compass.pushMagnetometer(i * 0.01, field, up, 0.0);
    EXPECT_FALSE(r->stable);
    for (int i = 291; i <= 310; ++i) r = compass.pushMagnetometer(i * 0.01, field, up, 0.0);
    EXPECT_TRUE(r->stable);
    // A radiator: 25 µT more along device x. Unstable at once, stable again 3 s after it settled.
    const Vector3 disturbed = field + Vector3{25.0, 0.0, 0.0};
    double t = 3.2;
    for (; t < 4.2; t += 0.01) r = compass.pushMagnetometer(t, disturbed, up, 0.0);
    EXPECT_FALSE(r->stable);
    for (; t < 6.2; t += 0.01) r = compass.pushMagnetometer(t, disturbed, up, 0.0);
    EXPECT_FALSE(r->stable);  // the low-pass settles within ≈0.2 s, then 3 s must pass
    for (; t < 7.0; t += 0.01) r = compass.pushMagnetometer(t, disturbed, up, 0.0);
    EXPECT_TRUE(r->stable);
    // The compass turning while the gyroscope does not: unstable.
    const Vector3 turned = rotate(conjugate(phonePose(80.0, 40.0)), kField);
    for (double end = t + 0.5; t < end; t += 0.01) r = compass.pushMagnetometer(t, turned, rotate(conjugate(phonePose(80.0, 40.0)), {0, 0, 1}), 0.0);
    EXPECT_FALSE(r->stable);
    EXPECT_FALSE(compass.pushMagnetometer(t, {std::nan(""), 0.0, 0.0}, up, 0.0));
}

}  // namespace
}  // namespace libfloor::rt
