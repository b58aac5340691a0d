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

std::vector<PolygonWithHoles> unionMinusPolygons(const std::vector<Ring>& adds, const std::vector<Ring>& removes) {
    ExactPolygonSet set = unionOf(adds);
    if (!removes.empty()) {
        set.difference(unionOf(removes));
    }
    return toPlain(set);
}

std::vector<PolygonWithHoles> subtractAreas(const Ring& subject, const std::vector<PolygonWithHoles>& clips) {
    ExactPolygonSet set(toExactPolygon(subject));
    for (const PolygonWithHoles& clip : clips) {
        std::vector<ExactPolygon> holes;
        for (const Ring& hole : clip.holes) {
            ExactPolygon exact = toExactPolygon(hole);
            exact.reverse_orientation();  // holes run clockwise
            holes.push_back(std::move(exact));
        }
        set.difference(ExactPolygonWithHoles(toExactPolygon(clip.outer), holes.begin(), holes.end()));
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

std::vector<Ring> subtractIntoPieces(const Ring& subject, const std::vector<Ring>& clips, Vec2 direction) {
    ExactPolygonSet set(toExactPolygon(subject));
    if (!clips.empty()) {
        set.difference(unionOf(clips));
    }
    std::vector<ExactPolygonWithHoles> pending;
    set.polygons_with_holes(std::back_inserter(pending));

    const Vec2 unit = normalized(direction);
    const Epeck::Vector_2 along(unit.x, unit.y);
    const Epeck::Vector_2 across(-unit.y, unit.x);
    const ExactPoint origin(0, 0);
    std::vector<ExactPolygon> simple;
    // Each round cuts every piece with holes through the middle of its first hole, so the hole
    // becomes part of the outer boundaries of the two halves: pieces only lose holes.
    for (int round = 0; !pending.empty() && round < 64; ++round) {
        std::vector<ExactPolygonWithHoles> next;
        for (const ExactPolygonWithHoles& piece : pending) {
            if (piece.number_of_holes() == 0) {
                simple.push_back(piece.outer_boundary());
                continue;
            }
            const ExactPolygon& hole = *piece.holes_begin();
            Epeck::FT lo = (hole[0] - origin) * along;
            Epeck::FT hi = lo;
            for (auto vertex = hole.vertices_begin(); vertex != hole.vertices_end(); ++vertex) {
                const Epeck::FT t = (*vertex - origin) * along;
                lo = CGAL::min(lo, t);
                hi = CGAL::max(hi, t);
            }
            const Epeck::FT cut = (lo + hi) / 2;
            double extent = 1.0;
            const CGAL::Bbox_2 box = piece.outer_boundary().bbox();
            for (double value : {box.xmin(), box.xmax(), box.ymin(), box.ymax()}) {
                extent = std::max(extent, 2.0 * std::abs(value) + 1.0);
            }
            const ExactPoint base = origin + along * cut;
            const Epeck::Vector_2 side = across * extent;
            const Epeck::Vector_2 reach = along * extent;
            for (const int sign : {-1, 1}) {
                // The half-plane beyond the cut in direction sign·along, as a large rectangle.
                ExactPolygon halfPlane;
                halfPlane.push_back(base - side);
                halfPlane.push_back(base - side + reach * Epeck::FT(sign));
                halfPlane.push_back(base + side + reach * Epeck::FT(sign));
                halfPlane.push_back(base + side);
                if (halfPlane.is_clockwise_oriented()) {
                    halfPlane.reverse_orientation();
                }
                ExactPolygonSet half(piece);
                half.intersection(halfPlane);
                half.polygons_with_holes(std::back_inserter(next));
            }
        }
        pending = std::move(next);
    }
    for (const ExactPolygonWithHoles& leftover : pending) {
        simple.push_back(leftover.outer_boundary());  // not reached for sane input; keeps the area rather than losing it
    }

    std::vector<Ring> pieces;
    for (const ExactPolygon& polygon : simple) {
        // A Boolean result may touch itself at a vertex; each loop becomes a ring of its own.
        std::vector<std::vector<ExactPoint>> loops{{polygon.vertices_begin(), polygon.vertices_end()}};
        while (!loops.empty()) {
            std::vector<ExactPoint> loop = std::move(loops.back());
            loops.pop_back();
            bool split = false;
            for (std::size_t a = 0; a < loop.size() && !split; ++a) {
                for (std::size_t b = a + 1; b < loop.size() && !split; ++b) {
                    if (loop[a] == loop[b]) {
                        const auto first = loop.begin() + static_cast<std::ptrdiff_t>(a);
                        const auto second = loop.begin() + static_cast<std::ptrdiff_t>(b);
                        loops.emplace_back(first, second);
                        std::vector<ExactPoint> rest(loop.begin(), first);
                        rest.insert(rest.end(), second, loop.end());
                        loops.push_back(std::move(rest));
                        split = true;
                    }
                }
            }
            if (split || loop.size() < 3) {
                continue;
            }
            Ring ring;
            for (const ExactPoint& point : loop) {
                ring.push_back({CGAL::to_double(point.x()), CGAL::to_double(point.y())});
            }
            pieces.push_back(std::move(ring));
        }
    }
    return pieces;
}

}  // namespace libfloor::detail
