// SPDX-License-Identifier: GPL-3.0-or-later
// The test's own overlap measure, independent of the library's Boolean helper.
#include "geometry_checks.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <iterator>

namespace libfloor::test {

double overlapArea(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
    using Polygon = CGAL::Polygon_2<Kernel>;
    using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
    auto toPolygon = [](const std::vector<Vec2>& ring) {
        Polygon polygon;
        for (const Vec2& p : ring) polygon.push_back(Kernel::Point_2(p.x, p.y));
        if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
        return polygon;
    };
    std::vector<PolygonWithHoles> pieces;
    CGAL::intersection(toPolygon(a), toPolygon(b), std::back_inserter(pieces));
    double area = 0.0;
    for (const PolygonWithHoles& piece : pieces) {
        area += CGAL::to_double(piece.outer_boundary().area());
        for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole) area += CGAL::to_double(hole->area());
    }
    return area;
}

}  // namespace libfloor::test
