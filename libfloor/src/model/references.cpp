// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/references.hpp>

#include <algorithm>
#include <iterator>

namespace libfloor {

std::optional<Vec2> interpolateWalk(const ReferenceWalk& walk, std::int64_t timeMs) {
    const auto& wps = walk.waypoints;
    if (wps.empty() || timeMs < wps.front().timeMs || timeMs > wps.back().timeMs) return std::nullopt;
    // First waypoint strictly later than timeMs; the one before it is at or before timeMs.
    auto after = std::upper_bound(wps.begin(), wps.end(), timeMs,
                                  [](std::int64_t t, const Waypoint& w) { return t < w.timeMs; });
    if (after == wps.end()) return wps.back().position;
    const Waypoint& b = *after;
    const Waypoint& a = *std::prev(after);
    const double span = static_cast<double>(b.timeMs - a.timeMs);
    const double s = span > 0 ? static_cast<double>(timeMs - a.timeMs) / span : 0.0;
    return a.position + (b.position - a.position) * s;
}

std::vector<ReferenceSample> collectReferenceSamples(const Building& building) {
    std::vector<ReferenceSample> samples;
    for (const ReferenceMeasurement& ref : building.references) {
        for (const WifiScan& scan : ref.scans) {
            samples.push_back({ref.id, ref.floor, ref.position, scan.timeMs, scan.readings});
        }
    }
    for (const ReferenceWalk& walk : building.walks) {
        for (const WifiScan& scan : walk.scans) {
            auto position = interpolateWalk(walk, scan.timeMs);
            if (!position) continue;
            samples.push_back({walk.id, walk.floor, Vec3{position->x, position->y, walk.phoneHeight},
                               scan.timeMs, scan.readings});
        }
    }
    return samples;
}

}  // namespace libfloor
