// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/gps_observation.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <cmath>

namespace libfloor::rt {

PlanPosition toPlan(const GeoReference& r, double latitudeDeg, double longitudeDeg, double altitudeM) noexcept {
    const double east = (longitudeDeg - r.longitudeDeg) * portable::cos(r.latitudeDeg * kDegToRad) * kMetresPerDegree;
    const double north = (latitudeDeg - r.latitudeDeg) * kMetresPerDegree;
    const double c = portable::cos(r.rotationRad);
    const double s = portable::sin(r.rotationRad);
    return {r.x + c * east - s * north, r.y + s * east + c * north, r.z + (altitudeM - r.altitudeM)};
}

bool FreshGpsFix::onFix(const GpsFixEvent& fix) noexcept {
    if (!std::isfinite(fix.latitudeDeg) || !std::isfinite(fix.longitudeDeg) || !std::isfinite(fix.accuracyM)) return false;
    if (std::abs(fix.latitudeDeg) > 90.0 || std::abs(fix.longitudeDeg) > 180.0) return false;
    if (!(fix.accuracyM > 0.0) || fix.accuracyM > m_config.maxAccuracyM) return false;
    if (m_fix && fix.time.tMs < m_fix->time.tMs) return false;
    m_fix = fix;
    m_taken = false;
    return true;
}

std::optional<GpsFixEvent> FreshGpsFix::take(std::int64_t nowMs) noexcept {
    if (!m_fix || m_taken || nowMs - m_fix->time.tMs > m_config.maxAgeMs) return std::nullopt;
    m_taken = true;
    return m_fix;
}

}  // namespace libfloor::rt
