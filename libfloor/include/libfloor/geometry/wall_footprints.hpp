// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Wall joins in 2D (thesis 5.1, Fig. 5.1): every wall becomes a footprint polygon such that
// walls meeting at a corner share an edge and walls ending inside another wall stop at its face,
// so footprints of one floor never overlap.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <string>
#include <vector>

namespace libfloor {

struct WallFootprint {
    std::string wallId;
    std::vector<Vec2> outline;  // counter-clockwise, simple; usually 4 corners, more at joins of 3+ walls
    double baseZ = 0.0;         // floor-local
    double topZ = 0.0;          // floor-local (the wall's or the floor's height)
};

struct FloorFootprints {
    std::string floorId;
    std::vector<WallFootprint> walls;       // in the floor's wall order; zero-length walls are left out
    std::vector<Diagnostic> diagnostics;    // walls that could not be joined cleanly, with the reason
};

FloorFootprints computeWallFootprints(const Floor& floor);

}  // namespace libfloor
