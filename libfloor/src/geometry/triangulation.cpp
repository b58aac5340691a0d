// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/triangulation.hpp"

#include "geometry/cgal_types.hpp"

namespace libfloor::detail {

PlanarTriangulation triangulateConstrained(const std::vector<Vec2>& points,
                                           const std::vector<std::array<std::uint32_t, 2>>& constraints) {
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
    for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face) {
        result.triangles.push_back({face->vertex(0)->info().index, face->vertex(1)->info().index,
                                    face->vertex(2)->info().index});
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
    PlanarTriangulation all = triangulateConstrained(points, constraints);
    PlanarTriangulation inside;
    inside.points = all.points;
    // Every triangle lies wholly inside or outside (the rings are constraints), so its centroid decides.
    for (const auto& triangle : all.triangles) {
        const Vec2 centroid = (all.points[triangle[0]] + all.points[triangle[1]] + all.points[triangle[2]]) * (1.0 / 3.0);
        bool keep = isStrictlyInside(outer, centroid);
        for (std::size_t h = 0; keep && h < holes.size(); ++h) {
            keep = !isStrictlyInside(holes[h], centroid);
        }
        if (keep) {
            inside.triangles.push_back(triangle);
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
