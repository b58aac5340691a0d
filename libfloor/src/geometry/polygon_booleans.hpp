// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Boolean operations on polygons (CGAL, exact constructions, behind plain types). Inputs must be
// simple rings (either orientation); results come back as outer rings counter-clockwise and
// holes clockwise, with slivers below `kSliverArea` dropped.

#include "geometry/planar.hpp"

#include <vector>

namespace libfloor::detail {

inline constexpr double kSliverArea = 1e-9;  // m²

struct PolygonWithHoles {
    Ring outer;
    std::vector<Ring> holes;
};

// subject minus the union of clips.
std::vector<PolygonWithHoles> subtractPolygons(const Ring& subject, const std::vector<Ring>& clips);

// The union of `adds` minus the union of `removes`.
std::vector<PolygonWithHoles> unionMinusPolygons(const std::vector<Ring>& adds, const std::vector<Ring>& removes);

// Whether the interiors overlap (touching along an edge or at a point does not count).
bool interiorsOverlap(const Ring& a, const Ring& b);

double intersectionArea(const Ring& a, const Ring& b);

// Cuts a polygon with holes into pieces without holes, by lines across `direction` through
// the holes. Each piece is a simple counter-clockwise ring.
std::vector<Ring> splitAtHoles(const PolygonWithHoles& polygon, Vec2 direction);

}  // namespace libfloor::detail
