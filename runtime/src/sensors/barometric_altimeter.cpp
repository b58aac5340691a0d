// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/barometric_altimeter.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <cmath>

namespace libfloor::rt {

namespace {
using A = StandardAtmosphere;
constexpr double kExponent = A::kGravity * A::kMolarMass / (A::kGasConstant * A::kLapseRate);  // ≈ 5.255
}  // namespace

double altitudeFromPressure(double hPa, double referenceHpa) noexcept {
    return (A::kT0 / A::kLapseRate) * (portable::pow(hPa / referenceHpa, -1.0 / kExponent) - 1.0);
}

double pressureFromAltitude(double metres, double referenceHpa) noexcept {
    return referenceHpa * portable::pow(A::kT0 / (A::kT0 + A::kLapseRate * metres), kExponent);
}

double pressureSensitivity(double metres) noexcept {
    const double t = A::kT0 + A::kLapseRate * metres;
    return -(A::kGravity * A::kMolarMass * A::kP0 * A::kT0 / (A::kGasConstant * t * t)) *
           portable::pow(A::kT0 / t, kExponent - 1.0);
}

std::optional<AltitudeReading> BarometricAltimeter::pushPressure(double tS, double hPa) noexcept {
    if (!std::isfinite(tS) || !std::isfinite(hPa) || !(hPa > 0.0)) return std::nullopt;
    if (m_firstT && tS < m_lastT) return std::nullopt;
    if (!m_firstT) m_firstT = tS;
    if (tS - *m_firstT < m_config.startupDiscardS) {
        m_lastT = tS;
        return std::nullopt;
    }
    if (!m_reference) {
        m_reference = hPa;
        m_smoothed = hPa;
    } else if (tS - m_lastT > m_config.maxGapS) {
        m_smoothed = hPa;
    } else {
        const double alpha = 1.0 - portable::exp(-(tS - m_lastT) / m_config.smoothingTauS);
        m_smoothed += (hPa - m_smoothed) * alpha;
    }
    m_lastT = tS;
    m_last = AltitudeReading{tS, altitudeFromPressure(m_smoothed, *m_reference), m_smoothed};
    return m_last;
}

void BarometricAltimeter::rebase() noexcept {
    if (m_reference) m_reference = m_smoothed;
}

}  // namespace libfloor::rt
