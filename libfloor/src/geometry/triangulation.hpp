// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Constrained Delaunay triangulation and exact 2D predicates (CGAL, behind plain types).

#include "geometry/planar.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace libfloor::detail {

struct PlanarTriangulation {
    std::vector<Vec2> points;  // the input points, then any points added where constraints cross
    std::vector<std::array<std::uint32_t, 3>> triangles;  // every finite triangle, counter-clockwise
};

// Triangulates `points` so that every constraint segment (a pair of indices) is a union of
// triangle edges. The caller keeps the triangles it wants (inside a region, say).
PlanarTriangulation triangulateConstrained(const std::vector<Vec2>& points,
                                           const std::vector<std::array<std::uint32_t, 2>>& constraints);

// Triangles covering a polygon with holes (outer counter-clockwise, holes clockwise), indices
// into the returned points (which are the rings' points, outer first, then the holes in order).
PlanarTriangulation triangulatePolygon(const Ring& outer, const std::vector<Ring>& holes = {});

// Exact predicates on the given doubles.
bool isSimplePolygon(const Ring& ring);
bool isStrictlyInside(const Ring& ring, Vec2 point);  // false on the boundary
int orientation(Vec2 a, Vec2 b, Vec2 c);              // +1 left turn, -1 right turn, 0 collinear

}  // namespace libfloor::detail
