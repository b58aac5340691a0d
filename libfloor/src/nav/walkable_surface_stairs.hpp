// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The 2D outline of a stair's quads (thesis 5.1, Fig. 5.3): each quad is a centre line with a
// width; adjacent quads are mitered along the bisector of their directions so that they share
// exactly one edge and leave no gap.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <array>
#include <vector>

namespace libfloor::detail {

// Corners in the order startRight, endRight, endLeft, startLeft (counter-clockwise), absolute z.
struct StairQuadShape {
    std::array<Vec3, 4> corners;
    bool sloped = false;
};

// Absolute heights: `lowerElevation` is added to the quads' z. Diagnostics (zero-length quads,
// turns too sharp to miter) name the stair.
std::vector<StairQuadShape> stairQuadShapes(const Stair& stair, double lowerElevation,
                                            const std::string& pointer,
                                            std::vector<Diagnostic>& diagnostics);

}  // namespace libfloor::detail
