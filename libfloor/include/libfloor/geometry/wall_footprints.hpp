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
//   subtracted from the later wall, in wall order, against the earlier walls' final footprints.
//   The subtraction, and the cuts that split a piece with holes into pieces without (lines
//   across the wall through each hole), run in exact arithmetic; only the finished pieces are
//   rounded to doubles. Rounding can leave points 1e-15 m apart, hair-thin spikes and rings
//   touching themselves, so each piece is then cleaned: points closer than 1e-8 m merge,
//   collinear points and spikes thinner than 1e-8 m go, a ring that comes within 1e-8 m of
//   itself is split there into simple rings, slivers under 1e-8 m² are dropped (an Info
//   "wall-sliver-dropped" names the wall), and touching pieces of one wall share their common
//   corners exactly. The cleaning moves the boundary by at most 1e-8 m, so footprints overlap
//   by far less than 1e-6 m².
// - A wall cut in two by an X crossing gets one footprint per piece; a wall that loses all of
//   its area gets none, and a warning ("wall-covered", "wall-no-area") names it.
//
// Every outline is simple, counter-clockwise and has no vertex within 1e-8 m of a part of the
// ring other than its two edges, which is what the extrusion (and the exporters) rely on.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace libfloor {

struct WallFootprint {
    std::string wallId;
    std::size_t wallIndex = 0;  // into Floor::walls
    std::vector<Vec2> outline;  // counter-clockwise, simple; usually 4 corners, more at joins of 3+ walls and cuts
    double baseZ = 0.0;         // floor-local
    double topZ = 0.0;          // floor-local (the wall's or the floor's height)
};

struct FloorFootprints {
    std::string floorId;
    std::vector<WallFootprint> walls;       // in the floor's wall order; zero-length walls are left out
    std::vector<Diagnostic> diagnostics;    // walls that could not be joined cleanly, with the reason
};

// What is left of a footprint outline outside `clips` (other footprints), cut into pieces and
// cleaned exactly as computeWallFootprints cleans its own; the 3D model uses it where walls of
// different floors stand in one place. Without clips the outline is only cleaned.
struct FootprintRemainder {
    std::vector<std::vector<Vec2>> pieces;  // counter-clockwise, simple
    std::size_t slivers = 0;                // loops under 1e-8 m², left out
    std::size_t broken = 0;                 // loops that could not be made simple, left out
};

FootprintRemainder subtractFromFootprint(const std::vector<Vec2>& outline, const std::vector<std::vector<Vec2>>& clips,
                                         Vec2 axisDirection);

// `floorPointer` prefixes the JSON pointers of the diagnostics ("/floors/2" gives "/floors/2/walls/5").
FloorFootprints computeWallFootprints(const Floor& floor, const std::string& floorPointer = "");

}  // namespace libfloor
