// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Small floating-point helpers for 2D polygons. Decisions that must not go wrong (is a polygon
// simple, is a point inside) use the exact predicates of triangulation.hpp instead.

#include <libfloor/model/vec.hpp>

#include <optional>
#include <vector>

namespace libfloor::detail {

using Ring = std::vector<Vec2>;  // a closed polygon boundary, without repeating the first point

// Positive for counter-clockwise rings.
double signedArea(const Ring& ring);

// The point where the line through `p` along `dp` meets the line through `q` along `dq`;
// nullopt when they are parallel (|sin| of the angle below `minSine`).
std::optional<Vec2> intersectLines(Vec2 p, Vec2 dp, Vec2 q, Vec2 dq, double minSine = 1e-9);

// Drops points closer than `tolerance` to their predecessor (also across the closing edge).
Ring withoutDuplicatePoints(const Ring& ring, double tolerance);

bool allFinite(const Ring& ring);

Vec2 normalized(Vec2 v);

}  // namespace libfloor::detail
