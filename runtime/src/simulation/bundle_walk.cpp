// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/bundle_walk.hpp>

#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/portable_math.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/routing/router.hpp>
#include <libfloor_rt/simulation/sim_random.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <utility>

namespace libfloor::rt {

namespace {

std::vector<std::string> elementIdsOf(const MapBundle& bundle, std::initializer_list<NavElementKind> kinds) {
    std::vector<std::string> ids;
    for (const NavElement& e : bundle.navElements()) {
        if (std::find(kinds.begin(), kinds.end(), e.kind) != kinds.end() && !e.id.empty()) ids.push_back(e.id);
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

std::string describeStop(const SimWaypoint& w, std::size_t index) {
    return "stop " + std::to_string(index + 1) + " (" + formatNumber(w.point.x, 2) + ", " + formatNumber(w.point.y, 2) + ", floor " +
           std::to_string(w.point.floor) + ")";
}

SimPoint simPointOf(const RoutePoint& p) { return {p.x, p.y, p.z, static_cast<int>(p.floor)}; }

}  // namespace

BundleWalkPlan walkPlanOnBundle(const MapBundle& bundle, std::span<const SimWaypoint> stops) {
    BundleWalkPlan out;
    if (stops.empty()) {
        out.error = "no stops to walk";
        return out;
    }
    const Router router = Router::fromBundle(bundle);
    const std::vector<std::string> elevators = elementIdsOf(bundle, {NavElementKind::Elevator});
    out.stops.assign(stops.begin(), stops.end());

    // The first stop on the mesh (it has no leg to route).
    RouteEndpoint first{stops[0].point.x, stops[0].point.y, stops[0].point.floor, std::nullopt};
    const std::optional<NavLocation> start = router.locateEndpoint(first);
    if (!start) {
        out.failedStop = 0;
        out.error = describeStop(stops[0], 0) + " is not on the navigation mesh (nor within the router's snap distance)";
        return out;
    }
    out.plan.start = {start->position.x, start->position.y, start->position.z, stops[0].point.floor};
    out.stops[0].point = out.plan.start;
    if (stops[0].dwellS > 0.0) out.plan.dwell(stops[0].dwellS);
    bool headingSet = false;
    // Appends the route of `query` to the plan; the route's last point, or nothing.
    const auto walkRoute = [&](const RouteQuery& query, std::string& why) -> std::optional<RoutePoint> {
        const RouteResult route = router.route(query);
        if (!route.ok()) {
            why = std::string(toString(route.status)) + (route.message.empty() ? "" : " (" + route.message + ")");
            return std::nullopt;
        }
        for (std::size_t k = 0; k + 1 < route.points.size(); ++k) {
            const RoutePoint& p = route.points[k];
            const RoutePoint& q = route.points[k + 1];
            if (p.move == RouteMove::Elevator) {
                out.plan.elevator(simPointOf(q));
                continue;
            }
            if (!headingSet && portable::hypot(q.x - p.x, q.y - p.y) > 1e-6) {
                out.plan.startHeadingRad = portable::atan2(q.y - p.y, q.x - p.x);
                headingSet = true;
            }
            const bool climbing = p.move == RouteMove::Stairs || p.move == RouteMove::Escalator;
            out.plan.walk(simPointOf(q), climbing ? SimGround::Stairs : SimGround::Floor);
        }
        return route.points.back();
    };
    const NavMeshView& mesh = bundle.navMesh();
    for (std::size_t i = 1; i < stops.size(); ++i) {
        const SimPoint& from = out.stops[i - 1].point;
        const RouteEndpoint target{stops[i].point.x, stops[i].point.y, stops[i].point.floor, std::nullopt};
        std::string why;
        std::optional<RoutePoint> end;
        if (stops[i].via == FloorChange::Elevator && stops[i].point.floor != from.floor) {
            // Walk to the nearest cabin serving both floors, ride, walk on: explicit, so that
            // stairs elsewhere on a floor (split levels) stay usable on the way. Both walks end
            // or start in the cabin, so the elevators cannot be closed for them; they stay on
            // one floor each, where the router has no reason to ride.
            std::optional<std::pair<std::uint32_t, std::uint32_t>> best;
            double bestDistance = 0.0;
            for (std::uint32_t a = 0; a < mesh.elevatorStops.size(); ++a) {
                if (mesh.elevatorStops[a].floor != from.floor) continue;
                for (std::uint32_t b = 0; b < mesh.elevatorStops.size(); ++b) {
                    if (mesh.elevatorStops[b].element != mesh.elevatorStops[a].element ||
                        mesh.elevatorStops[b].floor != stops[i].point.floor)
                        continue;
                    const NavLocation anchor = router.stopAnchor(a);
                    const double d = portable::hypot(anchor.position.x - from.x, anchor.position.y - from.y);
                    if (!best || d < bestDistance) {
                        best = {a, b};
                        bestDistance = d;
                    }
                }
            }
            if (!best) {
                why = "no elevator serves both floors";
            } else {
                const NavLocation cabinFrom = router.stopAnchor(best->first);
                const NavLocation cabinTo = router.stopAnchor(best->second);
                RouteQuery toCabin;
                toCabin.from = {from.x, from.y, from.floor, from.z};
                toCabin.to = {cabinFrom.position.x, cabinFrom.position.y, from.floor, cabinFrom.position.z};
                if (walkRoute(toCabin, why)) {
                    out.plan.elevator({cabinTo.position.x, cabinTo.position.y, cabinTo.position.z, stops[i].point.floor});
                    RouteQuery onward;
                    onward.from = {cabinTo.position.x, cabinTo.position.y, stops[i].point.floor, cabinTo.position.z};
                    onward.to = target;
                    end = walkRoute(onward, why);
                }
            }
        } else {
            RouteQuery query;
            query.from = {from.x, from.y, from.floor, from.z};
            query.to = target;
            if (stops[i].via == FloorChange::Stairs) query.closedElements = elevators;
            end = walkRoute(query, why);
        }
        if (!end) {
            out.failedStop = i;
            out.error = "no route from " + describeStop(out.stops[i - 1], i - 1) + " to " + describeStop(stops[i], i) +
                        (stops[i].via == FloorChange::Stairs ? " by stairs" : stops[i].via == FloorChange::Elevator ? " by elevator" : "") +
                        ": " + why;
            return out;
        }
        out.stops[i].point = simPointOf(*end);
        out.stops[i].point.floor = stops[i].point.floor;
        if (stops[i].dwellS > 0.0) out.plan.dwell(stops[i].dwellS);
    }
    out.ok = true;
    return out;
}

std::vector<SimWaypoint> defaultWalkStops(const MapBundle& bundle, std::uint64_t seed, int roomsPerFloor) {
    SimRandom random(seed, "default-walk");
    const BundleMetadata& meta = bundle.metadata();
    const NavMeshView& mesh = bundle.navMesh();
    std::vector<int> floors(meta.floors.size());
    std::iota(floors.begin(), floors.end(), 0);
    std::stable_sort(floors.begin(), floors.end(), [&](int a, int b) {
        return meta.floors[static_cast<std::size_t>(a)].elevation < meta.floors[static_cast<std::size_t>(b)].elevation;
    });
    // Floors the mesh actually has ground on.
    std::vector<bool> walkable(meta.floors.size(), false);
    for (const NavTriangle& t : mesh.triangles) {
        if (t.floor < walkable.size() && t.surfaceClass == static_cast<std::uint8_t>(NavSurfaceClass::Floor)) walkable[t.floor] = true;
    }
    const auto pickOnFloor = [&](int floor, int count, std::vector<SimWaypoint>& out, FloorChange via) {
        std::vector<const BundlePlace*> rooms;
        for (const BundlePlace& p : bundle.places()) {
            if (p.isRoom && p.walkable && !p.restricted && p.floor == floor) rooms.push_back(&p);
        }
        std::sort(rooms.begin(), rooms.end(), [](const BundlePlace* a, const BundlePlace* b) { return a->id < b->id; });
        for (int k = 0; k < count; ++k) {
            SimWaypoint w;
            w.dwellS = random.uniform(3.0, 10.0);
            w.via = k == 0 ? via : FloorChange::Any;
            w.point.floor = floor;
            if (!rooms.empty()) {
                const std::size_t i = random.index(rooms.size());
                w.point.x = rooms[i]->x;
                w.point.y = rooms[i]->y;
                rooms.erase(rooms.begin() + static_cast<std::ptrdiff_t>(i));
            } else {
                std::vector<std::uint32_t> candidates;
                for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
                    const NavTriangle& tri = mesh.triangles[t];
                    if (tri.floor == floor && tri.surfaceClass == static_cast<std::uint8_t>(NavSurfaceClass::Floor) &&
                        (tri.flags & kNavRestricted) == 0)
                        candidates.push_back(t);
                }
                if (candidates.empty()) return;
                const std::uint32_t t = pickTriangleByArea(mesh, candidates, random.uniform());
                const double u = random.uniform();
                const double v = random.uniform();
                const NavLocation at = samplePointOnTriangle(mesh, t, u, v);
                w.point.x = at.position.x;
                w.point.y = at.position.y;
            }
            out.push_back(w);
        }
    };
    std::vector<SimWaypoint> stops;
    int lowest = -1;
    for (const int f : floors) {
        if (!walkable[static_cast<std::size_t>(f)]) continue;
        if (lowest < 0) lowest = f;
        pickOnFloor(f, std::max(roomsPerFloor, 1) + (stops.empty() ? 1 : 0), stops, FloorChange::Stairs);
    }
    // Down by the elevator with the largest rise: from its top stop (reached by stairs when the
    // walk ended elsewhere) to its bottom stop, then by stairs to the lowest floor if needed.
    const auto elevation = [&](int f) { return meta.floors[static_cast<std::size_t>(f)].elevation; };
    int top = -1, bottom = -1;
    for (const NavElevatorStop& a : mesh.elevatorStops) {
        for (const NavElevatorStop& b : mesh.elevatorStops) {
            if (b.element != a.element || a.floor >= meta.floors.size() || b.floor >= meta.floors.size()) continue;
            if (!(elevation(a.floor) > elevation(b.floor))) continue;
            if (top < 0 || elevation(a.floor) - elevation(b.floor) > elevation(top) - elevation(bottom)) {
                top = a.floor;
                bottom = b.floor;
            }
        }
    }
    if (top >= 0 && stops.size() > 1) {
        if (stops.back().point.floor != top) pickOnFloor(top, 1, stops, FloorChange::Stairs);
        pickOnFloor(bottom, 1, stops, FloorChange::Elevator);
        if (bottom != lowest) pickOnFloor(lowest, 1, stops, FloorChange::Stairs);
    }
    return stops;
}

}  // namespace libfloor::rt
