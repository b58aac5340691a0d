// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Wall joins in 2D (thesis 5.1, Fig. 5.1): every wall becomes a footprint polygon such that
// walls meeting at a corner share an edge and walls ending inside another wall stop at its face,
// so footprints of one floor never overlap.
//
// - Endpoints closer than 1 mm are one join point (small drawing gaps close).
// - Two walls at a point: inner and outer corner (miter), unless one wall's join preference is
//   Through (it runs to the other's outer face, the other stops at its inner face) or Butt (it
//   stops, the other runs through). A miter whose outer corner would reach further than three
//   wall thicknesses is bevelled.
// - Three or more walls: a straight pair (opposite within 1°, equal thickness) runs through and
//   the others stop at its faces; otherwise every neighbouring pair is mitered around the point.
// - A free end inside (or within 1 mm of) another wall stops at that wall's near face (T-junction).
// - Whatever still overlaps (X crossings, collinear overlaps, acute corners of short walls) is
//   subtracted from the later wall, in wall order. A wall cut in two by an X crossing gets one
//   footprint per piece; a wall covered completely by earlier walls gets none (with a warning).

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace libfloor {

struct WallFootprint {
    std::string wallId;
    std::size_t wallIndex = 0;  // into Floor::walls
    std::vector<Vec2> outline;  // counter-clockwise, simple; usually 4 corners, more at joins of 3+ walls
    double baseZ = 0.0;         // floor-local
    double topZ = 0.0;          // floor-local (the wall's or the floor's height)
};

struct FloorFootprints {
    std::string floorId;
    std::vector<WallFootprint> walls;       // in the floor's wall order; zero-length walls are left out
    std::vector<Diagnostic> diagnostics;    // walls that could not be joined cleanly, with the reason
};

// `floorPointer` prefixes the JSON pointers of the diagnostics ("/floors/2" gives "/floors/2/walls/5").
FloorFootprints computeWallFootprints(const Floor& floor, const std::string& floorPointer = "");

}  // namespace libfloor
