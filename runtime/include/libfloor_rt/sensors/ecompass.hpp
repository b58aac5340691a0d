// SPDX-License-Identifier: Apache-2.0
#pragma once

// eCompass (thesis 2.4.3): the magnetic field, low-passed as a vector (never as an angle, which
// wraps), projected onto the horizontal plane given by the orientation filter's up vector
// ((2.60): tilt compensation with the same rotation as the gyroscope), gives the azimuth of the
// phone's forward axis. The building's north angle turns it into a walking direction in the
// floor plan.
//
// Stability gate: indoors the reading is often distorted (railings, radiators, elevators), so a
// reading is marked stable only when, for the last `stableWindowS` (3 s, thesis final system),
// (a) the compass heading minus the gyroscope heading stayed within ±stableToleranceRad of its
// value at the start of that period (the gyroscope is trusted short-term, so a compass that
// turns differently is disturbed), and (b) the field magnitude stayed within
// ±magnitudeToleranceUt (undisturbed fields have a near-constant magnitude, thesis L2452).

#include <libfloor_rt/sensors/vector3.hpp>

#include <optional>

namespace libfloor::rt {

struct ECompassConfig {
    // Direction of magnetic north in the floor plan, radians counter-clockwise from the plan's
    // +x axis, declination included (π/2: plan +y is magnetic north). An input of the building.
    double northAngleRad = 1.5707963267948966;
    Vector3 forwardAxis{0.0, 1.0, 0.0};  // device axis pointing where the walker goes (top edge)
    double smoothingTauS = 0.125;        // vector low-pass; delay like the thesis's 250 ms moving average
    double stableWindowS = 3.0;
    double stableToleranceRad = 0.1745329252;  // 10°
    double magnitudeToleranceUt = 5.0;
    double maxGapS = 1.0;  // a longer magnetometer gap restarts the low-pass and the gate
};

struct CompassReading {
    double tS = 0.0;
    double azimuthRad = 0.0;  // forward axis, clockwise from magnetic north
    double headingRad = 0.0;  // walking direction in the floor plan, counter-clockwise from +x
    double magnitudeUt = 0.0;
    bool stable = false;
    double stableForS = 0.0;
};

class ECompass {
public:
    explicit ECompass(ECompassConfig config = {}) noexcept : m_config(config) {}

    // `upDevice`: the unit up vector in the device frame (OrientationFilter::upInDevice());
    // `gyroHeadingRad`: the cumulated gyroscope heading (TurnDetector::totalHeadingChange()).
    // Returns nothing for unusable input (not finite, field parallel to up).
    std::optional<CompassReading> pushMagnetometer(double tS, const Vector3& field, const Vector3& upDevice,
                                                   double gyroHeadingRad) noexcept;

    const std::optional<CompassReading>& last() const noexcept { return m_last; }

private:
    ECompassConfig m_config;
    bool m_started = false;
    double m_lastT = 0.0;
    Vector3 m_field{};
    double m_runStartT = 0.0;
    double m_runOffset = 0.0;
    double m_runMagnitude = 0.0;
    std::optional<CompassReading> m_last;
};

}  // namespace libfloor::rt
