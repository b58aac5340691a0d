// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Stairs, ramps and escalators from their quads (thesis 5.1, Fig. 5.3, Algorithm S):
// - adjacent quads are joined like walls: their side lines are intersected at the shared point,
//   so the chain has no gaps (also for spiral stairs drawn as many short quads);
// - a sloped stair quad is cut into ceil(run / treadDepth) treads, each a box one riser high
//   (8 vertices, 12 triangles);
// - a level quad (start.z == end.z) is a landing: one slab box;
// - treads and landings give up what a slab at their top's level covers (see buildStair);
// - ramps are sloped slab boxes, escalators sloped solids escalatorDepth deep.

#include <libfloor/geometry/building_mesh.hpp>

#include "geometry/slab_mesh.hpp"

#include <array>
#include <string>
#include <vector>

namespace libfloor::detail {

// The 2D corners of each quad after joining: right start, right end, left end, left start
// (counter-clockwise). Quads that cannot be used are reported and left empty.
struct StairQuadOutline {
    bool usable = false;
    std::array<Vec2, 4> corners;  // SR, ER, EL, SL
    double startZ = 0.0;          // relative to the lower floor
    double endZ = 0.0;
};

std::vector<StairQuadOutline> joinStairQuads(const Stair& stair, const std::string& stairPointer,
                                             std::vector<Diagnostic>& diagnostics);

// The number of treads of a sloped quad: ceil(run / treadDepth), at least 1.
int treadCount(double run, double treadDepth);

// A tread or landing whose top is the walking surface of a slab it overlaps (the last tread of a
// stair drawn onto the upper floor, a landing beside a stairwell) keeps only the part the slab
// does not cover: the slab is that step, and two tops in one plane would z-fight.
MeshPart buildStair(const Stair& stair, const std::string& stairPointer, double lowerElevation,
                    const GeometryOptions& options, const std::vector<SlabArea>& slabs,
                    std::vector<Diagnostic>& diagnostics);

}  // namespace libfloor::detail
