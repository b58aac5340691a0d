// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/routing/grid_distance_field.hpp>

#include <libfloor_rt/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <queue>

namespace libfloor::rt {

GridDistanceField computeGridDistanceField(const NavGridView& grid, NavPoint destination, const GridFieldOptions& options) {
    GridDistanceField field;
    const std::size_t n = grid.vertices.size();
    if (n == 0) {
        field.message = "the navigation grid is empty";
        return field;
    }
    const std::uint32_t target = grid.findVertex(destination.x, destination.y, destination.z, options.maxSnapHeight);
    if (target == kNoVertex) {
        field.message = "the destination (" + formatNumber(destination.x, 2) + ", " + formatNumber(destination.y, 2) + ", " +
                        formatNumber(destination.z, 2) + ") has no grid vertex within " + formatNumber(options.maxSnapHeight, 2) +
                        " m in height";
        return field;
    }
    auto usable = [&](std::uint32_t v) {
        const NavSurfaceClass surface = grid.surfaceClass(v);
        if (options.stepFree && (surface == NavSurfaceClass::Stair || surface == NavSurfaceClass::Landing ||
                                 surface == NavSurfaceClass::Escalator))
            return false;
        return !(options.avoidEscalators && surface == NavSurfaceClass::Escalator);
    };
    if (!usable(target)) {
        field.message = "the destination's vertex is on ground the options exclude";
        return field;
    }
    const double floorImportance = std::max({options.minImportance, static_cast<double>(grid.header.importanceFloor), 1e-6});
    field.distance.assign(n, std::numeric_limits<float>::infinity());
    field.next.assign(n, kNoVertex);
    std::vector<double> cost(n, std::numeric_limits<double>::infinity());
    std::vector<std::uint8_t> settled(n, 0);
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    cost[target] = 0.0;
    open.push({0.0, target});
    while (!open.empty()) {
        const auto [c, v] = open.top();
        open.pop();
        if (settled[v]) continue;
        settled[v] = 1;
        // (3.31) as the thesis runs it, from the destination: the edge from the settled v_i to
        // v_j costs dist_xyz / ι_j, so stepping next to a wall is dear.
        for (std::uint32_t u : grid.neighboursOf(v)) {
            if (u >= n || settled[u] || !usable(u)) continue;
            const double importance = options.useImportance ? std::max(grid.importance(u), floorImportance) : 1.0;
            const double candidate = c + grid.edgeLength(u, v) / importance;
            if (candidate < cost[u]) {
                cost[u] = candidate;
                field.next[u] = v;
                open.push({candidate, u});
            }
        }
    }
    for (std::size_t v = 0; v < n; ++v)
        if (std::isfinite(cost[v])) field.distance[v] = static_cast<float>(cost[v]);
    field.destination = target;
    field.ok = true;
    return field;
}

std::vector<std::uint32_t> gridRouteFrom(const GridDistanceField& field, std::uint32_t start) {
    std::vector<std::uint32_t> route;
    if (!field.ok || start >= field.distance.size() || !std::isfinite(field.distance[start])) return route;
    // `next` descends strictly in distance, so the walk ends at the destination.
    for (std::uint32_t v = start; v != kNoVertex && route.size() <= field.distance.size(); v = field.next[v]) route.push_back(v);
    return route;
}

}  // namespace libfloor::rt
