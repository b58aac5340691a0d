// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// One wall piece as a closed solid with door and window openings, by the thesis's vertical-slice
// scheme (Algorithm D, Fig. 5.2), generalised to any footprint outline:
// - the footprint is cut into vertical slices at the opening edges (lines across the wall axis);
// - each outline edge gives, per slice it passes, one quad per solid height range of the slice:
//   a full-height quad, a lintel quad above a door, a sill and a lintel quad at a window;
// - where two slices meet, the cross-section of the footprint gives the reveals (door jambs,
//   window frames) for the height ranges solid on one side only;
// - top, bottom, lintel undersides and sill tops are the footprint clipped to runs of slices,
//   each run triangulated on its own; which triangles lie inside the outline and the run is
//   found by walking the constrained triangulation across its constraints, never by testing a
//   rounded centroid, so collinear outline points (zero-area triangles) cannot open the solid.
// Any simple outline works, with any number of corners; several pieces of one wall are separate
// solids (MeshBuilder::beginSolid between them). The slicing assumes, as computeWallFootprints
// guarantees, that no outline vertex lies within rounding distance of a non-adjacent edge.
// Faces are not split where a neighbouring face has a vertex (as in the thesis), so a straight
// wall with one door and one window has 48 triangles: 12 per long face, 24 for the rest (ends 4,
// top 2, bottom 4 in two pieces beside the door, which has no threshold face, lintel underside 2,
// door jambs 4, window sill 2, window lintel 2, window jambs 4). A wall without openings is a
// prism whose edges are all shared by exactly two triangles.

#include "geometry/mesh_builder.hpp"
#include "geometry/planar.hpp"

#include <vector>

namespace libfloor::detail {

struct WallOpening {
    double from = 0.0;    // along the wall axis, from its origin
    double to = 0.0;
    double bottom = 0.0;  // above the wall's base
    double top = 0.0;
};

struct WallSolidInput {
    Ring outline;          // counter-clockwise footprint
    Vec2 axisOrigin;       // the wall's start point
    Vec2 axisDirection;    // unit vector start → end
    double baseZ = 0.0;    // absolute
    double topZ = 0.0;     // absolute
    std::vector<WallOpening> openings;  // sorted by `from`, not overlapping
};

void appendWallSolid(MeshBuilder& mesh, const WallSolidInput& input);

}  // namespace libfloor::detail
