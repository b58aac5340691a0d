// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/orientation_filter.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

namespace {
constexpr Vector3 kWorldUp{0.0, 0.0, 1.0};
}

void OrientationFilter::pushAccelerometer(double tS, const Vector3& a) noexcept {
    const double n = norm(a);
    if (!std::isfinite(tS) || !isFinite(a) || !(n > 1e-6)) {
        ++m_ignored;
        return;
    }
    const Vector3 measuredUp = a * (1.0 / n);
    if (!m_initialized) {
        m_q = rotationBetween(measuredUp, kWorldUp);  // (2.46)
        m_initialized = true;
        m_hasAccelT = true;
        m_lastAccelT = tS;
        return;
    }
    double dt = m_hasAccelT ? tS - m_lastAccelT : m_config.kappaIntervalS;
    if (!(dt > 0.0)) {
        ++m_ignored;
        return;
    }
    m_hasAccelT = true;
    m_lastAccelT = tS;
    if (std::abs(n - m_config.gravity) > m_config.maxGravityDeviation) return;
    dt = std::min(dt, 10.0 * m_config.kappaIntervalS);
    const double kappa = portable::pow(m_config.kappa, dt / m_config.kappaIntervalS);
    const Quaternion correction = rotationBetween(rotate(m_q, measuredUp), kWorldUp);
    m_q = normalized(slerp(Quaternion{}, correction, 1.0 - kappa) * m_q);
}

double OrientationFilter::pushGyroscope(double tS, const Vector3& omega) noexcept {
    if (!std::isfinite(tS) || !isFinite(omega)) {
        ++m_ignored;
        return 0.0;
    }
    if (m_hasGyro && !(tS > m_lastGyroT)) {
        ++m_ignored;
        return 0.0;
    }
    const bool integrate = m_hasGyro && m_initialized && tS - m_lastGyroT <= m_config.maxGapS;
    const double dt = tS - m_lastGyroT;
    const Vector3 previous = m_lastOmega;
    m_hasGyro = true;
    m_lastGyroT = tS;
    m_lastOmega = omega;
    if (!integrate) return 0.0;

    const Vector3 rotationDevice = (previous + omega) * (0.5 * dt);  // trapezoid
    const double aboutUp = rotate(m_q, rotationDevice)[2];
    m_q = normalized(m_q * fromRotationVector(rotationDevice));
    return aboutUp;
}

Vector3 OrientationFilter::upInDevice() const noexcept { return rotate(conjugate(m_q), kWorldUp); }

double OrientationFilter::tiltRad() const noexcept {
    return portable::acos(std::clamp(upInDevice()[2], -1.0, 1.0));
}

}  // namespace libfloor::rt
