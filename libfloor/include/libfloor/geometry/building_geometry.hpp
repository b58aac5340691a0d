// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The building's plan geometry as one stage: the joined wall footprints of every floor
// (wall_footprints.hpp). The walkable surface subtracts them from the floors and the 3D model
// extrudes them; both take this result, so that a build making both joins the walls once.
// Their overloads without it compute it themselves, for callers that need only one of them.

#include <libfloor/geometry/wall_footprints.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/work_progress.hpp>

#include <cstddef>
#include <vector>

namespace libfloor {

struct BuildingGeometry {
    // One per floor, in the building's floor order: computeWallFootprints(floor, "/floors/<i>"),
    // diagnostics included (the stages that use them decide which they pass on).
    std::vector<FloorFootprints> floors;
};

// `progress` gets a checkpoint per floor; a stop throws WorkCancelled.
BuildingGeometry computeBuildingGeometry(const Building& building, const WorkProgress& progress = {});

// The footprints of building.floors[index]. Throws std::invalid_argument naming the floor when
// `geometry` was computed for another building (its floor count or that floor's id differ):
// a caller's mistake, not bad input.
const FloorFootprints& floorFootprints(const BuildingGeometry& geometry, const Building& building, std::size_t index);

}  // namespace libfloor
