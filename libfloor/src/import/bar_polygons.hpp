// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Plans drawn in GIS or CAD tools give walls, doors and stair flights as thin polygons. The
// building model wants a centre line and a thickness: the smallest rectangle around the
// polygon gives both.

#include <libfloor/model/vec.hpp>

#include <vector>

namespace libfloor::geojson {

struct Bar {
    Vec2 start;              // the centre line along the rectangle's long side
    Vec2 end;
    double thickness = 0.0;  // the short side
    double fill = 0.0;       // polygon area / rectangle area: near 1 for a bar, lower for an L or a T
};

// The minimum-area rectangle with a side along one of the ring's edges (the minimum-area
// enclosing rectangle has one), its long axis from the end nearer the ring's first corner.
// An axis-parallel bar's ends are its corners' coordinates as they are (no rotation in between),
// so that they meet the corners of its neighbours exactly.
Bar barOf(const std::vector<Vec2>& ring);

}  // namespace libfloor::geojson
