// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The late stages of buildNavGrid that work on the finished graph (see nav_grid.hpp for what
// each computes and why).

#include <libfloor/nav/nav_grid.hpp>

#include <vector>

namespace libfloor::detail {

// Step 5: sets kNavDoor | kNavDoorEstimated on floor and outdoor vertices of the floors marked in
// `estimateOnFloor` (by floor index) that sit in a door-like gap between obstacles.
void estimateDoors(NavGrid& grid, const std::vector<bool>& estimateOnFloor, const NavGridOptions& options);

// Step 8: the wall-distance importance (3.30) of every vertex.
void computeImportance(NavGrid& grid, const NavGridOptions& options);

}  // namespace libfloor::detail
