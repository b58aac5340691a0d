// SPDX-License-Identifier: GPL-3.0-or-later
#include "nav_grid_raster.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor::detail {
namespace {

// Where the edge a-b crosses the row y, if it counts for that row. The endpoints are ordered by
// y first, so both regions of a shared edge compute the very same x.
bool rowCrossing(Vec2 a, Vec2 b, double y, double& x) {
    if (a.y == b.y) return false;
    const Vec2 lo = a.y < b.y ? a : b;
    const Vec2 hi = a.y < b.y ? b : a;
    if (!(lo.y <= y && y < hi.y)) return false;
    x = lo.x + (y - lo.y) * (hi.x - lo.x) / (hi.y - lo.y);
    return true;
}

template <typename Visit>
void forEachRing(const PolygonWithHoles& polygon, Visit&& visit) {
    visit(polygon.outer);
    for (const std::vector<Vec2>& hole : polygon.holes) visit(hole);
}

void rowCrossings(const PolygonWithHoles& polygon, double y, std::vector<double>& crossings) {
    crossings.clear();
    forEachRing(polygon, [&](const std::vector<Vec2>& ring) {
        for (std::size_t k = 0; k < ring.size(); ++k) {
            double x = 0.0;
            if (rowCrossing(ring[k], ring[(k + 1) % ring.size()], y, x)) crossings.push_back(x);
        }
    });
    std::sort(crossings.begin(), crossings.end());
}

// Smallest index whose coordinate is >= value.
std::int32_t firstIndexAtOrAbove(double value, double spacing) {
    auto index = static_cast<std::int32_t>(std::ceil(value / spacing));
    while (gridCoordinate(index - 1, spacing) >= value) --index;
    while (gridCoordinate(index, spacing) < value) ++index;
    return index;
}

}  // namespace

void Bounds2::add(Vec2 p) {
    min.x = std::min(min.x, p.x);
    min.y = std::min(min.y, p.y);
    max.x = std::max(max.x, p.x);
    max.y = std::max(max.y, p.y);
}

Bounds2 boundsOf(const PolygonWithHoles& polygon) {
    Bounds2 bounds;
    for (Vec2 p : polygon.outer) bounds.add(p);
    return bounds;
}

std::vector<GridCell> rasterize(const PolygonWithHoles& polygon, double spacing) {
    std::vector<GridCell> cells;
    const Bounds2 bounds = boundsOf(polygon);
    if (bounds.empty() || polygon.outer.size() < 3) return cells;
    std::vector<double> crossings;
    const std::int32_t jEnd = firstIndexAtOrAbove(bounds.max.y, spacing) + 1;
    for (std::int32_t j = firstIndexAtOrAbove(bounds.min.y, spacing); j < jEnd; ++j) {
        rowCrossings(polygon, gridCoordinate(j, spacing), crossings);
        for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
            const std::int32_t from = firstIndexAtOrAbove(crossings[k], spacing);
            const std::int32_t to = firstIndexAtOrAbove(crossings[k + 1], spacing);
            for (std::int32_t i = from; i < to; ++i) cells.push_back({i, j});
        }
    }
    return cells;
}

bool containsHalfOpen(const PolygonWithHoles& polygon, Vec2 point) {
    int atOrLeft = 0;
    forEachRing(polygon, [&](const std::vector<Vec2>& ring) {
        for (std::size_t k = 0; k < ring.size(); ++k) {
            double x = 0.0;
            if (rowCrossing(ring[k], ring[(k + 1) % ring.size()], point.y, x) && x <= point.x) ++atOrLeft;
        }
    });
    return atOrLeft % 2 == 1;
}

}  // namespace libfloor::detail
