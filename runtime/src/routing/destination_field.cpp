// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/routing/destination_field.hpp>

#include "line_walk.hpp"
#include "mesh_points.hpp"
#include "route_search.hpp"

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <queue>

namespace libfloor::rt {
namespace {

using detail::MeshPoint;

double distance3(MeshPoint a, MeshPoint b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)); }

// Search nodes: the mesh vertices, then one per elevator stop (its anchor point), then the
// destination point.
struct FieldGraph {
    const Router& router;
    const std::vector<bool>& allowed;
    RouteProfile profile;
    std::uint32_t vertexCount;
    std::uint32_t stopCount;
    NavLocation destination;
    std::vector<std::uint32_t> incidentStart;  // CSR over usable triangles per vertex
    std::vector<std::uint32_t> incident;
    std::vector<std::int64_t> stopOfAnchor;    // per triangle: the stop anchored there, or -1

    std::uint32_t destinationNode() const { return vertexCount + stopCount; }
    bool isVertex(std::uint32_t node) const { return node < vertexCount; }
    bool isStop(std::uint32_t node) const { return node >= vertexCount && node < vertexCount + stopCount; }

    MeshPoint position(std::uint32_t node) const {
        if (isVertex(node)) return detail::vertexPoint(router.map().mesh, node);
        const NavLocation& l = node == destinationNode() ? destination : router.stopAnchor(node - vertexCount);
        return {l.position.x, l.position.y, l.position.z};
    }
    // Walking-equivalent metres per metre on a triangle.
    double factor(std::uint32_t triangle) const {
        return router.travelTime(triangle, 1.0, profile) * router.settings().walkingSpeed;
    }
    // The usable triangle at a node that a line towards `target` starts in.
    std::int64_t startTriangle(std::uint32_t node, MeshPoint target) const {
        if (!isVertex(node)) return node == destinationNode() ? destination.triangle : router.stopAnchor(node - vertexCount).triangle;
        const NavMeshView& mesh = router.map().mesh;
        const MeshPoint p = position(node);
        for (std::uint32_t k = incidentStart[node]; k < incidentStart[node + 1]; ++k) {
            const NavTriangle& t = mesh.triangles[incident[k]];
            int corner = 0;
            while (corner < 3 && t.v[corner] != node) ++corner;
            const MeshPoint a = detail::vertexPoint(mesh, t.v[(corner + 1) % 3]), b = detail::vertexPoint(mesh, t.v[(corner + 2) % 3]);
            // The direction lies in the triangle's wedge at the vertex.
            const double left = (a.x - p.x) * (target.y - p.y) - (a.y - p.y) * (target.x - p.x);
            const double right = (b.x - p.x) * (target.y - p.y) - (b.y - p.y) * (target.x - p.x);
            if (left >= 0.0 && right <= 0.0) return incident[k];
        }
        return -1;
    }
};

}  // namespace

DestinationField DestinationField::compute(const Router& router, const RouteQuery& query) {
    DestinationField field;
    field.m_router = &router;
    field.m_profile = query.profile;
    const NavMeshView& mesh = router.map().mesh;
    if (!router.mapError().empty()) {
        field.m_message = router.mapError();
        return field;
    }
    const int floors = static_cast<int>(std::max<std::size_t>(mesh.floorCount, router.map().floorNames.size()));
    if (query.to.floor < 0 || (floors > 0 && query.to.floor >= floors) || mesh.triangles.empty()) {
        field.m_message = "the destination's floor " + std::to_string(query.to.floor) + " does not exist";
        return field;
    }
    const std::optional<NavLocation> goal = router.locateEndpoint(query.to);
    if (!goal) {
        field.m_status = RouteStatus::DestinationOffMesh;
        field.m_message = "the destination is not on walkable ground";
        return field;
    }
    std::string error;
    const std::vector<bool> allowed = router.allowedTriangles(query, error);
    if (!error.empty()) {
        field.m_message = error;
        return field;
    }
    if (!allowed[goal->triangle]) {
        field.m_status = RouteStatus::DestinationExcluded;
        field.m_message = "the destination lies in an area the profile, a closure or a restriction excludes";
        return field;
    }

    FieldGraph graph{router, allowed, query.profile, static_cast<std::uint32_t>(mesh.vertices.size()),
                     static_cast<std::uint32_t>(mesh.elevatorStops.size()), *goal, {}, {}, {}};
    graph.incidentStart.assign(mesh.vertices.size() + 1, 0);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
        if (allowed[t])
            for (std::uint32_t v : mesh.triangles[t].v) ++graph.incidentStart[v + 1];
    for (std::size_t v = 1; v < graph.incidentStart.size(); ++v) graph.incidentStart[v] += graph.incidentStart[v - 1];
    graph.incident.resize(graph.incidentStart.back());
    {
        std::vector<std::uint32_t> fill(graph.incidentStart.begin(), graph.incidentStart.end() - 1);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
            if (allowed[t])
                for (std::uint32_t v : mesh.triangles[t].v) graph.incident[fill[v]++] = t;
    }
    graph.stopOfAnchor.assign(mesh.triangles.size(), -1);
    for (std::uint32_t s = 0; s < graph.stopCount; ++s)
        if (!router.elevatorLinks(router.stopAnchor(s).triangle).empty()) graph.stopOfAnchor[router.stopAnchor(s).triangle] = s;

    const std::uint32_t nodeCount = graph.destinationNode() + 1;
    std::vector<double> cost(nodeCount, kUnreachable);
    std::vector<std::int64_t> parent(nodeCount, -1);
    std::vector<std::uint8_t> settled(nodeCount, 0), byRide(nodeCount, 0);
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    cost[graph.destinationNode()] = 0.0;
    open.push({0.0, graph.destinationNode()});

    const double minFactor = [&] {
        double f = kUnreachable;
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
            if (allowed[t]) f = std::min(f, graph.factor(t));
        return f;
    }();

    // The pedestrian walks from `to` to `from` over triangle t: one-way escalators must allow it.
    auto edgeAllowed = [&](std::uint32_t t, MeshPoint walkerFrom, MeshPoint walkerTo) {
        const std::uint32_t e = mesh.triangles[t].element;
        if (e >= router.map().directions.size()) return true;
        const double rise = walkerTo.z - walkerFrom.z;
        const TravelDirection d = router.map().directions[e];
        return !(d == TravelDirection::UpOnly && rise < -1e-3) && !(d == TravelDirection::DownOnly && rise > 1e-3);
    };

    auto relax = [&](std::uint32_t u, std::uint32_t w, double direct, bool ride) {
        if (settled[w]) return;
        double best = cost[u] + direct;
        std::int64_t via = u;
        // Any-angle step: straight from u's predecessor when that line is on the mesh and of one kind.
        const std::int64_t pu = parent[u];
        if (!ride && !byRide[u] && pu >= 0 && !graph.isStop(w) && !graph.isStop(static_cast<std::uint32_t>(pu))) {
            const MeshPoint from = graph.position(static_cast<std::uint32_t>(pu)), to = graph.position(w);
            const double straight = distance3(from, to);
            if (cost[static_cast<std::size_t>(pu)] + straight * minFactor < best) {
                const std::int64_t start = graph.startTriangle(static_cast<std::uint32_t>(pu), to);
                if (start >= 0) {
                    const std::vector<std::uint32_t> line =
                        detail::walkLine(router, allowed, {from.x, from.y}, static_cast<std::uint32_t>(start), {{to.x, to.y}, to.z, 0.5}, true);
                    if (!line.empty()) {
                        const double f = graph.factor(line.front());
                        bool uniform = true;
                        for (std::uint32_t t : line) uniform = uniform && std::abs(graph.factor(t) - f) < 1e-9;
                        const double candidate = cost[static_cast<std::size_t>(pu)] + straight * f;
                        if (uniform && candidate < best) {
                            best = candidate;
                            via = pu;
                        }
                    }
                }
            }
        }
        if (best < cost[w]) {
            cost[w] = best;
            parent[w] = via;
            byRide[w] = ride && via == static_cast<std::int64_t>(u);
            open.push({best, w});
        }
    };

    auto relaxTriangle = [&](std::uint32_t u, std::uint32_t t) {
        const MeshPoint p = graph.position(u);
        const double f = graph.factor(t);
        for (std::uint32_t w : mesh.triangles[t].v) {
            if (w == u) continue;
            const MeshPoint q = graph.position(w);
            if (edgeAllowed(t, q, p)) relax(u, w, distance3(p, q) * f, false);
        }
        const std::int64_t stop = graph.stopOfAnchor[t];
        if (stop >= 0 && u != graph.vertexCount + static_cast<std::uint32_t>(stop)) {
            const std::uint32_t node = graph.vertexCount + static_cast<std::uint32_t>(stop);
            relax(u, node, distance3(p, graph.position(node)) * f, false);
        }
    };

    while (!open.empty()) {
        const auto [c, u] = open.top();
        open.pop();
        if (settled[u] || c > cost[u]) continue;
        settled[u] = 1;
        if (graph.isVertex(u)) {
            for (std::uint32_t k = graph.incidentStart[u]; k < graph.incidentStart[u + 1]; ++k) relaxTriangle(u, graph.incident[k]);
        } else if (u == graph.destinationNode()) {
            relaxTriangle(u, goal->triangle);
        } else {
            const std::uint32_t stop = u - graph.vertexCount;
            const std::uint32_t anchor = router.stopAnchor(stop).triangle;
            relaxTriangle(u, anchor);
            // Rides that end here: from every other stop of this elevator.
            for (std::uint32_t o = 0; o < graph.stopCount; ++o) {
                if (o == stop || mesh.elevatorStops[o].element != mesh.elevatorStops[stop].element) continue;
                if (!allowed[router.stopAnchor(o).triangle] || router.elevatorLinks(router.stopAnchor(o).triangle).empty()) continue;
                relax(u, graph.vertexCount + o, router.elevatorTime(o, stop) * router.settings().walkingSpeed, true);
            }
        }
    }

    field.m_vertex.resize(mesh.vertices.size());
    field.m_pivot.assign(mesh.vertices.size(), graph.destinationNode());
    for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        field.m_vertex[v] = cost[v] == kUnreachable ? std::numeric_limits<float>::infinity() : static_cast<float>(cost[v]);
        if (parent[v] >= 0) field.m_pivot[v] = static_cast<std::uint32_t>(parent[v]);
    }
    field.m_nodeCost.assign(cost.begin() + graph.vertexCount, cost.end());
    field.m_allowed = allowed;
    field.m_destination = *goal;
    field.m_status = RouteStatus::Ok;
    return field;
}

double DestinationField::distanceAt(std::uint32_t triangle, double x, double y) const noexcept {
    if (!ok() || !m_router || triangle >= m_router->map().mesh.triangles.size()) return kUnreachable;
    return distanceAt(m_router->locator().locationOn(triangle, x, y));
}

DestinationField::Pivot DestinationField::pivotOf(std::uint32_t vertex) const noexcept {
    const NavMeshView& mesh = m_router->map().mesh;
    const std::uint32_t node = m_pivot[vertex];
    const auto vertexCount = static_cast<std::uint32_t>(mesh.vertices.size());
    if (node < vertexCount) {
        const MeshPoint p = detail::vertexPoint(mesh, node);
        return {p.x, p.y, p.z, static_cast<double>(m_vertex[node])};
    }
    const std::uint32_t stop = node - vertexCount;
    const NavLocation& l = stop < mesh.elevatorStops.size() ? m_router->stopAnchor(stop) : m_destination;
    return {l.position.x, l.position.y, l.position.z, m_nodeCost[node - vertexCount]};
}

double DestinationField::distanceAt(const NavLocation& location) const noexcept {
    if (!ok() || !m_router) return kUnreachable;
    const NavMeshView& mesh = m_router->map().mesh;
    if (location.triangle >= mesh.triangles.size()) return kUnreachable;
    const double walkFactor = m_router->travelTime(location.triangle, 1.0, m_profile) * m_router->settings().walkingSpeed;
    const double px = location.position.x, py = location.position.y, pz = location.position.z;
    if (location.triangle == m_destination.triangle)
        return portable::hypot(px - m_destination.position.x, py - m_destination.position.y) * walkFactor;

    // Per corner: straight to its pivot and on from there (the factor of the corner's own last
    // stretch), and the safe bound through the corner itself.
    const NavTriangle& t = mesh.triangles[location.triangle];
    double estimate[3];
    double bound = kUnreachable;
    int order[3] = {0, 1, 2};
    int finite = 0;
    for (int i = 0; i < 3; ++i) {
        estimate[i] = kUnreachable;
        const std::uint32_t v = t.v[i];
        if (!std::isfinite(m_vertex[v])) continue;
        const MeshPoint corner = detail::vertexPoint(mesh, v);
        const double toCorner = std::sqrt((px - corner.x) * (px - corner.x) + (py - corner.y) * (py - corner.y) + (pz - corner.z) * (pz - corner.z));
        bound = std::min(bound, static_cast<double>(m_vertex[v]) + toCorner * walkFactor);
        const Pivot pivot = pivotOf(v);
        const double cornerToPivot = std::sqrt((corner.x - pivot.x) * (corner.x - pivot.x) + (corner.y - pivot.y) * (corner.y - pivot.y) +
                                               (corner.z - pivot.z) * (corner.z - pivot.z));
        const double factor = cornerToPivot > 1e-9 ? (static_cast<double>(m_vertex[v]) - pivot.cost) / cornerToPivot : walkFactor;
        const double straight = std::sqrt((px - pivot.x) * (px - pivot.x) + (py - pivot.y) * (py - pivot.y) + (pz - pivot.z) * (pz - pivot.z));
        estimate[i] = pivot.cost + straight * std::max(factor, 0.0);
        ++finite;
    }
    if (finite == 0) return kUnreachable;
    std::sort(order, order + 3, [&](int a, int b) { return estimate[a] < estimate[b]; });
    const double lowest = estimate[order[0]], highest = estimate[order[finite - 1]];
    if (highest - lowest <= 1e-3 * (1.0 + lowest)) return std::min(lowest, bound);
    // The corners head for different points (a wall corner is near): take the best one in sight.
    for (int k = 0; k < finite; ++k) {
        const int i = order[k];
        const Pivot pivot = pivotOf(t.v[i]);
        if (estimate[i] >= bound) break;
        const std::vector<std::uint32_t> line =
            detail::walkLine(*m_router, m_allowed, {px, py}, location.triangle, {{pivot.x, pivot.y}, pivot.z, 0.5});
        if (!line.empty()) return estimate[i];
    }
    return bound;
}

}  // namespace libfloor::rt
