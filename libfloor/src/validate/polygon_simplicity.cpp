// SPDX-License-Identifier: GPL-3.0-or-later
#include "polygon_simplicity.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/intersections.h>

namespace libfloor::validation {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

Point toPoint(Vec2 v) { return Point(v.x, v.y); }

}  // namespace

// GCC 12 takes the empty traits object CGAL passes by reference for uninitialised data.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
bool isSimplePolygon(const std::vector<Vec2>& points) {
    CGAL::Polygon_2<Kernel> polygon;
    for (Vec2 p : points) polygon.push_back(toPoint(p));
    return polygon.is_simple();
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

std::optional<std::pair<std::size_t, std::size_t>> findCrossingEdges(const std::vector<Vec2>& points,
                                                                     std::size_t maxPoints) {
    const std::size_t n = points.size();
    if (n < 4 || n > maxPoints) return std::nullopt;
    auto edge = [&](std::size_t i) { return Segment(toPoint(points[i]), toPoint(points[(i + 1) % n])); };
    for (std::size_t i = 0; i < n; ++i) {
        const Segment a = edge(i);
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;  // the closing edge neighbours the first
            if (CGAL::do_intersect(a, edge(j))) return std::make_pair(i, j);
        }
    }
    return std::nullopt;
}

}  // namespace libfloor::validation
