// SPDX-License-Identifier: Apache-2.0
#pragma once

// The device's tilt (where "up" is in the device frame) by the thesis's quaternion
// complementary filter (2.45)-(2.49): the gyroscope propagates the orientation, the
// accelerometer pulls it towards its measured gravity direction with weight 1 - κ, κ = 0.998.
// Two choices the thesis leaves open are fixed here:
//  - body frame: the gyroscope's rotation is applied on the right (q ← q ⊗ Δq), q rotating
//    device vectors into the world frame (world z up);
//  - the accelerometer correction rotates only the tilt (the shortest rotation that brings the
//    measured up vector onto world z) and is applied by slerp, as (2.49) recommends, so that the
//    heading about world z is never pulled anywhere.
// κ is a per-sample weight; the thesis gives no rate, so it is taken per 10 ms (100 Hz) and
// scaled to the actual sample interval (κ^(Δt/10 ms)): a time constant of about 5 s at any rate.

#include <libfloor_rt/sensors/quaternion.hpp>
#include <libfloor_rt/sensors/vector3.hpp>

#include <cstddef>

namespace libfloor::rt {

struct OrientationFilterConfig {
    double kappa = 0.998;          // per reference interval
    double kappaIntervalS = 0.01;  // the interval κ refers to
    double maxGapS = 0.5;          // a longer gyroscope gap is not integrated across
    // Accelerometer readings whose magnitude is this far from gravity say little about the tilt
    // (shaking, centripetal force): they do not correct.
    double maxGravityDeviation = 4.0;  // m/s²
    double gravity = 9.80665;
};

class OrientationFilter {
public:
    explicit OrientationFilter(OrientationFilterConfig config = {}) noexcept : m_config(config) {}

    void pushAccelerometer(double tS, const Vector3& a) noexcept;

    // Integrates the rotation since the previous gyroscope sample (trapezoid rule, (2.37)) and
    // returns that rotation's component about world up, in radians (counter-clockwise seen from
    // above positive). 0 before the first accelerometer sample or across a gap.
    double pushGyroscope(double tS, const Vector3& omega) noexcept;

    bool initialized() const noexcept { return m_initialized; }
    const Quaternion& orientation() const noexcept { return m_q; }
    Vector3 upInDevice() const noexcept;  // unit vector
    double tiltRad() const noexcept;      // angle between device z and up
    std::size_t ignoredSamples() const noexcept { return m_ignored; }

private:
    OrientationFilterConfig m_config;
    Quaternion m_q;
    bool m_initialized = false;
    bool m_hasAccelT = false;
    double m_lastAccelT = 0.0;
    bool m_hasGyro = false;
    double m_lastGyroT = 0.0;
    Vector3 m_lastOmega{};
    std::size_t m_ignored = 0;
};

}  // namespace libfloor::rt
