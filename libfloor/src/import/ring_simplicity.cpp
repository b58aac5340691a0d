// SPDX-License-Identifier: GPL-3.0-or-later
#include "ring_simplicity.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

namespace libfloor::geojson {

// GCC 12 takes the empty traits object CGAL passes by reference for uninitialised data.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
bool isSimpleRing(const std::vector<Vec2>& points) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    CGAL::Polygon_2<Kernel> polygon;
    for (const Vec2 p : points) polygon.push_back(Kernel::Point_2(p.x, p.y));
    return polygon.is_simple();
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace libfloor::geojson
