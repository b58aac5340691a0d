// SPDX-License-Identifier: Apache-2.0
#pragma once

// The walking direction from the phone's rotation vector (Android TYPE_ROTATION_VECTOR, the
// phone's own fusion of gyroscope, accelerometer and compass). The thesis integrates the
// gyroscope from an unknown start heading (2.4.2) and weighs a separate eCompass (2.5); the
// rotation vector gives an absolute heading at every step, and its errors (a disturbed compass
// indoors) change slowly, so the filter carries them as a per-particle bias (motion_models.hpp).
//
// The phone is assumed in front of the body with its top towards the walking direction, from
// flat (screen up) to upright (screen towards the face): the direction is the horizontal part of
// the device's y axis minus its z axis in the earth frame, which is never degenerate over that
// range (flat: y alone; upright: −z alone).

#include <libfloor_rt/sensors/sensor_events.hpp>

#include <optional>

namespace libfloor::rt {

// Azimuth of the walking direction, radians clockwise from magnetic north, or none when the
// phone's pose gives no horizontal direction (face down, or the vector is not a rotation).
std::optional<double> walkingAzimuthRad(const std::array<double, 3>& rotationVector) noexcept;

// Plan heading (counter-clockwise from the plan's +x axis) of an azimuth, for a plan whose north
// lies at `northAngleRad` counter-clockwise from +x.
inline double planHeadingOfAzimuth(double azimuthRad, double northAngleRad) noexcept { return northAngleRad - azimuthRad; }

// The circular mean of the walking azimuths since the last take: the direction of one step is
// the mean over the step, not the sway of the phone at its end.
class RotationHeading {
public:
    void push(double tS, const std::array<double, 3>& rotationVector) noexcept;
    // The mean since the previous take, when some sample came in at most `maxAgeS` before `nowS`.
    std::optional<double> take(double nowS, double maxAgeS) noexcept;
    bool seen() const noexcept { return m_lastS.has_value(); }

private:
    double m_sin = 0.0, m_cos = 0.0;
    std::optional<double> m_lastS;
    std::optional<double> m_last;  // the latest azimuth, for updates with no sample since the previous one
};

}  // namespace libfloor::rt
