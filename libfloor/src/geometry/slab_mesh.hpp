// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A floor's slab: the union of its Add polygons minus its Remove polygons and the elevator
// shafts passing through it, triangulated with holes and extruded down by the slab thickness.

#include <libfloor/geometry/building_mesh.hpp>

#include "geometry/planar.hpp"

#include <string>
#include <vector>

namespace libfloor::detail {

// Returns a part with no triangles when nothing remains; problems go to `diagnostics`.
MeshPart buildSlab(const Floor& floor, const std::string& floorPointer, const std::vector<Ring>& shafts,
                   std::vector<Diagnostic>& diagnostics);

// A polygon of the model as a clean ring (counter-clockwise), or empty when it is not simple.
Ring cleanRing(const std::vector<Vec2>& points);

}  // namespace libfloor::detail
