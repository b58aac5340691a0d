// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/routing/router.hpp>

#include "route_assembly.hpp"
#include "route_failure.hpp"
#include "route_search.hpp"
#include "mesh_points.hpp"
#include "search_graph.hpp"

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor::rt {
namespace {

const std::vector<Router::ElevatorLink> kNoLinks;

double triangleDistance2(const NavMeshView& mesh, const NavTriangle& t, double x, double y, double& nearX, double& nearY) {
    const detail::MeshPoint corners[3] = {detail::vertexPoint(mesh, t.v[0]), detail::vertexPoint(mesh, t.v[1]),
                                          detail::vertexPoint(mesh, t.v[2])};
    auto orient = [](const detail::MeshPoint& p, const detail::MeshPoint& q, double px, double py) {
        return (q.x - p.x) * (py - p.y) - (q.y - p.y) * (px - p.x);
    };
    if (orient(corners[0], corners[1], x, y) >= 0 && orient(corners[1], corners[2], x, y) >= 0 &&
        orient(corners[2], corners[0], x, y) >= 0) {
        nearX = x;
        nearY = y;
        return 0.0;
    }
    double best = std::numeric_limits<double>::max();
    for (int i = 0; i < 3; ++i) {
        const detail::MeshPoint& p = corners[i];
        const detail::MeshPoint& q = corners[(i + 1) % 3];
        const double dx = q.x - p.x, dy = q.y - p.y;
        const double len2 = dx * dx + dy * dy;
        // Pulled a hair inside so the snapped point is in the triangle, not on its edge.
        const double s = len2 > 0.0 ? std::clamp(((x - p.x) * dx + (y - p.y) * dy) / len2, 1e-6, 1.0 - 1e-6) : 0.0;
        const double px = p.x + s * dx, py = p.y + s * dy;
        const double d2 = (x - px) * (x - px) + (y - py) * (y - py);
        if (d2 < best) {
            best = d2;
            nearX = px;
            nearY = py;
        }
    }
    return best;
}

// A mesh whose indices point outside their arrays is replaced by an empty one (MapBundle checks
// its chunks; a hand-made RoutingMap may not be).
RoutingMap checkedMap(RoutingMap map, std::string& error) {
    const NavMeshView& mesh = map.mesh;
    for (std::size_t i = 0; i < mesh.triangles.size() && error.empty(); ++i) {
        const NavTriangle& t = mesh.triangles[i];
        for (int k = 0; k < 3; ++k) {
            if (t.v[k] >= mesh.vertices.size())
                error = "the navigation mesh is inconsistent: triangle " + std::to_string(i) + " names vertex " + std::to_string(t.v[k]) +
                        " of " + std::to_string(mesh.vertices.size());
            else if (t.neighbour[k] != kNavNoNeighbour &&
                     (t.neighbour[k] < 0 || static_cast<std::size_t>(t.neighbour[k]) >= mesh.triangles.size()))
                error = "the navigation mesh is inconsistent: triangle " + std::to_string(i) + " names neighbour " +
                        std::to_string(t.neighbour[k]) + " of " + std::to_string(mesh.triangles.size());
        }
    }
    if (!error.empty()) map.mesh = NavMeshView{};
    return map;
}

bool isFlatGround(NavSurfaceClass surface) {
    return surface == NavSurfaceClass::Floor || surface == NavSurfaceClass::Door || surface == NavSurfaceClass::Outdoor ||
           surface == NavSurfaceClass::Elevator;
}

}  // namespace

std::string_view toString(RouteStatus status) noexcept {
    switch (status) {
    case RouteStatus::Ok: return "ok";
    case RouteStatus::StartOffMesh: return "start-off-mesh";
    case RouteStatus::DestinationOffMesh: return "destination-off-mesh";
    case RouteStatus::StartExcluded: return "start-excluded";
    case RouteStatus::DestinationExcluded: return "destination-excluded";
    case RouteStatus::NoRoute: return "no-route";
    case RouteStatus::BadQuery: return "bad-query";
    }
    return "bad-query";
}

std::string_view toString(RouteMove move) noexcept {
    switch (move) {
    case RouteMove::Walk: return "walk";
    case RouteMove::Door: return "door";
    case RouteMove::Stairs: return "stairs";
    case RouteMove::Escalator: return "escalator";
    case RouteMove::Ramp: return "ramp";
    case RouteMove::Elevator: return "elevator";
    }
    return "walk";
}

TravelDirection travelDirectionOf(const NavElement& element) noexcept {
    return element.oneWay == 1 ? TravelDirection::UpOnly : element.oneWay == 2 ? TravelDirection::DownOnly : TravelDirection::Both;
}

RoutingMap routingMapOf(const MapBundle& bundle) {
    RoutingMap map;
    map.mesh = bundle.navMesh();
    map.elements = bundle.navElements();
    map.directions.reserve(map.elements.size());
    for (const NavElement& element : map.elements) map.directions.push_back(travelDirectionOf(element));
    for (const BundleFloor& floor : bundle.metadata().floors) map.floorNames.push_back(floor.name.empty() ? floor.id : floor.name);
    return map;
}

Router Router::fromBundle(const MapBundle& bundle, RouterSettings settings) { return Router(routingMapOf(bundle), settings); }

Router::Router(RoutingMap map, RouterSettings settings)
    : m_map(checkedMap(std::move(map), m_mapError)), m_settings(settings), m_locator(m_map.mesh) {
    const NavMeshView& mesh = m_map.mesh;
    const std::size_t vertexCount = mesh.vertices.size();
    m_boundaryVertex.assign(vertexCount, false);
    for (const NavTriangle& t : mesh.triangles)
        for (int i = 0; i < 3; ++i)
            if (t.neighbour[i] < 0 || static_cast<std::size_t>(t.neighbour[i]) >= mesh.triangles.size()) {
                if (t.v[i] < vertexCount) m_boundaryVertex[t.v[i]] = true;
                if (t.v[(i + 1) % 3] < vertexCount) m_boundaryVertex[t.v[(i + 1) % 3]] = true;
            }

    for (TravelDirection d : m_map.directions) m_hasOneWay = m_hasOneWay || d != TravelDirection::Both;

    std::uint16_t floors = mesh.floorCount;
    for (const NavTriangle& t : mesh.triangles) floors = std::max<std::uint16_t>(floors, static_cast<std::uint16_t>(t.floor + 1));
    std::vector<double> flatSum(floors, 0.0), anySum(floors, 0.0);
    std::vector<std::size_t> flatCount(floors, 0), anyCount(floors, 0);
    for (const NavTriangle& t : mesh.triangles) {
        const double z = detail::centroid(mesh, static_cast<std::uint32_t>(&t - mesh.triangles.data())).z;
        anySum[t.floor] += z;
        ++anyCount[t.floor];
        if (isFlatGround(static_cast<NavSurfaceClass>(t.surfaceClass))) {
            flatSum[t.floor] += z;
            ++flatCount[t.floor];
        }
    }
    m_floorElevation.resize(floors, 0.0);
    for (std::uint16_t f = 0; f < floors; ++f)
        m_floorElevation[f] = flatCount[f] ? flatSum[f] / static_cast<double>(flatCount[f])
                              : anyCount[f] ? anySum[f] / static_cast<double>(anyCount[f]) : 0.0;

    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        const NavTriangle& t = mesh.triangles[i];
        const auto surface = static_cast<NavSurfaceClass>(t.surfaceClass);
        double* sine = surface == NavSurfaceClass::Stair || surface == NavSurfaceClass::Landing ? &m_stairSlopeSine
                       : surface == NavSurfaceClass::Escalator                                 ? &m_escalatorSlopeSine
                       : surface == NavSurfaceClass::Ramp                                      ? &m_rampSlopeSine
                                                                                               : nullptr;
        if (!sine) continue;
        const detail::MeshPoint a = detail::vertexPoint(mesh, t.v[0]), b = detail::vertexPoint(mesh, t.v[1]), c = detail::vertexPoint(mesh, t.v[2]);
        const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
        const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
        if (length > 1e-12) *sine = std::max(*sine, std::sqrt(nx * nx + ny * ny) / length);
    }

    for (RouteProfile profile : {RouteProfile::Default, RouteProfile::StepFree, RouteProfile::AvoidEscalators})
        for (int restricted = 0; restricted < 2; ++restricted) {
            std::vector<bool>& usable = m_usable[static_cast<std::size_t>(profile)][restricted];
            usable.assign(mesh.triangles.size(), true);
            for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
                const NavTriangle& t = mesh.triangles[i];
                const NavElement* element = t.element < m_map.elements.size() ? &m_map.elements[t.element] : nullptr;
                if (!restricted && ((t.flags & kNavRestricted) != 0 || (element && element->restricted))) usable[i] = false;
                else if (!profileExclusion(profile, t, element).empty()) usable[i] = false;
            }
        }

    // Elevators: one anchor per stop (the cabin triangle under the cabin's centroid), linked to
    // the anchors of every other stop of the same elevator.
    m_links.resize(mesh.triangles.size());
    m_stopAnchor.resize(mesh.elevatorStops.size());
    std::vector<bool> stopUsable(mesh.elevatorStops.size(), false);
    for (std::size_t s = 0; s < mesh.elevatorStops.size(); ++s) {
        const NavElevatorStop& stop = mesh.elevatorStops[s];
        if (stop.cabinCount == 0 || stop.firstCabin > mesh.cabinTriangles.size() ||
            stop.cabinCount > mesh.cabinTriangles.size() - stop.firstCabin)
            continue;
        double cx = 0.0, cy = 0.0, area = 0.0;
        std::uint32_t largest = 0;
        double largestArea = -1.0;
        bool valid = true;
        for (std::uint32_t k = 0; k < stop.cabinCount; ++k) {
            const std::uint32_t t = mesh.cabinTriangles[stop.firstCabin + k];
            if (t >= mesh.triangles.size()) {
                valid = false;
                break;
            }
            const double a = std::max(1e-9, static_cast<double>(mesh.triangles[t].area));
            const detail::MeshPoint c = detail::centroid(mesh, t);
            cx += a * c.x;
            cy += a * c.y;
            area += a;
            if (a > largestArea) {
                largestArea = a;
                largest = t;
            }
        }
        if (!valid) continue;
        cx /= area;
        cy /= area;
        std::uint32_t anchor = largest;
        bool inside = false;
        for (std::uint32_t k = 0; k < stop.cabinCount && !inside; ++k) {
            const std::uint32_t t = mesh.cabinTriangles[stop.firstCabin + k];
            if (m_locator.contains(t, cx, cy)) {
                anchor = t;
                inside = true;
            }
        }
        if (!inside) {
            const detail::MeshPoint c = detail::centroid(mesh, anchor);
            cx = c.x;
            cy = c.y;
        }
        m_stopAnchor[s] = m_locator.locationOn(anchor, cx, cy);
        stopUsable[s] = true;
    }
    for (std::size_t s = 0; s < mesh.elevatorStops.size(); ++s) {
        if (!stopUsable[s]) continue;
        for (std::size_t o = 0; o < mesh.elevatorStops.size(); ++o)
            if (o != s && stopUsable[o] && mesh.elevatorStops[o].element == mesh.elevatorStops[s].element)
                m_links[m_stopAnchor[s].triangle].push_back(
                    {m_stopAnchor[o].triangle, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(o)});
    }
    double maxRideRise = 0.0;
    for (const auto& links : m_links)
        for (const ElevatorLink& link : links)
            maxRideRise = std::max(maxRideRise, std::abs(stopAnchor(link.toStop).position.z - stopAnchor(link.fromStop).position.z));
    for (RouteProfile profile : {RouteProfile::Default, RouteProfile::StepFree, RouteProfile::AvoidEscalators})
        m_timeBound[static_cast<std::size_t>(profile)] = timeBoundOf(profile, maxRideRise);

    // Last: it reads the boundary vertices, directions and elevator links set up above.
    if (m_settings.searchGraph == RouteSearchGraph::ConvexPolygons)
        m_searchGraph = std::make_shared<const detail::SearchGraph>(detail::buildSearchGraph(*this));
}

std::size_t Router::searchPolygonCount() const noexcept { return m_searchGraph ? m_searchGraph->polygonCount() : 0; }

std::int64_t Router::elementIndex(std::string_view id) const noexcept {
    for (std::size_t i = 0; i < m_map.elements.size(); ++i)
        if (m_map.elements[i].id == id) return static_cast<std::int64_t>(i);
    return -1;
}

std::string Router::floorLabel(int floor) const {
    if (floor >= 0 && static_cast<std::size_t>(floor) < m_map.floorNames.size() && !m_map.floorNames[floor].empty())
        return "floor '" + m_map.floorNames[floor] + "'";
    return "floor " + std::to_string(floor);
}

double Router::floorElevation(int floor) const noexcept {
    if (floor < 0 || static_cast<std::size_t>(floor) >= m_floorElevation.size()) return 0.0;
    return m_floorElevation[floor];
}

const std::vector<Router::ElevatorLink>& Router::elevatorLinks(std::uint32_t triangle) const noexcept {
    return triangle < m_links.size() ? m_links[triangle] : kNoLinks;
}

NavLocation Router::stopAnchor(std::uint32_t stop) const noexcept {
    return stop < m_stopAnchor.size() ? m_stopAnchor[stop] : NavLocation{};
}

double Router::travelTime(std::uint32_t triangle, double metres, RouteProfile profile) const noexcept {
    const auto surface = static_cast<NavSurfaceClass>(m_map.mesh.triangles[triangle].surfaceClass);
    double speed = m_settings.walkingSpeed;
    switch (surface) {
    case NavSurfaceClass::Stair:
    case NavSurfaceClass::Landing: speed = m_settings.stairSpeed; break;
    case NavSurfaceClass::Escalator: speed = m_settings.escalatorSpeed; break;
    case NavSurfaceClass::Ramp: speed = m_settings.rampSpeed; break;
    default: break;
    }
    if (profile == RouteProfile::StepFree)
        speed = surface == NavSurfaceClass::Ramp ? std::min(m_settings.rampSpeed, m_settings.wheelchairSpeed) : m_settings.wheelchairSpeed;
    return metres / std::max(speed, 1e-3);
}

double Router::verticalTimeBound(double rise, RouteProfile profile) const noexcept {
    rise = std::abs(rise);
    if (rise < 1e-3) return 0.0;
    const bool stepFree = profile == RouteProfile::StepFree;
    double rate = 0.0;  // fastest climb in m/s on a slope the profile may use
    if (!stepFree) rate = std::max(rate, m_settings.stairSpeed * m_stairSlopeSine);
    if (!stepFree && profile != RouteProfile::AvoidEscalators) rate = std::max(rate, m_settings.escalatorSpeed * m_escalatorSlopeSine);
    rate = std::max(rate, (stepFree ? std::min(m_settings.rampSpeed, m_settings.wheelchairSpeed) : m_settings.rampSpeed) * m_rampSlopeSine);
    double bound = rate > 0.0 ? rise / rate : std::numeric_limits<double>::infinity();
    if (!m_map.mesh.elevatorStops.empty())
        bound = std::min(bound, m_settings.elevatorWaitTime + m_settings.elevatorStopTime + rise / std::max(m_settings.elevatorSpeed, 1e-3));
    return std::isfinite(bound) ? bound : 0.0;
}

namespace {

// The largest seconds per metre of height mu with lambda * h + mu * c <= 1 for a way of moving
// at `speed` along slopes up to asin(maxSine): h = speed cos(a), c = speed sin(a).
double risePace(double speed, double maxSine, double lambda) {
    if (speed <= 0.0 || maxSine <= 1e-9) return std::numeric_limits<double>::infinity();  // cannot climb
    const double maxCos = std::sqrt(std::max(0.0, 1.0 - maxSine * maxSine));
    auto fits = [&](double mu) {
        // The largest lambda cos(a) + mu sin(a) over a in [0, amax].
        const double peak = portable::atan2(mu, lambda) <= portable::asin(std::min(1.0, maxSine)) ? portable::hypot(lambda, mu) : lambda * maxCos + mu * maxSine;
        return speed * peak <= 1.0;
    };
    double low = 0.0, high = 1.0 / (speed * maxSine);
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (low + high);
        (fits(mid) ? low : high) = mid;
    }
    return low;
}

}  // namespace

Router::TimeBound Router::timeBoundOf(RouteProfile profile, double maxRideRise) const noexcept {
    const bool stepFree = profile == RouteProfile::StepFree;
    TimeBound bound;
    double fastest = stepFree ? m_settings.wheelchairSpeed : std::max({m_settings.walkingSpeed, m_settings.stairSpeed, m_settings.rampSpeed, m_settings.escalatorSpeed});
    fastest = std::max({fastest, stepFree ? std::min(m_settings.rampSpeed, m_settings.wheelchairSpeed) : 0.0, 1e-3});
    bound.perMetre = 1.0 / fastest;
    double mu = std::numeric_limits<double>::infinity();
    if (!stepFree) mu = std::min(mu, risePace(m_settings.stairSpeed, m_stairSlopeSine, bound.perMetre));
    if (!stepFree && profile != RouteProfile::AvoidEscalators) mu = std::min(mu, risePace(m_settings.escalatorSpeed, m_escalatorSlopeSine, bound.perMetre));
    mu = std::min(mu, risePace(stepFree ? std::min(m_settings.rampSpeed, m_settings.wheelchairSpeed) : m_settings.rampSpeed, m_rampSlopeSine, bound.perMetre));
    bound.elevators = maxRideRise > 0.0;
    const double riding = 1.0 / std::max(m_settings.elevatorSpeed, 1e-3);
    bound.rideFixed = m_settings.elevatorWaitTime + m_settings.elevatorStopTime;
    if (bound.elevators) {
        bound.perRiseRiding = std::min(mu, riding);
        // Without counting the wait, a ride must still never cost less than the bound drops by.
        mu = std::min(mu, bound.rideFixed / maxRideRise + riding);
    }
    bound.perRise = std::isfinite(mu) ? mu : 0.0;
    return bound;
}

double Router::travelTimeBound(double horizontal, double rise, RouteProfile profile) const noexcept {
    const std::size_t index = static_cast<std::size_t>(profile);
    if (index >= 3) return 0.0;
    const TimeBound& b = m_timeBound[index];
    rise = std::abs(rise);
    double bound = b.perMetre * horizontal + b.perRise * rise;
    if (b.elevators && rise >= 1e-3) bound = std::min(bound, b.rideFixed + b.perMetre * horizontal + b.perRiseRiding * rise);
    return bound;
}

double Router::elevatorTime(std::uint32_t fromStop, std::uint32_t toStop) const noexcept {
    const double rise = std::abs(stopAnchor(toStop).position.z - stopAnchor(fromStop).position.z);
    return m_settings.elevatorWaitTime + m_settings.elevatorStopTime + rise / std::max(m_settings.elevatorSpeed, 1e-3);
}

std::optional<NavLocation> Router::locateEndpoint(const RouteEndpoint& endpoint) const {
    if (!std::isfinite(endpoint.x) || !std::isfinite(endpoint.y) || (endpoint.z && !std::isfinite(*endpoint.z))) return std::nullopt;
    const double z = endpoint.z ? *endpoint.z : floorElevation(endpoint.floor);
    if (auto located = m_locator.locate({endpoint.x, endpoint.y, z}, 1.0)) return located;
    // Off the mesh (a label point in the eroded margin along a wall, a click beside a door):
    // the nearest point of a triangle at that height within snapDistance.
    const NavMeshView& mesh = m_map.mesh;
    const double limit2 = m_settings.snapDistance * m_settings.snapDistance;
    double best = limit2;
    std::optional<NavLocation> result;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const NavTriangle& tri = mesh.triangles[t];
        double nx = 0.0, ny = 0.0;
        const double d2 = triangleDistance2(mesh, tri, endpoint.x, endpoint.y, nx, ny);
        if (d2 > best) continue;
        const NavLocation location = m_locator.locationOn(t, nx, ny);
        if (std::abs(location.position.z - z) > 1.0) continue;
        best = d2;
        result = location;
    }
    return result;
}

std::vector<bool> Router::allowedTriangles(const RouteQuery& query, std::string& error) const {
    const NavMeshView& mesh = m_map.mesh;
    std::vector<bool> closedElement(m_map.elements.size(), false);
    bool anyClosed = false;
    for (const std::string& id : query.closedElements) {
        const std::int64_t index = elementIndex(id);
        if (index < 0) {
            error = "unknown element id '" + id + "' in the closures";
            return {};
        }
        closedElement[static_cast<std::size_t>(index)] = true;
        anyClosed = true;
    }
    const auto profile = static_cast<std::size_t>(query.profile);
    std::vector<bool> allowed = profile < 3 ? m_usable[profile][query.allowRestricted ? 1 : 0] : std::vector<bool>(mesh.triangles.size(), false);
    if (anyClosed)
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
            if (mesh.triangles[i].element < closedElement.size() && closedElement[mesh.triangles[i].element]) allowed[i] = false;
    return allowed;
}

RouteResult Router::route(const RouteQuery& query) const {
    RouteResult result;
    if (!m_mapError.empty()) {
        result.message = m_mapError;
        return result;
    }
    const int floors = static_cast<int>(m_floorElevation.size());
    for (const RouteEndpoint* e : {&query.from, &query.to})
        if (e->floor < 0 || e->floor >= floors) {
            result.message = (e == &query.from ? "the start's floor " : "the destination's floor ") + std::to_string(e->floor) +
                             " does not exist (the map has " + std::to_string(floors) + " floors)";
            return result;
        }
    const std::optional<NavLocation> start = locateEndpoint(query.from);
    if (!start) {
        result.status = RouteStatus::StartOffMesh;
        result.message = detail::describeOffMesh(*this, query.from, "start");
        return result;
    }
    const std::optional<NavLocation> goal = locateEndpoint(query.to);
    if (!goal) {
        result.status = RouteStatus::DestinationOffMesh;
        result.message = detail::describeOffMesh(*this, query.to, "destination");
        return result;
    }
    std::string error;
    std::vector<bool> allowed = allowedTriangles(query, error);
    if (!error.empty()) {
        result.message = error;
        return result;
    }
    // Someone inside a restricted area may always walk out of it (and a destination inside one is
    // reachable only with allowRestricted).
    const NavMeshView& mesh = m_map.mesh;
    const std::uint32_t startElement = mesh.triangles[start->triangle].element;
    if (!allowed[start->triangle] && !query.allowRestricted) {
        RouteQuery relaxed = query;
        relaxed.allowRestricted = true;
        std::string ignored;
        if (allowedTriangles(relaxed, ignored)[start->triangle])
            for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
                if (mesh.triangles[i].element == startElement) allowed[i] = true;
    }
    if (!allowed[start->triangle]) {
        result.status = RouteStatus::StartExcluded;
        result.message = detail::describeExclusion(*this, query, start->triangle, "start");
        return result;
    }
    if (!allowed[goal->triangle]) {
        result.status = RouteStatus::DestinationExcluded;
        result.message = detail::describeExclusion(*this, query, goal->triangle, "destination");
        return result;
    }
    detail::ChannelSearch search = detail::searchChannel(*this, allowed, query.profile, *start, *goal);
    if (!search.found && !query.allowRestricted && detail::allowRestrictedExits(*this, query, search, *goal, allowed))
        search = detail::searchChannel(*this, allowed, query.profile, *start, *goal);
    if (!search.found) {
        result.status = RouteStatus::NoRoute;
        result.message = detail::explainNoRoute(*this, query, allowed, search, *start, *goal);
        return result;
    }
    return detail::assembleRoute(*this, allowed, search.channel, *start, *goal, query.profile);
}

}  // namespace libfloor::rt
