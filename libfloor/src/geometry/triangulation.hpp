// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Constrained Delaunay triangulation and exact 2D predicates (CGAL, behind plain types).

#include "geometry/planar.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace libfloor::detail {

struct PlanarTriangulation {
    std::vector<Vec2> points;  // the input points, then any points added where constraints cross
    std::vector<std::array<std::uint32_t, 3>> triangles;  // every finite triangle, counter-clockwise
    // Per triangle: whether an odd number of boundary constraints separates it from the unbounded
    // face, and which component it lies in (triangles reachable without crossing any constraint
    // share one). Both come from walking the triangulation, so they are exact even for zero-area
    // slivers, whose rounded centroids say nothing reliable.
    std::vector<bool> inside;
    std::vector<std::uint32_t> component;
};

// Triangulates `points` so that every constraint segment (a pair of indices) is a union of
// triangle edges. The first `boundaryCount` constraints bound the region (`inside` flips across
// them); the others only separate components. The caller keeps the triangles it wants.
PlanarTriangulation triangulateConstrained(const std::vector<Vec2>& points,
                                           const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                           std::size_t boundaryCount = SIZE_MAX);

// Triangles covering a polygon with holes (outer counter-clockwise, holes clockwise), indices
// into the returned points (which are the rings' points, outer first, then the holes in order).
PlanarTriangulation triangulatePolygon(const Ring& outer, const std::vector<Ring>& holes = {});

// Exact predicates on the given doubles.
bool isSimplePolygon(const Ring& ring);
bool isStrictlyInside(const Ring& ring, Vec2 point);  // false on the boundary
int orientation(Vec2 a, Vec2 b, Vec2 c);              // +1 left turn, -1 right turn, 0 collinear

}  // namespace libfloor::detail
