// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Whether an imported ring's edges cross or touch, with CGAL's exact predicates (kept in its own
// file because CGAL's headers compile slowly).

#include <libfloor/model/vec.hpp>

#include <vector>

namespace libfloor::geojson {

// `points`: finite, at least three, no consecutive repeats, not closed.
bool isSimpleRing(const std::vector<Vec2>& points);

}  // namespace libfloor::geojson
