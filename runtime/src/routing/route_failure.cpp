// SPDX-License-Identifier: Apache-2.0
#include "route_failure.hpp"

#include <libfloor_rt/number_format.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace libfloor::rt::detail {
namespace {

const NavElement* elementOf(const Router& router, std::uint32_t triangle) {
    const std::uint32_t e = router.map().mesh.triangles[triangle].element;
    return e < router.map().elements.size() ? &router.map().elements[e] : nullptr;
}

std::string elementName(const Router& router, std::uint32_t triangle) {
    const NavElement* element = elementOf(router, triangle);
    return element ? describeElement(*element) : "triangle " + std::to_string(triangle);
}

// Why a query excludes a triangle: closure, restriction or profile.
std::string exclusionReason(const Router& router, const RouteQuery& query, std::uint32_t triangle) {
    const NavTriangle& t = router.map().mesh.triangles[triangle];
    const NavElement* element = elementOf(router, triangle);
    if (element && std::find(query.closedElements.begin(), query.closedElements.end(), element->id) != query.closedElements.end())
        return "closed";
    if (!query.allowRestricted && ((t.flags & kNavRestricted) != 0 || (element && element->restricted))) return "restricted";
    return profileExclusion(query.profile, t, element);
}

std::string routeKind(const RouteQuery& query) {
    switch (query.profile) {
    case RouteProfile::StepFree: return "no step-free route";
    case RouteProfile::AvoidEscalators: return "no route without escalators";
    case RouteProfile::Default: break;
    }
    return "no route";
}

// Triangles reachable from `from` over every shared edge and elevator link, ignoring profile,
// closures, restrictions and escalator directions, without entering `barrier`.
std::vector<bool> reachableIgnoringRules(const Router& router, std::uint32_t from, const std::vector<bool>& barrier) {
    const NavMeshView& mesh = router.map().mesh;
    std::vector<bool> seen(mesh.triangles.size(), false);
    std::vector<std::uint32_t> queue{from};
    seen[from] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::uint32_t t = queue[head];
        auto visit = [&](std::uint32_t n) {
            if (n < seen.size() && !seen[n] && !barrier[n]) {
                seen[n] = true;
                queue.push_back(n);
            }
        };
        for (std::int32_t n : mesh.triangles[t].neighbour)
            if (n >= 0) visit(static_cast<std::uint32_t>(n));
        for (const Router::ElevatorLink& link : router.elevatorLinks(t)) visit(link.toTriangle);
    }
    return seen;
}

}  // namespace

bool allowRestrictedExits(const Router& router, const RouteQuery& query, const ChannelSearch& search, const NavLocation& goal,
                          std::vector<bool>& allowed) {
    const NavMeshView& mesh = router.map().mesh;
    const std::size_t n = mesh.triangles.size();
    std::vector<bool> reached(n, false);
    double startArea = 0.0;
    for (std::uint32_t t : search.reached) {
        reached[t] = true;
        startArea += static_cast<double>(mesh.triangles[t].area);
    }
    // The destination's area under the same rules.
    double goalArea = 0.0;
    std::vector<bool> seen(n, false);
    std::vector<std::uint32_t> queue{goal.triangle};
    seen[goal.triangle] = true;
    for (std::size_t head = 0; head < queue.size() && goalArea <= startArea; ++head) {
        const std::uint32_t t = queue[head];
        goalArea += static_cast<double>(mesh.triangles[t].area);
        auto visit = [&](std::uint32_t next) {
            if (next < n && !seen[next] && allowed[next]) {
                seen[next] = true;
                queue.push_back(next);
            }
        };
        for (std::int32_t nb : mesh.triangles[t].neighbour)
            if (nb >= 0) visit(static_cast<std::uint32_t>(nb));
        for (const Router::ElevatorLink& link : router.elevatorLinks(t)) visit(link.toTriangle);
    }
    if (goalArea <= startArea) return false;
    std::vector<bool> exitElement(router.map().elements.size(), false);
    bool any = false;
    for (std::uint32_t t : search.reached)
        for (std::int32_t nb : mesh.triangles[t].neighbour) {
            if (nb < 0 || allowed[static_cast<std::size_t>(nb)]) continue;
            const std::uint32_t e = mesh.triangles[static_cast<std::size_t>(nb)].element;
            if (e < exitElement.size() && exclusionReason(router, query, static_cast<std::uint32_t>(nb)) == "restricted") {
                exitElement[e] = true;
                any = true;
            }
        }
    if (!any) return false;
    RouteQuery staff = query;
    staff.allowRestricted = true;
    std::string ignored;
    const std::vector<bool> staffAllowed = router.allowedTriangles(staff, ignored);
    for (std::size_t t = 0; t < n; ++t) {
        const std::uint32_t e = mesh.triangles[t].element;
        if (e < exitElement.size() && exitElement[e] && staffAllowed[t]) allowed[t] = true;
    }
    return true;
}

std::string describeOffMesh(const Router& router, const RouteEndpoint& endpoint, const char* which) {
    return std::string("the ") + which + " (" + formatNumber(endpoint.x, 2) + ", " + formatNumber(endpoint.y, 2) + ") on " +
           router.floorLabel(endpoint.floor) + " is not on walkable ground (nothing within " +
           formatNumber(router.settings().snapDistance, 1) + " m)";
}

std::string describeExclusion(const Router& router, const RouteQuery& query, std::uint32_t triangle, const char* which) {
    const std::string reason = exclusionReason(router, query, triangle);
    std::string text = std::string("the ") + which + " lies in " + elementName(router, triangle);
    if (reason == "closed") return text + ", which is closed";
    if (reason == "restricted") return text + ", a restricted area (staff only)";
    return text + ", which the " + std::string(toString(query.profile)) + " profile excludes (" + reason + ")";
}

std::string explainNoRoute(const Router& router, const RouteQuery& query, const std::vector<bool>& allowed,
                           const ChannelSearch& search, const NavLocation& start, const NavLocation& goal) {
    const NavMeshView& mesh = router.map().mesh;
    const std::size_t n = mesh.triangles.size();
    std::vector<bool> reached(n, false);
    for (std::uint32_t t : search.reached) reached[t] = true;
    const std::string prefix = routeKind(query);
    const int goalFloor = mesh.triangles[goal.triangle].floor;

    const std::vector<bool> noBarrier(n, false);
    if (!reachableIgnoringRules(router, start.triangle, noBarrier)[goal.triangle])
        return prefix + ": the map has no walkable connection at all from the start (" +
               router.floorLabel(mesh.triangles[start.triangle].floor) + ") to the destination (" + router.floorLabel(goalFloor) +
               ")";

    // Every route must leave the area reached under the rules through an excluded element next
    // to it; of those, name the ones from which the destination can be reached at all.
    const std::vector<bool> fromGoal = reachableIgnoringRules(router, goal.triangle, reached);
    std::map<std::string, std::string> blockers;  // description -> reason, sorted for determinism
    for (std::uint32_t t : search.reached) {
        auto consider = [&](std::uint32_t next, bool againstDirection) {
            if (reached[next] || !fromGoal[next]) return;
            const std::string reason =
                !allowed[next] ? exclusionReason(router, query, next) : againstDirection ? "runs the other way" : std::string();
            if (reason.empty()) return;
            blockers.emplace(elementName(router, next), reason);
        };
        for (std::int32_t nb : mesh.triangles[t].neighbour)
            if (nb >= 0) consider(static_cast<std::uint32_t>(nb), allowed[static_cast<std::size_t>(nb)] && !directionAllows(router, t, static_cast<std::uint32_t>(nb)));
        for (const Router::ElevatorLink& link : router.elevatorLinks(t)) consider(link.toTriangle, false);
    }
    std::set<int> reachedFloors;
    for (std::uint32_t t : search.reached) reachedFloors.insert(mesh.triangles[t].floor);
    std::string text = prefix + ": " +
                       (reachedFloors.count(goalFloor) ? std::string("the destination") : router.floorLabel(goalFloor)) +
                       " is reachable only through ";
    if (blockers.empty()) return prefix + ": the destination cannot be reached under the profile and closures";
    std::size_t listed = 0;
    for (const auto& [name, reason] : blockers) {
        if (listed == 6) {
            text += " and " + std::to_string(blockers.size() - listed) + " more";
            break;
        }
        if (listed > 0) text += listed + 1 == blockers.size() ? " or " : ", ";
        text += name + " (" + reason + ")";
        ++listed;
    }
    return text;
}

}  // namespace libfloor::rt::detail
