// SPDX-License-Identifier: Apache-2.0
#pragma once

// GPS fixes for the filter: fixes whose own accuracy estimate is too poor are ignored (indoors
// they are wild, thesis L1071), a fix is used once and only while fresh, and a fix is mapped
// into floor-plan metres by the building's reference point and rotation ((2.13)-(2.15)).

#include <libfloor_rt/sensors/sensor_events.hpp>

#include <cstdint>
#include <optional>

namespace libfloor::rt {

struct GeoReference {
    double latitudeDeg = 0.0;   // this WGS-84 point ...
    double longitudeDeg = 0.0;
    double altitudeM = 0.0;
    double x = 0.0;             // ... is this floor-plan point
    double y = 0.0;
    double z = 0.0;
    double rotationRad = 0.0;   // plan rotation against east/north, counter-clockwise
};

struct PlanPosition {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

inline constexpr double kMetresPerDegree = 111132.95;  // 40 007 862 m / 360°, (2.13)

PlanPosition toPlan(const GeoReference& reference, double latitudeDeg, double longitudeDeg, double altitudeM) noexcept;

struct GpsGateConfig {
    double maxAccuracyM = 25.0;
    std::int64_t maxAgeMs = 2000;
};

class FreshGpsFix {
public:
    explicit FreshGpsFix(GpsGateConfig config = {}) noexcept : m_config(config) {}

    // Returns false when the fix is ignored (not finite, out of range or too inaccurate).
    bool onFix(const GpsFixEvent& fix) noexcept;
    // The newest accepted fix if fresh at `nowMs` and not taken before.
    std::optional<GpsFixEvent> take(std::int64_t nowMs) noexcept;

private:
    GpsGateConfig m_config;
    std::optional<GpsFixEvent> m_fix;
    bool m_taken = false;
};

}  // namespace libfloor::rt
