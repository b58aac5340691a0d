// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The sizes a build is guaranteed to finish within (docs/limits.md gives the measured time and
// memory behind each figure). Input beyond them is refused up front, before a stage spends
// minutes or gigabytes on it: `mapcompiler validate` and the build's validate stage run
// checkInputLimits; the build checks the prediction count once the mesh is known and the bundle's
// size once it is written. Each error names the limit, the element (id and JSON pointer) and the
// count found.
//
// What the walkable surface costs grows with the segments of a floor and, much faster, with the
// places where wall footprints overlap (each overlap splits the edges of both walls in the exact
// arrangement the polygon booleans build): a floor of 2,000 walls crossing at random takes as
// long as an office floor of 20,000 walls meeting end to end.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace libfloor {

struct InputLimits {
    // Per floor: walls plus the edges of its floor polygons and non-walkable rooms (the obstacles).
    std::size_t maxSegmentsPerFloor = 20000;
    // Per floor: pairs of walls whose footprints overlap, other than walls joined at an end.
    std::size_t maxWallOverlapsPerFloor = 4000;
    // Per floor: doors. The walkable surface cuts each door's opening against those before it on
    // the floor, so the time grows with the square of this count.
    std::size_t maxDoorsPerFloor = 800;
    // Per floor: the area of its add polygons (summed), in m², at the mesh's default longest edge of
    // 2 m. The navigation mesh has about 0.6 vertices per m² there, and 4/e² at a longest edge of
    // e metres, so the build allows this times (e/2)².
    double maxFloorArea = 250000.0;
    // Points of one floor polygon, room or elevator shaft.
    std::size_t maxPolygonPoints = 10000;
    // Modelled access points times prediction points (mesh vertices, plus grid vertices with the grid).
    std::size_t maxPredictionValues = 125'000'000;
    // The bundle file.
    std::size_t maxBundleBytes = std::size_t{1} << 30;
};

// Per floor, what the limits count.
struct FloorSize {
    std::size_t walls = 0;
    std::size_t polygonEdges = 0;  // of its floor polygons
    std::size_t roomEdges = 0;     // of its non-walkable rooms
    std::size_t doors = 0;
    std::size_t wallOverlaps = 0;  // counted up to `overlapCountCap`, then it stops
    std::size_t segments() const { return walls + polygonEdges + roomEdges; }
};

// Wall footprints are the centre line widened by the thickness (square ends, no joins). Pairs that
// share an end point (within 1 mm) are joined walls and do not count. Counting stops once it
// passes `overlapCountCap`, so even a floor of walls all on top of each other is counted quickly.
FloorSize measureFloor(const Floor& floor, std::size_t overlapCountCap);

// Errors "floor-too-many-segments", "floor-too-many-wall-overlaps", "floor-too-many-doors",
// "floor-too-large" and "polygon-too-many-points";
// empty when the building is within the limits. Points that are not finite are skipped (the
// validator reports them).
// `maxEdgeLength` is the build's longest mesh edge (MapBuildOptions::maxEdgeLength), which scales
// the area limit; validate uses the build's default.
std::vector<Diagnostic> checkInputLimits(const Building& building, const InputLimits& limits = {}, double maxEdgeLength = 2.0);

// Error "build-too-many-predictions" when accessPoints × points exceeds the limit; `gridIncluded`
// says whether the points include the navigation grid's, for the hint.
std::optional<Diagnostic> checkPredictionLimit(const Building& building, std::size_t accessPoints, std::size_t meshVertices,
                                               std::size_t gridVertices, bool gridIncluded, const InputLimits& limits = {});

// Error "bundle-too-large" when the bundle would take more than the limit.
std::optional<Diagnostic> checkBundleLimit(const Building& building, std::size_t bundleBytes, bool gridIncluded,
                                           const InputLimits& limits = {});

}  // namespace libfloor
