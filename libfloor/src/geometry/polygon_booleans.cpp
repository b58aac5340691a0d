// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/polygon_booleans.hpp"

#include "geometry/cgal_types.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace libfloor::detail {
namespace {

using ExactPolygonSet = CGAL::Polygon_set_2<Epeck>;

ExactPolygon toExactPolygon(const Ring& ring) {
    ExactPolygon polygon;
    for (const Vec2& point : ring) {
        polygon.push_back(toExact(point));
    }
    if (polygon.is_clockwise_oriented()) {
        polygon.reverse_orientation();
    }
    return polygon;
}

Ring toRing(const ExactPolygon& polygon) {
    Ring ring;
    for (auto vertex = polygon.vertices_begin(); vertex != polygon.vertices_end(); ++vertex) {
        ring.push_back({CGAL::to_double(vertex->x()), CGAL::to_double(vertex->y())});
    }
    // Rounding may merge neighbouring exact points.
    return withoutDuplicatePoints(ring, 0.0);
}

std::vector<PolygonWithHoles> toPlain(const ExactPolygonSet& set) {
    std::vector<ExactPolygonWithHoles> exact;
    set.polygons_with_holes(std::back_inserter(exact));
    std::vector<PolygonWithHoles> result;
    for (const ExactPolygonWithHoles& polygon : exact) {
        PolygonWithHoles plain;
        plain.outer = toRing(polygon.outer_boundary());
        if (plain.outer.size() < 3 || std::abs(signedArea(plain.outer)) < kSliverArea) {
            continue;
        }
        for (auto hole = polygon.holes_begin(); hole != polygon.holes_end(); ++hole) {
            Ring ring = toRing(*hole);
            if (ring.size() >= 3 && std::abs(signedArea(ring)) >= kSliverArea) {
                plain.holes.push_back(std::move(ring));
            }
        }
        result.push_back(std::move(plain));
    }
    return result;
}

ExactPolygonSet unionOf(const std::vector<Ring>& rings) {
    ExactPolygonSet set;
    std::vector<ExactPolygon> polygons;
    for (const Ring& ring : rings) {
        if (ring.size() >= 3) {
            polygons.push_back(toExactPolygon(ring));
        }
    }
    if (!polygons.empty()) {
        set.join(polygons.begin(), polygons.end());
    }
    return set;
}

}  // namespace

std::vector<PolygonWithHoles> subtractPolygons(const Ring& subject, const std::vector<Ring>& clips) {
    ExactPolygonSet set(toExactPolygon(subject));
    if (!clips.empty()) {
        set.difference(unionOf(clips));
    }
    return toPlain(set);
}

std::vector<PolygonWithHoles> unionMinusPolygons(const std::vector<Ring>& adds, const std::vector<Ring>& removes) {
    ExactPolygonSet set = unionOf(adds);
    if (!removes.empty()) {
        set.difference(unionOf(removes));
    }
    return toPlain(set);
}

bool interiorsOverlap(const Ring& a, const Ring& b) {
    return CGAL::do_intersect(toExactPolygon(a), toExactPolygon(b));
}

double intersectionArea(const Ring& a, const Ring& b) {
    ExactPolygonSet set(toExactPolygon(a));
    set.intersection(toExactPolygon(b));
    std::vector<ExactPolygonWithHoles> pieces;
    set.polygons_with_holes(std::back_inserter(pieces));
    double area = 0.0;
    for (const ExactPolygonWithHoles& piece : pieces) {
        area += CGAL::to_double(piece.outer_boundary().area());
        for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole) {
            area += CGAL::to_double(hole->area());  // holes are clockwise: negative area
        }
    }
    return area;
}

std::vector<Ring> splitAtHoles(const PolygonWithHoles& polygon, Vec2 direction) {
    std::vector<Ring> pieces;
    std::vector<PolygonWithHoles> pending{polygon};
    const Vec2 along = normalized(direction);
    const Vec2 across = perpendicularLeft(along);
    // Each round cuts through the first hole; a piece can only have fewer holes than its parent.
    for (int round = 0; !pending.empty() && round < 64; ++round) {
        std::vector<PolygonWithHoles> next;
        for (PolygonWithHoles& current : pending) {
            if (current.holes.empty()) {
                pieces.push_back(std::move(current.outer));
                continue;
            }
            double lo = INFINITY;
            double hi = -INFINITY;
            for (const Vec2& point : current.holes.front()) {
                lo = std::min(lo, dot(point, along));
                hi = std::max(hi, dot(point, along));
            }
            const double cut = 0.5 * (lo + hi);
            double extent = 1.0;
            for (const Vec2& point : current.outer) {
                extent = std::max(extent, length(point) * 2.0 + 1.0);
            }
            ExactPolygonSet whole;
            {
                ExactPolygon outer = toExactPolygon(current.outer);
                std::vector<ExactPolygon> holes;
                for (const Ring& hole : current.holes) {
                    ExactPolygon exactHole = toExactPolygon(hole);
                    exactHole.reverse_orientation();
                    holes.push_back(exactHole);
                }
                whole.insert(ExactPolygonWithHoles(outer, holes.begin(), holes.end()));
            }
            for (double side : {-1.0, 1.0}) {
                const Vec2 base = along * cut;
                const Ring halfPlane = side < 0.0
                    ? Ring{base - across * extent, base + across * extent,
                           base + across * extent - along * extent, base - across * extent - along * extent}
                    : Ring{base - across * extent, base - across * extent + along * extent,
                           base + across * extent + along * extent, base + across * extent};
                ExactPolygonSet half = whole;
                half.intersection(toExactPolygon(halfPlane));
                for (PolygonWithHoles& piece : toPlain(half)) {
                    next.push_back(std::move(piece));
                }
            }
        }
        pending = std::move(next);
    }
    for (const PolygonWithHoles& leftover : pending) {
        pieces.push_back(leftover.outer);  // not reached for sane input; keeps the area rather than losing it
    }
    return pieces;
}

}  // namespace libfloor::detail
