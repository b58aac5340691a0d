// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Whether a polygon's edges cross, decided with CGAL's exact predicates (the only file of this
// component that includes CGAL, because its headers compile slowly).

#include <libfloor/model/vec.hpp>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace libfloor::validation {

// `points` must be finite, without consecutive repeats, at least three.
bool isSimplePolygon(const std::vector<Vec2>& points);

// A pair of edges (edge i runs from point i to point i+1) that touch or cross without being
// neighbours; searched only for polygons of up to `maxPoints` points (the search is quadratic).
std::optional<std::pair<std::size_t, std::size_t>> findCrossingEdges(const std::vector<Vec2>& points,
                                                                     std::size_t maxPoints = 2000);

}  // namespace libfloor::validation
