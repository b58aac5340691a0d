// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/rotation_heading.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace libfloor::rt {
namespace {

constexpr double kPi = std::numbers::pi;

// The rotation vector (x, y, z of the unit quaternion) of a rotation by `angle` about `axis`.
std::array<double, 3> rotationVector(std::array<double, 3> axis, double angle) {
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    const double s = std::sin(angle / 2.0) / n;
    return {axis[0] * s, axis[1] * s, axis[2] * s};
}

// q1 · q2 on rotation vectors with w ≥ 0 (both given by their vector parts).
std::array<double, 3> compose(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const double aw = std::sqrt(1.0 - a[0] * a[0] - a[1] * a[1] - a[2] * a[2]);
    const double bw = std::sqrt(1.0 - b[0] * b[0] - b[1] * b[1] - b[2] * b[2]);
    std::array<double, 3> v{aw * b[0] + bw * a[0] + a[1] * b[2] - a[2] * b[1], aw * b[1] + bw * a[1] + a[2] * b[0] - a[0] * b[2],
                            aw * b[2] + bw * a[2] + a[0] * b[1] - a[1] * b[0]};
    const double w = aw * bw - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
    if (w < 0.0) v = {-v[0], -v[1], -v[2]};
    return v;
}

TEST(RotationHeading, FlatPhoneFacesWhereItsTopPoints) {
    // Identity: the top (device y) points north.
    EXPECT_NEAR(*walkingAzimuthRad({0.0, 0.0, 0.0}), 0.0, 1e-12);
    // Turned 90° counter-clockwise about up: the top points west, azimuth −90°.
    EXPECT_NEAR(*walkingAzimuthRad(rotationVector({0, 0, 1}, kPi / 2)), -kPi / 2, 1e-9);
    // Turned 30° clockwise: azimuth +30° (north-east-ish).
    EXPECT_NEAR(*walkingAzimuthRad(rotationVector({0, 0, 1}, -kPi / 6)), kPi / 6, 1e-9);
}

TEST(RotationHeading, TiltedTowardsTheFaceKeepsTheDirection) {
    // Heading 40° east of north, then the top lifted by 0°, 45°, 80° and 90° (upright, screen to the face).
    const std::array<double, 3> yaw = rotationVector({0, 0, 1}, -40.0 * kPi / 180.0);
    for (const double pitchDeg : {0.0, 45.0, 80.0, 90.0}) {
        const std::array<double, 3> pitch = rotationVector({1, 0, 0}, pitchDeg * kPi / 180.0);
        const auto a = walkingAzimuthRad(compose(yaw, pitch));
        ASSERT_TRUE(a.has_value()) << pitchDeg;
        EXPECT_NEAR(*a, 40.0 * kPi / 180.0, 1e-9) << pitchDeg;
    }
}

TEST(RotationHeading, FaceDownOrNotARotationGivesNoDirection) {
    // Top lifted 135°: screen facing down and away; y − z is almost vertical.
    const auto faceDown = walkingAzimuthRad(rotationVector({1, 0, 0}, 135.0 * kPi / 180.0));
    EXPECT_FALSE(faceDown.has_value());
    EXPECT_FALSE(walkingAzimuthRad({0.9, 0.9, 0.0}).has_value());
    EXPECT_FALSE(walkingAzimuthRad({std::nan(""), 0.0, 0.0}).has_value());
}

TEST(RotationHeading, StepDirectionIsTheCircularMeanAndGoesStale) {
    RotationHeading heading;
    // Sway ±20° around due south (azimuth π): the mean must not wrap to 0.
    heading.push(0.0, rotationVector({0, 0, 1}, kPi - 20.0 * kPi / 180.0));
    heading.push(0.1, rotationVector({0, 0, 1}, -kPi + 20.0 * kPi / 180.0));
    const auto mean = heading.take(0.2, 0.5);
    ASSERT_TRUE(mean.has_value());
    EXPECT_NEAR(std::abs(*mean), kPi, 1e-9);
    // Nothing new: the last direction holds while it is fresh, then none.
    EXPECT_TRUE(heading.take(0.5, 0.5).has_value());
    EXPECT_FALSE(heading.take(0.7, 0.5).has_value());
    EXPECT_NEAR(planHeadingOfAzimuth(0.0, kPi / 2), kPi / 2, 1e-12);  // north is +y when north lies at +90°
}

}  // namespace
}  // namespace libfloor::rt
