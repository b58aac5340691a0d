// SPDX-License-Identifier: Apache-2.0
#include "route_search.hpp"

#include "funnel.hpp"
#include "mesh_points.hpp"
#include "search_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace libfloor::rt::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Point3 {
    double x, y, z;
};

double distance3(Point3 a, Point3 b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)); }

// Per-node (triangle or polygon) search state, reused between queries on one thread (a
// generation stamp marks what belongs to the current query, so nothing is cleared per query).
struct NodeSearchState {
    std::vector<std::uint32_t> stamp;
    std::vector<double> cost;
    std::vector<Point3> entry;
    std::vector<std::int32_t> parent;
    std::vector<std::uint8_t> settled;
    std::uint32_t generation = 0;

    // Returns true when the arrays were (re)sized for n nodes.
    bool beginNodes(std::size_t n) {
        const bool resized = stamp.size() != n;
        if (resized) {
            stamp.assign(n, 0);
            cost.resize(n);
            entry.resize(n);
            parent.resize(n);
            settled.resize(n);
            generation = 0;
        }
        if (++generation == 0) {
            std::fill(stamp.begin(), stamp.end(), 0);
            generation = 1;
        }
        return resized;
    }
    bool seen(std::uint32_t t) const { return stamp[t] == generation; }
    // Returns false when t was already touched in this query.
    bool touchNode(std::uint32_t t) {
        if (seen(t)) return false;
        stamp[t] = generation;
        cost[t] = kInfinity;
        settled[t] = 0;
        parent[t] = -1;
        return true;
    }
};

// Per-triangle search state.
struct SearchState : NodeSearchState {
    std::vector<std::int32_t> viaLink;  // -1 by portal, else index into the parent's links

    void begin(std::size_t n) {
        if (beginNodes(n)) viaLink.resize(n);
    }
    void touch(std::uint32_t t) {
        if (touchNode(t)) viaLink[t] = -1;
    }
};

// The point of segment [a, b] nearest to p in 2D, with z interpolated along the segment.
Point3 nearestOnSegment(Point3 a, Point3 b, Point3 p) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double s = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    return {a.x + s * dx, a.y + s * dy, a.z + s * (b.z - a.z)};
}

// The point of segment [a, b] on the way from p to g: where the 2D line p -> g crosses it, or
// else the end with the shorter detour (z interpolated along the segment).
Point3 towardsOnSegment(Point3 a, Point3 b, Point3 p, Point3 g) {
    const double ex = b.x - a.x, ey = b.y - a.y, dx = g.x - p.x, dy = g.y - p.y;
    const double denominator = ex * dy - ey * dx;
    if (std::abs(denominator) > 1e-12) {
        const double s = ((p.x - a.x) * dy - (p.y - a.y) * dx) / denominator;
        const double t = ((p.x - a.x) * ey - (p.y - a.y) * ex) / denominator;
        if (s >= 0.0 && s <= 1.0 && t >= 0.0) return {a.x + s * ex, a.y + s * ey, a.z + s * (b.z - a.z)};
    }
    auto length = [](double u, double v) { return std::sqrt(u * u + v * v); };  // hypot is slow
    auto detour = [&](Point3 x) { return length(x.x - p.x, x.y - p.y) + length(g.x - x.x, g.y - x.y); };
    return detour(a) <= detour(b) ? a : b;
}

double maxSpeed(const RouterSettings& s, RouteProfile profile) {
    if (profile == RouteProfile::StepFree) return std::max({s.wheelchairSpeed, std::min(s.rampSpeed, s.wheelchairSpeed), 1e-3});
    return std::max({s.walkingSpeed, s.stairSpeed, s.rampSpeed, s.escalatorSpeed, 1e-3});
}

}  // namespace

ShrunkPortal shrunkPortal(const Router& router, std::uint32_t leftVertex, std::uint32_t rightVertex, double clearance) {
    const NavMeshView& mesh = router.map().mesh;
    const MeshPoint l = vertexPoint(mesh, leftVertex), r = vertexPoint(mesh, rightVertex);
    const Portal shrunk = shrinkPortal({{l.x, l.y}, {r.x, r.y}}, router.isBoundaryVertex(leftVertex),
                                       router.isBoundaryVertex(rightVertex), clearance);
    const double width = std::sqrt((l.x - r.x) * (l.x - r.x) + (l.y - r.y) * (l.y - r.y));
    auto zAt = [&](Point2 p) {
        const double s = width > 0.0 ? std::sqrt((p.x - r.x) * (p.x - r.x) + (p.y - r.y) * (p.y - r.y)) / width : 0.0;
        return r.z + s * (l.z - r.z);
    };
    return {{shrunk.right.x, shrunk.right.y, zAt(shrunk.right)}, {shrunk.left.x, shrunk.left.y, zAt(shrunk.left)}};
}

PortalEnds portalBetween(const NavMeshView& mesh, std::uint32_t from, std::uint32_t to) {
    const NavTriangle& t = mesh.triangles[from];
    for (int i = 0; i < 3; ++i)
        if (t.neighbour[i] == static_cast<std::int32_t>(to)) return {t.v[(i + 1) % 3], t.v[i]};
    return {t.v[0], t.v[0]};
}

bool directionAllows(const Router& router, std::uint32_t from, std::uint32_t to) {
    if (!router.hasOneWayElements()) return true;
    const RoutingMap& map = router.map();
    const NavMeshView& mesh = map.mesh;
    auto direction = [&](std::uint32_t t) {
        const std::uint32_t e = mesh.triangles[t].element;
        return e < map.directions.size() ? map.directions[e] : TravelDirection::Both;
    };
    const TravelDirection a = direction(from), b = direction(to);
    if (a == TravelDirection::Both && b == TravelDirection::Both) return true;
    auto centroidZ = [&](std::uint32_t t) { return centroid(mesh, t).z; };
    // On or onto a one-way escalator the height must not go against its direction.
    const double rise = centroidZ(to) - centroidZ(from);
    for (TravelDirection d : {a, b}) {
        if (d == TravelDirection::UpOnly && rise < -1e-3) return false;
        if (d == TravelDirection::DownOnly && rise > 1e-3) return false;
    }
    return true;
}

namespace {

ChannelSearch searchTriangles(const Router& router, const std::vector<bool>& allowed, RouteProfile profile, const NavLocation& start,
                              const NavLocation& goal);

// Per-polygon search state, with its open list.
struct PolygonSearchState : NodeSearchState {
    std::vector<std::pair<double, std::uint32_t>> open;  // a binary heap, smallest first

    void begin(std::size_t n) {
        beginNodes(n);
        open.clear();
    }
    void touch(std::uint32_t p) { touchNode(p); }
    void push(double estimate, std::uint32_t p) {
        open.emplace_back(estimate, p);
        std::push_heap(open.begin(), open.end(), std::greater<>());
    }
    std::pair<double, std::uint32_t> pop() {
        std::pop_heap(open.begin(), open.end(), std::greater<>());
        const auto top = open.back();
        open.pop_back();
        return top;
    }
};

Point3 toPoint3(const SearchPoint& p) { return {p.x, p.y, p.z}; }

// A* over the convex polygons of the search graph for the corridor, then over the triangles of
// the corridor for the channel. Costs as over triangles (a stretch is travelled at its ground's
// speed), but a polygon is crossed in one straight line, and a portal is entered where the way
// from the polygon's entry point to the goal crosses it (else at its end nearer that way):
// with polygons that large, the nearest point of the portal would make the costs zigzag.
ChannelSearch searchPolygons(const Router& router, const std::vector<bool>& allowed, RouteProfile profile, const NavLocation& start,
                             const NavLocation& goal) {
    const SearchGraph& graph = router.searchGraph();
    const RouterSettings& settings = router.settings();
    thread_local PolygonSearchState state;
    state.begin(graph.polygonCount());
    ChannelSearch result;

    const Point3 goalPoint{goal.position.x, goal.position.y, goal.position.z};
    const std::uint32_t goalPolygon = graph.polygonOf[goal.triangle], startPolygon = graph.polygonOf[start.triangle];
    const double inverseSpeed = 1.0 / maxSpeed(settings, profile);
    // Admissible and consistent: from another floor the way passes some floor change, walking on
    // this floor to its nearest floor change first and on the destination's floor from its last.
    const std::uint16_t goalFloor = graph.polygonFloor[goalPolygon];
    thread_local std::vector<double> boxToGoal;
    boxToGoal.clear();
    for (const FloorChangeBox& box : graph.floorChanges) boxToGoal.push_back(box.distance(goalPoint.x, goalPoint.y));
    // On the destination's floor, the way from its nearest floor change to the destination: out
    // of its polygon by a portal, or straight to an elevator anchor in the polygon itself.
    double goalFromChange = kInfinity;
    for (std::uint32_t k = graph.firstPortal[goalPolygon]; k < graph.firstPortal[goalPolygon + 1]; ++k) {
        const SearchPortal& portal = graph.portals[k];
        const Point3 near = nearestOnSegment(toPoint3(portal.right), toPoint3(portal.left), goalPoint);
        goalFromChange = std::min(goalFromChange, std::sqrt((near.x - goalPoint.x) * (near.x - goalPoint.x) + (near.y - goalPoint.y) * (near.y - goalPoint.y)) +
                                                      static_cast<double>(graph.toFloorChange[k]));
    }
    for (std::uint32_t k = graph.firstLink[goalPolygon]; k < graph.firstLink[goalPolygon + 1]; ++k) {
        const SearchElevatorLink& searchLink = graph.links[k];
        const NavLocation anchor = router.stopAnchor(router.elevatorLinks(searchLink.fromTriangle)[searchLink.link].fromStop);
        goalFromChange = std::min(goalFromChange, std::sqrt((anchor.position.x - goalPoint.x) * (anchor.position.x - goalPoint.x) +
                                                            (anchor.position.y - goalPoint.y) * (anchor.position.y - goalPoint.y)));
    }
    // `portal`: the one the polygon was entered by, or -1 (the start, an elevator's arrival).
    auto heuristic = [&](Point3 p, std::uint32_t polygon, std::int32_t portal) {
        const double dx = p.x - goalPoint.x, dy = p.y - goalPoint.y;
        double horizontal = std::sqrt(dx * dx + dy * dy);
        const double rise = goalPoint.z - p.z;
        double onFloor = 0.0;  // the ways on this floor and on the destination's to a floor change
        if (graph.polygonFloor[polygon] != goalFloor && !boxToGoal.empty()) {
            double viaChange = kInfinity, toChange = kInfinity, fromChange = kInfinity;
            for (std::size_t b = 0; b < boxToGoal.size(); ++b) {
                const double here = graph.floorChanges[b].distance(p.x, p.y);
                viaChange = std::min(viaChange, here + boxToGoal[b]);
                toChange = std::min(toChange, here);
                fromChange = std::min(fromChange, boxToGoal[b]);
            }
            horizontal = std::max(horizontal, viaChange);
            // Walked here to the first floor change (the portal Dijkstra's way, or the straight
            // line where that is longer), and from it at least the farther of the destination
            // floor's own way and the straight line.
            if (portal >= 0 && std::isfinite(goalFromChange))
                onFloor = router.travelTimeBound(std::max(static_cast<double>(graph.toFloorChange[static_cast<std::size_t>(portal)]), toChange) +
                                                     std::max(goalFromChange, fromChange),
                                                 rise, profile);
        }
        return std::max({horizontal * inverseSpeed, router.verticalTimeBound(rise, profile), router.travelTimeBound(horizontal, rise, profile),
                         onFloor});
    };

    state.touch(startPolygon);
    state.cost[startPolygon] = 0.0;
    state.entry[startPolygon] = {start.position.x, start.position.y, start.position.z};
    state.push(heuristic(state.entry[startPolygon], startPolygon, -1), startPolygon);
    double bestGoalCost = kInfinity;
    // The polygon is convex: the straight line to the goal stays on the ground of one kind.
    if (startPolygon == goalPolygon) bestGoalCost = router.travelTime(goal.triangle, distance3(state.entry[startPolygon], goalPoint), profile);

    auto relax = [&](std::uint32_t from, std::uint32_t to, Point3 entry, double cost, std::int32_t portal) {
        state.touch(to);
        if (state.settled[to] || cost >= state.cost[to]) return;
        state.cost[to] = cost;
        state.entry[to] = entry;
        state.parent[to] = static_cast<std::int32_t>(from);
        if (to == goalPolygon) bestGoalCost = std::min(bestGoalCost, cost + router.travelTime(goal.triangle, distance3(entry, goalPoint), profile));
        state.push(cost + heuristic(entry, to, portal), to);
    };

    std::vector<std::uint32_t> settledPolygons;
    while (!state.open.empty()) {
        const auto [estimate, p] = state.pop();
        if (state.settled[p]) continue;
        if (estimate >= bestGoalCost) break;
        state.settled[p] = 1;
        settledPolygons.push_back(p);
        const Point3 here = state.entry[p];
        const double costHere = state.cost[p];
        const std::uint32_t firstTriangle = graph.triangles[graph.firstTriangle[p]];
        const double pace = router.travelTime(firstTriangle, 1.0, profile);  // seconds per metre, one for the polygon
        for (std::uint32_t k = graph.firstPortal[p]; k < graph.firstPortal[p + 1]; ++k) {
            const SearchPortal& portal = graph.portals[k];
            if (!portal.directionAllows || !allowed[portal.toTriangle]) continue;
            if (state.stamp[portal.toPolygon] == state.generation && state.settled[portal.toPolygon]) continue;
            const Point3 entry = towardsOnSegment(toPoint3(portal.right), toPoint3(portal.left), here, goalPoint);
            const double cost = costHere + pace * distance3(here, entry);
            relax(p, portal.toPolygon, entry, cost, static_cast<std::int32_t>(k));
        }
        for (std::uint32_t k = graph.firstLink[p]; k < graph.firstLink[p + 1]; ++k) {
            const SearchElevatorLink& searchLink = graph.links[k];
            const Router::ElevatorLink& link = router.elevatorLinks(searchLink.fromTriangle)[searchLink.link];
            if (!allowed[link.toTriangle]) continue;
            const NavLocation from = router.stopAnchor(link.fromStop), to = router.stopAnchor(link.toStop);
            const Point3 boarding{from.position.x, from.position.y, from.position.z};
            const double cost = costHere + router.travelTime(firstTriangle, distance3(here, boarding), profile) +
                                router.elevatorTime(link.fromStop, link.toStop);
            relax(p, graph.polygonOf[link.toTriangle], {to.position.x, to.position.y, to.position.z}, cost, -1);
        }
    }
    if (bestGoalCost == kInfinity || state.stamp[goalPolygon] != state.generation) {
        // The explanations want the triangles the search reached.
        for (std::uint32_t p : settledPolygons)
            for (std::uint32_t k = graph.firstTriangle[p]; k < graph.firstTriangle[p + 1]; ++k) result.reached.push_back(graph.triangles[k]);
        return result;
    }

    // The corridor: the polygons from the start to the goal and those beside them (a polygon
    // path may pass an inner vertex on the side the shortest way does not; the neighbours hold
    // the other side). The triangle search in it picks the channel as it always did.
    thread_local std::vector<bool> corridor;
    corridor.assign(allowed.size(), false);
    auto addPolygon = [&](std::uint32_t polygon) {
        for (std::uint32_t k = graph.firstTriangle[polygon]; k < graph.firstTriangle[polygon + 1]; ++k)
            corridor[graph.triangles[k]] = allowed[graph.triangles[k]];
    };
    for (std::int32_t p = static_cast<std::int32_t>(goalPolygon); p >= 0; p = state.parent[static_cast<std::size_t>(p)]) {
        const auto polygon = static_cast<std::uint32_t>(p);
        addPolygon(polygon);
        for (std::uint32_t k = graph.firstPortal[polygon]; k < graph.firstPortal[polygon + 1]; ++k) addPolygon(graph.portals[k].toPolygon);
        if (polygon == startPolygon) break;
    }
    return searchTriangles(router, corridor, profile, start, goal);
}

}  // namespace

ChannelSearch searchChannel(const Router& router, const std::vector<bool>& allowed, RouteProfile profile,
                            const NavLocation& start, const NavLocation& goal) {
    if (router.settings().searchGraph == RouteSearchGraph::ConvexPolygons) return searchPolygons(router, allowed, profile, start, goal);
    return searchTriangles(router, allowed, profile, start, goal);
}

namespace {

ChannelSearch searchTriangles(const Router& router, const std::vector<bool>& allowed, RouteProfile profile, const NavLocation& start,
                              const NavLocation& goal) {
    const NavMeshView& mesh = router.map().mesh;
    const RouterSettings& settings = router.settings();
    thread_local SearchState state;
    state.begin(mesh.triangles.size());
    ChannelSearch result;

    const Point3 goalPoint{goal.position.x, goal.position.y, goal.position.z};
    const double inverseSpeed = 1.0 / maxSpeed(settings, profile);
    // Admissible: the faster of walking there flat and climbing there, never more than the cost.
    auto heuristic = [&](Point3 p) {
        const double dx = p.x - goalPoint.x, dy = p.y - goalPoint.y;
        return std::max(std::sqrt(dx * dx + dy * dy) * inverseSpeed, router.verticalTimeBound(goalPoint.z - p.z, profile));
    };

    using Entry = std::pair<double, std::uint32_t>;  // (cost + heuristic, triangle)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    state.touch(start.triangle);
    state.cost[start.triangle] = 0.0;
    state.entry[start.triangle] = {start.position.x, start.position.y, start.position.z};
    open.push({heuristic(state.entry[start.triangle]), start.triangle});
    double bestGoalCost = kInfinity;
    if (start.triangle == goal.triangle)
        bestGoalCost = router.travelTime(goal.triangle, distance3(state.entry[start.triangle], goalPoint), profile);

    auto relax = [&](std::uint32_t from, std::uint32_t to, Point3 entry, double cost, std::int32_t link) {
        state.touch(to);
        if (state.settled[to] || cost >= state.cost[to]) return;
        state.cost[to] = cost;
        state.entry[to] = entry;
        state.parent[to] = static_cast<std::int32_t>(from);
        state.viaLink[to] = link;
        if (to == goal.triangle) bestGoalCost = std::min(bestGoalCost, cost + router.travelTime(to, distance3(entry, goalPoint), profile));
        open.push({cost + heuristic(entry), to});
    };

    const double clearance = settings.clearance;
    while (!open.empty()) {
        const auto [estimate, t] = open.top();
        open.pop();
        if (state.settled[t]) continue;
        if (estimate >= bestGoalCost) break;
        state.settled[t] = 1;
        result.reached.push_back(t);
        const Point3 here = state.entry[t];
        const NavTriangle& tri = mesh.triangles[t];
        for (int i = 0; i < 3; ++i) {
            const std::int32_t n = tri.neighbour[i];
            if (n < 0 || !allowed[static_cast<std::size_t>(n)]) continue;
            const auto next = static_cast<std::uint32_t>(n);
            if (!directionAllows(router, t, next)) continue;
            const ShrunkPortal shrunk = shrunkPortal(router, tri.v[(i + 1) % 3], tri.v[i], clearance);
            const Point3 a{shrunk.right.x, shrunk.right.y, shrunk.right.z}, b{shrunk.left.x, shrunk.left.y, shrunk.left.z};
            const Point3 entry = nearestOnSegment(a, b, here);
            relax(t, next, entry, state.cost[t] + router.travelTime(t, distance3(here, entry), profile), -1);
        }
        const auto& links = router.elevatorLinks(t);
        for (std::size_t k = 0; k < links.size(); ++k) {
            const Router::ElevatorLink& link = links[k];
            if (!allowed[link.toTriangle]) continue;
            const NavLocation from = router.stopAnchor(link.fromStop), to = router.stopAnchor(link.toStop);
            const Point3 boarding{from.position.x, from.position.y, from.position.z};
            const double cost = state.cost[t] + router.travelTime(t, distance3(here, boarding), profile) +
                                router.elevatorTime(link.fromStop, link.toStop);
            relax(t, link.toTriangle, {to.position.x, to.position.y, to.position.z}, cost, static_cast<std::int32_t>(k));
        }
    }
    if (bestGoalCost == kInfinity || !state.seen(goal.triangle)) return result;

    result.found = true;
    for (std::int32_t t = static_cast<std::int32_t>(goal.triangle); t >= 0; t = state.parent[static_cast<std::size_t>(t)]) {
        ChannelStep step;
        step.triangle = static_cast<std::uint32_t>(t);
        const std::int32_t link = state.viaLink[static_cast<std::size_t>(t)];
        const std::int32_t parent = state.parent[static_cast<std::size_t>(t)];
        if (link >= 0 && parent >= 0) {
            const Router::ElevatorLink& l = router.elevatorLinks(static_cast<std::uint32_t>(parent))[static_cast<std::size_t>(link)];
            step.byElevator = true;
            step.fromStop = l.fromStop;
            step.toStop = l.toStop;
        }
        result.channel.push_back(step);
        if (static_cast<std::uint32_t>(t) == start.triangle) break;
    }
    std::reverse(result.channel.begin(), result.channel.end());
    return result;
}

}  // namespace

}  // namespace libfloor::rt::detail
