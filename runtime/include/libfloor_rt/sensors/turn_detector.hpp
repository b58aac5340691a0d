// SPDX-License-Identifier: Apache-2.0
#pragma once

// Turn detection with tilt compensation (thesis 2.4.2): the gyroscope's rotation projected onto
// the gravity axis by the complementary orientation filter, cumulated between filter updates
// ((2.50): θ_t = Σ Δt·ω[n]) and in total ((2.51), relative to the start). Works for a phone held
// in any pose in front of the body, unlike integrating the raw z axis (which reads
// sin 45°·3600° ≈ 2546° for ten turns at 45° tilt).

#include <libfloor_rt/sensors/orientation_filter.hpp>

namespace libfloor::rt {

class TurnDetector {
public:
    explicit TurnDetector(OrientationFilterConfig config = {}) noexcept : m_filter(config) {}

    void pushAccelerometer(double tS, const Vector3& a) noexcept { m_filter.pushAccelerometer(tS, a); }
    void pushGyroscope(double tS, const Vector3& omega) noexcept {
        const double d = m_filter.pushGyroscope(tS, omega);
        m_sinceTake += d;
        m_total += d;
    }

    // The heading change (radians, counter-clockwise positive) since the previous call.
    double takeHeadingChange() noexcept {
        const double d = m_sinceTake;
        m_sinceTake = 0.0;
        return d;
    }

    double pendingHeadingChange() const noexcept { return m_sinceTake; }
    double totalHeadingChange() const noexcept { return m_total; }  // unwrapped, since the start
    const OrientationFilter& orientation() const noexcept { return m_filter; }

private:
    OrientationFilter m_filter;
    double m_sinceTake = 0.0;
    double m_total = 0.0;
};

}  // namespace libfloor::rt
