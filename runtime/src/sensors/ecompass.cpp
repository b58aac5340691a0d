// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/ecompass.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <cmath>

namespace libfloor::rt {

std::optional<CompassReading> ECompass::pushMagnetometer(double tS, const Vector3& field, const Vector3& upDevice,
                                                         double gyroHeadingRad) noexcept {
    if (!std::isfinite(tS) || !isFinite(field) || !isFinite(upDevice) || !std::isfinite(gyroHeadingRad)) return std::nullopt;
    if (m_started && tS < m_lastT) return std::nullopt;
    const bool restart = !m_started || tS - m_lastT > m_config.maxGapS;
    if (restart) {
        m_field = field;
    } else {
        const double alpha = 1.0 - portable::exp(-(tS - m_lastT) / m_config.smoothingTauS);
        m_field = m_field + (field - m_field) * alpha;
    }
    m_started = true;
    m_lastT = tS;

    const Vector3 up = normalizedOr(upDevice, {0.0, 0.0, 1.0});
    const Vector3 east = normalizedOr(cross(m_field, up), {0.0, 0.0, 0.0});
    if (norm(east) == 0.0) return std::nullopt;
    const Vector3 north = cross(up, east);
    const Vector3 forward = m_config.forwardAxis - up * dot(m_config.forwardAxis, up);
    if (norm(forward) < 1e-6) return std::nullopt;  // forward axis vertical: no azimuth

    CompassReading r;
    r.tS = tS;
    r.azimuthRad = portable::atan2(dot(forward, east), dot(forward, north));
    r.headingRad = wrapAngle(m_config.northAngleRad - r.azimuthRad);
    r.magnitudeUt = norm(m_field);

    const double offset = angleDifference(gyroHeadingRad, r.headingRad);
    if (restart || std::abs(angleDifference(m_runOffset, offset)) > m_config.stableToleranceRad ||
        std::abs(r.magnitudeUt - m_runMagnitude) > m_config.magnitudeToleranceUt) {
        m_runStartT = tS;
        m_runOffset = offset;
        m_runMagnitude = r.magnitudeUt;
    }
    r.stableForS = tS - m_runStartT;
    r.stable = r.stableForS >= m_config.stableWindowS;
    m_last = r;
    return r;
}

}  // namespace libfloor::rt
