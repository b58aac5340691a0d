// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A floor's slab: the union of its Add polygons minus its Remove polygons and the elevator
// shafts passing through it, triangulated with holes and extruded down by the slab thickness.

#include <libfloor/geometry/building_mesh.hpp>

#include "geometry/mesh_builder.hpp"
#include "geometry/planar.hpp"
#include "geometry/polygon_booleans.hpp"

#include <string>
#include <vector>

namespace libfloor::detail {

// What a floor's slab covers in plan, between `bottomZ` and `topZ` (absolute). Computed for every
// floor before any mesh is built, because the walls of the floor below stop under it.
struct SlabArea {
    double bottomZ = 0.0;
    double topZ = 0.0;
    std::vector<PolygonWithHoles> pieces;  // empty: the floor has no slab
    std::vector<Diagnostic> diagnostics;   // polygons left out, a thickness that is not positive
};

SlabArea computeSlabArea(const Floor& floor, const std::string& floorPointer, const std::vector<Ring>& shafts);

// Returns a part with no triangles when the area is empty.
MeshPart buildSlab(const Floor& floor, const SlabArea& area);

// A prism over `piece` (holes included) between z0 and z1, outward faces, as one solid.
void appendExtrusion(MeshBuilder& mesh, const PolygonWithHoles& piece, double z0, double z1);

// The part of `ring` the slab covers, m² (0 when they only touch).
double coveredArea(const SlabArea& area, const Ring& ring);

// A polygon of the model as a clean ring (counter-clockwise), or empty when it is not simple.
Ring cleanRing(const std::vector<Vec2>& points);

}  // namespace libfloor::detail
