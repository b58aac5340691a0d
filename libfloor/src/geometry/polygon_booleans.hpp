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

// `subject` minus the union of `clips`, cut into simple pieces without holes (by lines across
// `direction` through each hole) while still exact: nothing is rounded before the pieces are
// final, so a hole touching the outer boundary or a pinched result cannot turn invalid on the
// way. Each piece comes back counter-clockwise, rounded to doubles; it may hold near-degenerate
// features (points 1e-15 apart, hair-thin spikes) that `cleanPiece` removes.
std::vector<Ring> subtractIntoPieces(const Ring& subject, const std::vector<Ring>& clips, Vec2 direction);

// The union of `adds` minus the union of `removes`.
std::vector<PolygonWithHoles> unionMinusPolygons(const std::vector<Ring>& adds, const std::vector<Ring>& removes);

// `subject` minus every area of `clips` (outer rings with holes): what of `subject` they leave.
std::vector<PolygonWithHoles> subtractAreas(const Ring& subject, const std::vector<PolygonWithHoles>& clips);

// Whether the interiors overlap (touching along an edge or at a point does not count).
bool interiorsOverlap(const Ring& a, const Ring& b);

double intersectionArea(const Ring& a, const Ring& b);

}  // namespace libfloor::detail
