// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/rotation_heading.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <cmath>

namespace libfloor::rt {

std::optional<double> walkingAzimuthRad(const std::array<double, 3>& rotationVector) noexcept {
    const double x = rotationVector[0], y = rotationVector[1], z = rotationVector[2];
    const double ww = 1.0 - x * x - y * y - z * z;
    if (!std::isfinite(ww) || ww < -1e-6) return std::nullopt;
    const double w = std::sqrt(std::max(0.0, ww));
    // Columns of the device-to-earth rotation matrix: the device's y and z axes in east/north.
    const double yEast = 2.0 * (x * y - z * w), yNorth = 1.0 - 2.0 * (x * x + z * z);
    const double zEast = 2.0 * (x * z + y * w), zNorth = 2.0 * (y * z - x * w);
    const double east = yEast - zEast, north = yNorth - zNorth;
    // Below about 17° from vertical neither axis says where the walker goes (face down).
    if (east * east + north * north < 0.09) return std::nullopt;
    return portable::atan2(east, north);
}

void RotationHeading::push(double tS, const std::array<double, 3>& rotationVector) noexcept {
    const std::optional<double> a = walkingAzimuthRad(rotationVector);
    if (!a) return;
    m_sin += portable::sin(*a);
    m_cos += portable::cos(*a);
    m_lastS = tS;
    m_last = a;
}

std::optional<double> RotationHeading::take(double nowS, double maxAgeS) noexcept {
    std::optional<double> mean;
    if (m_lastS && nowS - *m_lastS <= maxAgeS) {
        if (m_sin * m_sin + m_cos * m_cos > 1e-12) mean = portable::atan2(m_sin, m_cos);
        else mean = m_last;
    }
    m_sin = m_cos = 0.0;
    return mean;
}

}  // namespace libfloor::rt
