// SPDX-License-Identifier: Apache-2.0
#include "search_graph.hpp"

#include "funnel.hpp"
#include "mesh_points.hpp"
#include "route_search.hpp"

#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>

namespace libfloor::rt::detail {
namespace {

// Bounds the work of one merge (loops are copied) and the portals of one node.
constexpr std::size_t kMaxPolygonVertices = 48;
// Coplanar: normals within about 0.1 degree and the other part within 1 mm of the plane.
constexpr double kNormalTolerance = 2e-7;  // 1 - cos(angle)
constexpr double kPlaneTolerance = 1e-3;

struct Plane {
    double nx = 0.0, ny = 0.0, nz = 1.0;
    MeshPoint at;
};

Plane planeOf(const NavMeshView& mesh, std::uint32_t triangle) {
    const NavTriangle& t = mesh.triangles[triangle];
    const MeshPoint a = vertexPoint(mesh, t.v[0]), b = vertexPoint(mesh, t.v[1]), c = vertexPoint(mesh, t.v[2]);
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    Plane plane;
    plane.nx = uy * vz - uz * vy;
    plane.ny = uz * vx - ux * vz;
    plane.nz = ux * vy - uy * vx;
    const double length = std::sqrt(plane.nx * plane.nx + plane.ny * plane.ny + plane.nz * plane.nz);
    if (length > 1e-12) {
        plane.nx /= length;
        plane.ny /= length;
        plane.nz /= length;
    } else {
        plane = Plane{};
    }
    plane.at = a;
    return plane;
}

bool coplanar(const Plane& p, const Plane& q) {
    const double dot = p.nx * q.nx + p.ny * q.ny + p.nz * q.nz;
    const double offset = (q.at.x - p.at.x) * p.nx + (q.at.y - p.at.y) * p.ny + (q.at.z - p.at.z) * p.nz;
    return 1.0 - dot < kNormalTolerance && std::abs(offset) < kPlaneTolerance;
}

// Convex and simple seen from above, counter-clockwise; collinear corners pass (the mesh keeps
// vertices along straight walls).
bool convexLoop(const NavMeshView& mesh, const std::vector<std::uint32_t>& loop) {
    const std::size_t n = loop.size();
    std::vector<std::uint32_t> sorted = loop;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const MeshPoint a = vertexPoint(mesh, loop[(i + n - 1) % n]), b = vertexPoint(mesh, loop[i]), c = vertexPoint(mesh, loop[(i + 1) % n]);
        const double ex = b.x - a.x, ey = b.y - a.y, fx = c.x - b.x, fy = c.y - b.y;
        const double cross = ex * fy - ey * fx;
        if (cross < -1e-6 * std::sqrt((ex * ex + ey * ey) * (fx * fx + fy * fy))) return false;
        area += a.x * b.y - b.x * a.y;
    }
    return area > 0.0;
}

// P's loop holds the edge u -> v and Q's v -> u: P from v round to u, then Q after u up to v.
bool mergedLoop(const std::vector<std::uint32_t>& p, const std::vector<std::uint32_t>& q, std::uint32_t u, std::uint32_t v,
                std::vector<std::uint32_t>& out) {
    const std::size_t np = p.size(), nq = q.size();
    std::size_t a = np, b = nq;
    for (std::size_t i = 0; i < np; ++i)
        if (p[i] == u && p[(i + 1) % np] == v) a = i;
    for (std::size_t i = 0; i < nq; ++i)
        if (q[i] == v && q[(i + 1) % nq] == u) b = i;
    if (a == np || b == nq) return false;
    out.clear();
    for (std::size_t k = 1; k <= np; ++k) out.push_back(p[(a + k) % np]);
    for (std::size_t k = 2; k < nq; ++k) out.push_back(q[(b + k) % nq]);
    return true;
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t t) {
    while (parent[t] != t) {
        parent[t] = parent[parent[t]];
        t = parent[t];
    }
    return t;
}

double pointToSegment2(double px, double py, const SearchPoint& a, const SearchPoint& b) {
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double s = len2 > 0.0 ? std::clamp(((px - a.x) * dx + (py - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = a.x + s * dx - px, ey = a.y + s * dy - py;
    return std::sqrt(ex * ex + ey * ey);
}

// The 2D distance between two segments (0 when they cross).
double segmentToSegment(const SearchPoint& a, const SearchPoint& b, const SearchPoint& c, const SearchPoint& d) {
    auto orient = [](const SearchPoint& p, const SearchPoint& q, const SearchPoint& r) {
        return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0.0;
    return std::min({pointToSegment2(a.x, a.y, c, d), pointToSegment2(b.x, b.y, c, d), pointToSegment2(c.x, c.y, a, b),
                     pointToSegment2(d.x, d.y, a, b)});
}

// Nodes are the portals; a portal into polygon Q leads to every portal out of Q at the distance
// between the two segments (a lower bound of any way across the convex Q), and the portals
// back from Q sit on the same edge. Shrunk portals: the searches cross only those.
std::vector<float> distancesToFloorChanges(const Router& router, const SearchGraph& graph) {
    const NavMeshView& mesh = router.map().mesh;
    const std::size_t n = graph.portals.size();
    std::vector<double> distance(n, std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    auto offer = [&](std::uint32_t k, double d) {
        if (d < distance[k]) {
            distance[k] = d;
            open.push({d, k});
        }
    };
    for (std::uint32_t k = 0; k < n; ++k) {
        const SearchPortal& portal = graph.portals[k];
        if (mesh.triangles[portal.fromTriangle].floor != mesh.triangles[portal.toTriangle].floor) offer(k, 0.0);
    }
    for (const SearchElevatorLink& searchLink : graph.links) {
        const Router::ElevatorLink& link = router.elevatorLinks(searchLink.fromTriangle)[searchLink.link];
        for (std::uint32_t stop : {link.fromStop, link.toStop}) {
            const NavLocation anchor = router.stopAnchor(stop);
            const std::uint32_t polygon = graph.polygonOf[anchor.triangle];
            for (std::uint32_t k = graph.firstPortal[polygon]; k < graph.firstPortal[polygon + 1]; ++k)
                offer(k, pointToSegment2(anchor.position.x, anchor.position.y, graph.portals[k].right, graph.portals[k].left));
        }
    }
    while (!open.empty()) {
        const auto [d, k] = open.top();
        open.pop();
        if (d > distance[k]) continue;
        const SearchPortal& in = graph.portals[k];
        const std::uint32_t q = in.toPolygon;
        for (std::uint32_t j = graph.firstPortal[q]; j < graph.firstPortal[q + 1]; ++j) {
            const SearchPortal& out = graph.portals[j];
            offer(j, d + segmentToSegment(in.right, in.left, out.right, out.left));
        }
    }
    std::vector<float> result(n);
    // Rounded down to float, so the bound stays a bound.
    for (std::size_t k = 0; k < n; ++k)
        result[k] = std::isfinite(distance[k]) ? std::nextafter(static_cast<float>(distance[k]), 0.0f) : std::numeric_limits<float>::infinity();
    return result;
}

}  // namespace

SearchGraph buildSearchGraph(const Router& router) {
    const RoutingMap& map = router.map();
    const NavMeshView& mesh = map.mesh;
    const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
    auto oneWay = [&](std::uint32_t t) {
        const std::uint32_t e = mesh.triangles[t].element;
        return e < map.directions.size() && map.directions[e] != TravelDirection::Both;
    };
    auto sameKind = [&](std::uint32_t a, std::uint32_t b) {
        const NavTriangle &s = mesh.triangles[a], &t = mesh.triangles[b];
        return s.floor == t.floor && s.element == t.element && s.surfaceClass == t.surfaceClass && s.flags == t.flags;
    };

    // Candidate edges, longest first (dissolving long diagonals first leaves rounder polygons).
    struct Edge {
        double length2;
        std::uint32_t triangle;
        int side;
    };
    std::vector<Edge> edges;
    for (std::uint32_t t = 0; t < n; ++t) {
        if (oneWay(t)) continue;
        for (int i = 0; i < 3; ++i) {
            const std::int32_t nb = mesh.triangles[t].neighbour[i];
            if (nb < 0 || static_cast<std::uint32_t>(nb) <= t || static_cast<std::uint32_t>(nb) >= n) continue;
            if (!sameKind(t, static_cast<std::uint32_t>(nb))) continue;
            const MeshPoint a = vertexPoint(mesh, mesh.triangles[t].v[i]), b = vertexPoint(mesh, mesh.triangles[t].v[(i + 1) % 3]);
            edges.push_back({(a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y), t, i});
        }
    }
    std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
        return std::tie(b.length2, a.triangle, a.side) < std::tie(a.length2, b.triangle, b.side);
    });

    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<std::vector<std::uint32_t>> loops(n);
    std::vector<Plane> planes(n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const NavTriangle& tri = mesh.triangles[t];
        loops[t] = {tri.v[0], tri.v[1], tri.v[2]};
        planes[t] = planeOf(mesh, t);
    }
    std::vector<std::uint32_t> merged;
    for (const Edge& edge : edges) {
        const NavTriangle& tri = mesh.triangles[edge.triangle];
        const std::uint32_t p = findRoot(parent, edge.triangle);
        const std::uint32_t q = findRoot(parent, static_cast<std::uint32_t>(tri.neighbour[edge.side]));
        if (p == q || loops[p].size() + loops[q].size() - 2 > kMaxPolygonVertices || !coplanar(planes[p], planes[q])) continue;
        if (!mergedLoop(loops[p], loops[q], tri.v[edge.side], tri.v[(edge.side + 1) % 3], merged) || !convexLoop(mesh, merged)) continue;
        const std::uint32_t root = std::min(p, q), other = std::max(p, q);
        parent[other] = root;
        loops[root].swap(merged);
        std::vector<std::uint32_t>().swap(loops[other]);
        planes[root] = planes[p];
    }

    SearchGraph graph;
    graph.polygonOf.assign(n, 0);
    std::vector<std::uint32_t> idOfRoot(n, UINT32_MAX);
    std::uint32_t polygons = 0;
    for (std::uint32_t t = 0; t < n; ++t) {
        const std::uint32_t root = findRoot(parent, t);
        if (idOfRoot[root] == UINT32_MAX) idOfRoot[root] = polygons++;
        graph.polygonOf[t] = idOfRoot[root];
    }
    graph.firstTriangle.assign(polygons + 1, 0);
    for (std::uint32_t t = 0; t < n; ++t) ++graph.firstTriangle[graph.polygonOf[t] + 1];
    for (std::uint32_t p = 0; p < polygons; ++p) graph.firstTriangle[p + 1] += graph.firstTriangle[p];
    graph.triangles.resize(n);
    std::vector<std::uint32_t> fill(graph.firstTriangle.begin(), graph.firstTriangle.end() - 1);
    for (std::uint32_t t = 0; t < n; ++t) graph.triangles[fill[graph.polygonOf[t]]++] = t;

    const double clearance = router.settings().clearance;
    graph.firstPortal.reserve(polygons + 1);
    graph.firstLink.reserve(polygons + 1);
    for (std::uint32_t p = 0; p < polygons; ++p) {
        graph.firstPortal.push_back(static_cast<std::uint32_t>(graph.portals.size()));
        graph.firstLink.push_back(static_cast<std::uint32_t>(graph.links.size()));
        for (std::uint32_t k = graph.firstTriangle[p]; k < graph.firstTriangle[p + 1]; ++k) {
            const std::uint32_t t = graph.triangles[k];
            const NavTriangle& tri = mesh.triangles[t];
            for (int i = 0; i < 3; ++i) {
                const std::int32_t nb = tri.neighbour[i];
                if (nb < 0 || static_cast<std::uint32_t>(nb) >= n || graph.polygonOf[static_cast<std::uint32_t>(nb)] == p) continue;
                const auto next = static_cast<std::uint32_t>(nb);
                // As the triangle search shrinks it.
                const ShrunkPortal shrunk = shrunkPortal(router, tri.v[(i + 1) % 3], tri.v[i], clearance);
                SearchPortal portal;
                portal.toPolygon = graph.polygonOf[next];
                portal.fromTriangle = t;
                portal.toTriangle = next;
                portal.right = {shrunk.right.x, shrunk.right.y, shrunk.right.z};
                portal.left = {shrunk.left.x, shrunk.left.y, shrunk.left.z};
                portal.directionAllows = directionAllows(router, t, next);
                graph.portals.push_back(portal);
            }
            const auto& links = router.elevatorLinks(t);
            for (std::uint32_t l = 0; l < links.size(); ++l) graph.links.push_back({t, l});
        }
    }
    graph.firstPortal.push_back(static_cast<std::uint32_t>(graph.portals.size()));
    graph.firstLink.push_back(static_cast<std::uint32_t>(graph.links.size()));

    graph.polygonFloor.resize(polygons);
    for (std::uint32_t p = 0; p < polygons; ++p) graph.polygonFloor[p] = mesh.triangles[graph.triangles[graph.firstTriangle[p]]].floor;
    // One box per pair of elements an edge between floors joins, one per elevator (sorted keys:
    // deterministic).
    std::map<std::pair<std::uint32_t, std::uint32_t>, FloorChangeBox> boxes;
    auto extend = [&](std::pair<std::uint32_t, std::uint32_t> key, double x, double y) {
        auto [it, inserted] = boxes.try_emplace(key, FloorChangeBox{x, y, x, y});
        FloorChangeBox& box = it->second;
        box.minX = std::min(box.minX, x);
        box.minY = std::min(box.minY, y);
        box.maxX = std::max(box.maxX, x);
        box.maxY = std::max(box.maxY, y);
    };
    for (const SearchPortal& portal : graph.portals) {
        const NavTriangle &from = mesh.triangles[portal.fromTriangle], &to = mesh.triangles[portal.toTriangle];
        if (from.floor == to.floor) continue;
        const std::pair key{std::min(from.element, to.element), std::max(from.element, to.element)};
        // The whole edge, not the portal shrunk by the clearance: a bound for any way across.
        const PortalEnds ends = portalBetween(mesh, portal.fromTriangle, portal.toTriangle);
        for (std::uint32_t v : {ends.left, ends.right}) extend(key, mesh.vertices[v].x, mesh.vertices[v].y);
    }
    for (const SearchElevatorLink& searchLink : graph.links) {
        const Router::ElevatorLink& link = router.elevatorLinks(searchLink.fromTriangle)[searchLink.link];
        const std::uint32_t element = mesh.elevatorStops[link.fromStop].element;
        for (std::uint32_t stop : {link.fromStop, link.toStop}) {
            const NavLocation anchor = router.stopAnchor(stop);
            extend({element, UINT32_MAX}, anchor.position.x, anchor.position.y);
        }
    }
    for (const auto& [key, box] : boxes) graph.floorChanges.push_back(box);
    graph.toFloorChange = distancesToFloorChanges(router, graph);
    return graph;
}

}  // namespace libfloor::rt::detail
