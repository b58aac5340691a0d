// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

#include <string>
#include <vector>

namespace libfloor {

// One Wi-Fi scan at a known place: what the propagation models are fitted to.
struct ReferenceSample {
    std::string sourceId;   // the reference measurement's or the walk's id
    std::string floor;
    Vec3 position;          // z floor-local
    std::int64_t timeMs = 0;
    std::vector<WifiReading> readings;
};

// Every scan of every static reference, and every scan of every walk whose time lies within the
// walk's waypoints (position interpolated linearly in time between the two waypoints around it;
// scans before the first or after the last waypoint are dropped).
std::vector<ReferenceSample> collectReferenceSamples(const Building& building);

// The position of a walk at `timeMs`, or nullopt outside its waypoints' time span.
std::optional<Vec2> interpolateWalk(const ReferenceWalk& walk, std::int64_t timeMs);

}  // namespace libfloor
