// SPDX-License-Identifier: Apache-2.0
#pragma once

// Walk plans on a map bundle: the stops are joined by routes on the navigation mesh (the
// runtime's Router: paths keep to walkable ground and never cross walls), stairs and elevator
// stretches become stairs pieces and rides, and the walker dwells at every stop.
//
// The default walk (no stops given) visits the building bottom-up: on every floor, from the
// lowest, up to `roomsPerFloor` rooms (drawn with the seed among the public, walkable rooms of
// that floor; without rooms, points on that floor's navigation mesh), going up by stairs; then,
// when the building has an elevator, it rides the one with the largest rise from its top stop
// (reached by stairs when the walk ended elsewhere) down to a room at its bottom stop, and walks
// down the stairs to the lowest floor if the elevator does not serve it.

#include <libfloor_rt/simulation/walk_plan.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt {

class MapBundle;

struct BundleWalkPlan {
    bool ok = false;
    std::string error;
    std::size_t failedStop = 0;  // when !ok: the stop that could not be reached or placed
    WalkPlan plan;
    std::vector<SimWaypoint> stops;  // with z filled in from the mesh
};

// `stops[i].via` picks how the leg into stop i changes floors: Stairs closes the elevators;
// Elevator walks to the nearest cabin serving both floors, rides and walks on; Any lets the router choose.
BundleWalkPlan walkPlanOnBundle(const MapBundle& bundle, std::span<const SimWaypoint> stops);

std::vector<SimWaypoint> defaultWalkStops(const MapBundle& bundle, std::uint64_t seed, int roomsPerFloor = 2);

}  // namespace libfloor::rt
