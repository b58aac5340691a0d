// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Finds faces of different mesh parts that lie in one plane, face the same way and overlap with
// positive area: every viewer without a depth offset shows them flickering (z-fighting).
// Coincident faces facing opposite ways (a wall's bottom on the slab's top) are two solids
// touching: both faces are inside the union and hidden, so they are not reported.

#include <libfloor/geometry/building_mesh.hpp>

#include <string>
#include <vector>

namespace libfloor::test {

struct CoplanarOverlap {
    std::string first;   // "slab L2 (floor L2)"
    std::string second;
    Vec3 normal;         // the faces' common unit normal
    double offset = 0.0; // normal · point of the plane (for a horizontal face: its z)
    double area = 0.0;   // overlap of the two triangles, m²
};

// Planes are equal within `planeTolerance` (m, and the same for the normal's components);
// overlaps below `minArea` (rounding along shared edges) do not count. One entry per pair of
// parts and plane, with the largest single triangle overlap. `horizontalOnly` limits the search
// to faces whose normal is ±z.
std::vector<CoplanarOverlap> findCoplanarOverlaps(const BuildingMesh& mesh, bool horizontalOnly,
                                                  double planeTolerance = 1e-6, double minArea = 1e-8);

std::string describe(const CoplanarOverlap& overlap);

}  // namespace libfloor::test
