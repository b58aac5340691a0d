// SPDX-License-Identifier: Apache-2.0
#include "line_walk.hpp"

#include "mesh_points.hpp"
#include "route_search.hpp"

#include <cmath>

namespace libfloor::rt::detail {

std::vector<std::uint32_t> walkLine(const Router& router, const std::vector<bool>& allowed, Point2 p, std::uint32_t from,
                                    const LineTarget& target, bool reverse) {
    const NavMeshView& mesh = router.map().mesh;
    const Point2 q = target.point;
    std::vector<std::uint32_t> crossed{from};
    std::uint32_t current = from;
    std::int32_t cameFrom = -1;
    auto orient = [](MeshPoint a, MeshPoint b, Point2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
    // A straight line crosses each triangle at most once; the bound guards degenerate input.
    for (std::size_t step = 0; step <= mesh.triangles.size(); ++step) {
        if (router.locator().contains(current, q.x, q.y)) {
            const double z = router.locator().locationOn(current, q.x, q.y).position.z;
            if (std::abs(z - target.z) > target.maxHeightDifference) return {};
            return crossed;
        }
        const NavTriangle& t = mesh.triangles[current];
        int exit = -1;
        double exitParameter = 0.0;
        for (int i = 0; i < 3; ++i) {
            if (t.neighbour[i] == cameFrom && cameFrom >= 0) continue;
            const MeshPoint a = vertexPoint(mesh, t.v[i]), b = vertexPoint(mesh, t.v[(i + 1) % 3]);
            const double side = orient(a, b, q);
            if (side >= 0.0) continue;
            const double startSide = orient(a, b, p);
            const double parameter = startSide - side > 0.0 ? startSide / (startSide - side) : 0.0;
            if (exit < 0 || parameter < exitParameter) {
                exit = i;
                exitParameter = parameter;
            }
        }
        if (exit < 0) return {};
        const std::int32_t next = t.neighbour[exit];
        if (next < 0 || !allowed[static_cast<std::size_t>(next)]) return {};
        const auto nextTriangle = static_cast<std::uint32_t>(next);
        if (!(reverse ? directionAllows(router, nextTriangle, current) : directionAllows(router, current, nextTriangle))) return {};
        cameFrom = static_cast<std::int32_t>(current);
        current = nextTriangle;
        crossed.push_back(current);
    }
    return {};
}

}  // namespace libfloor::rt::detail
