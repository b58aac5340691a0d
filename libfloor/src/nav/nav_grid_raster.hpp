// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Grid sampling of polygons for the navigation grid: which points (i·gs, j·gs) lie inside a
// region. Half-open rule (a point is inside when an odd number of boundary crossings of its row
// lie at or left of it, counting an edge for rows in [lower y, upper y)), so two regions sharing
// an edge split the points on it between them: none is lost, none is doubled.

#include <libfloor/nav/walkable_surface.hpp>

#include <cstdint>
#include <vector>

namespace libfloor::detail {

struct GridCell {
    std::int32_t i = 0;
    std::int32_t j = 0;
};

struct Bounds2 {
    Vec2 min{1e300, 1e300};
    Vec2 max{-1e300, -1e300};
    void add(Vec2 p);
    bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
    bool empty() const { return min.x > max.x; }
};

Bounds2 boundsOf(const PolygonWithHoles& polygon);

// The grid points inside, in row-then-column order. `spacing` > 0.
std::vector<GridCell> rasterize(const PolygonWithHoles& polygon, double spacing);

// The same rule for one point.
bool containsHalfOpen(const PolygonWithHoles& polygon, Vec2 point);

// Grid coordinate as every stage computes it, so that equal indices give bit-equal positions.
inline double gridCoordinate(std::int32_t index, double spacing) { return static_cast<double>(index) * spacing; }

}  // namespace libfloor::detail
