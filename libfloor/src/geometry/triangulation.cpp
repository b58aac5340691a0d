// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/triangulation.hpp"

#include "geometry/cgal_types.hpp"

namespace libfloor::detail {

namespace {

// Whether the triangulation edge from p to q lies on one of the segments.
bool onAnySegment(const InexactPoint& p, const InexactPoint& q, const std::vector<std::array<InexactPoint, 2>>& segments) {
    for (const auto& [a, b] : segments) {
        if (CGAL::collinear(a, b, p) && CGAL::collinear(a, b, q) && CGAL::collinear_are_ordered_along_line(a, p, b) &&
            CGAL::collinear_are_ordered_along_line(a, q, b)) {
            return true;
        }
    }
    return false;
}

}  // namespace

PlanarTriangulation triangulateConstrained(const std::vector<Vec2>& points,
                                           const std::vector<std::array<std::uint32_t, 2>>& constraints,
                                           std::size_t boundaryCount) {
    PlanarTriangulation result;
    result.points = points;
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::size_t before = cdt.number_of_vertices();
        Cdt::Vertex_handle handle = cdt.insert(toInexact(points[i]));
        if (cdt.number_of_vertices() != before) {
            handle->info().index = static_cast<std::uint32_t>(i);  // a repeated point keeps its first index
        }
        handles.push_back(handle);
    }
    for (const auto& [a, b] : constraints) {
        if (handles[a] != handles[b]) {
            cdt.insert_constraint(handles[a], handles[b]);
        }
    }
    // Vertices created where constraints cross still carry the base's default info; give them
    // indices in the triangulation's own (deterministic) vertex order.
    for (auto vertex = cdt.finite_vertices_begin(); vertex != cdt.finite_vertices_end(); ++vertex) {
        const std::uint32_t index = vertex->info().index;
        const bool isInput = index < points.size() && handles[index] == Cdt::Vertex_handle(vertex);
        if (!isInput) {
            vertex->info().index = static_cast<std::uint32_t>(result.points.size());
            result.points.push_back({vertex->point().x(), vertex->point().y()});
        }
    }

    // Constrained edges on a separating constraint only must not flip the side; pieces of
    // boundary constraints (split where other vertices lie on them) must.
    const bool allBoundaries = boundaryCount >= constraints.size();
    std::vector<std::array<InexactPoint, 2>> boundarySegments;
    if (!allBoundaries) {
        for (std::size_t k = 0; k < boundaryCount; ++k) {
            boundarySegments.push_back({toInexact(points[constraints[k][0]]), toInexact(points[constraints[k][1]])});
        }
    }
    auto flips = [&](Cdt::Face_handle face, int i) {
        return allBoundaries || onAnySegment(face->vertex(Cdt::cw(i))->point(), face->vertex(Cdt::ccw(i))->point(),
                                             boundarySegments);
    };
    // Flood the components, starting from the unbounded one; crossing a constraint starts a new one.
    std::uint32_t components = 0;
    std::vector<Cdt::Face_handle> seeds{cdt.infinite_face()};
    cdt.infinite_face()->info().parity = 0;
    while (!seeds.empty()) {
        const Cdt::Face_handle seed = seeds.back();
        seeds.pop_back();
        if (seed->info().component != UINT32_MAX) {
            continue;
        }
        const std::uint32_t component = components++;
        seed->info().component = component;
        std::vector<Cdt::Face_handle> stack{seed};
        while (!stack.empty()) {
            const Cdt::Face_handle face = stack.back();
            stack.pop_back();
            for (int i = 0; i < 3; ++i) {
                const Cdt::Face_handle next = face->neighbor(i);
                if (face->is_constrained(i)) {
                    if (next->info().component == UINT32_MAX) {
                        next->info().parity = face->info().parity ^ (flips(face, i) ? 1 : 0);
                        seeds.push_back(next);
                    }
                } else if (next->info().component == UINT32_MAX) {
                    next->info().component = component;
                    next->info().parity = face->info().parity;
                    stack.push_back(next);
                }
            }
        }
    }
    for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face) {
        result.triangles.push_back({face->vertex(0)->info().index, face->vertex(1)->info().index,
                                    face->vertex(2)->info().index});
        result.inside.push_back(face->info().parity == 1);
        result.component.push_back(face->info().component);
    }
    return result;
}

PlanarTriangulation triangulatePolygon(const Ring& outer, const std::vector<Ring>& holes) {
    std::vector<Vec2> points;
    std::vector<std::array<std::uint32_t, 2>> constraints;
    auto addRing = [&](const Ring& ring) {
        const auto first = static_cast<std::uint32_t>(points.size());
        const auto count = static_cast<std::uint32_t>(ring.size());
        for (std::uint32_t i = 0; i < count; ++i) {
            points.push_back(ring[i]);
            constraints.push_back({first + i, first + (i + 1) % count});
        }
    };
    addRing(outer);
    for (const Ring& hole : holes) {
        addRing(hole);
    }
    const PlanarTriangulation all = triangulateConstrained(points, constraints);
    PlanarTriangulation inside;
    inside.points = all.points;
    // Holes lie inside the outer ring and are disjoint, so the even-odd side is the polygon's.
    for (std::size_t t = 0; t < all.triangles.size(); ++t) {
        if (all.inside[t]) {
            inside.triangles.push_back(all.triangles[t]);
            inside.inside.push_back(true);
            inside.component.push_back(all.component[t]);
        }
    }
    return inside;
}

bool isSimplePolygon(const Ring& ring) {
    if (ring.size() < 3 || !allFinite(ring)) {
        return false;
    }
    InexactPolygon polygon;
    for (const Vec2& point : ring) {
        polygon.push_back(toInexact(point));
    }
    return polygon.is_simple();
}

bool isStrictlyInside(const Ring& ring, Vec2 point) {
    std::vector<InexactPoint> points;
    points.reserve(ring.size());
    for (const Vec2& p : ring) {
        points.push_back(toInexact(p));
    }
    return CGAL::bounded_side_2(points.begin(), points.end(), toInexact(point), Epick()) == CGAL::ON_BOUNDED_SIDE;
}

int orientation(Vec2 a, Vec2 b, Vec2 c) {
    switch (CGAL::orientation(toInexact(a), toInexact(b), toInexact(c))) {
        case CGAL::LEFT_TURN: return 1;
        case CGAL::RIGHT_TURN: return -1;
        default: return 0;
    }
}

}  // namespace libfloor::detail
