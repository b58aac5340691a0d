// SPDX-License-Identifier: Apache-2.0
#pragma once

// A* for the channel of triangles (thesis 3.6.3 step 1). Over triangles, a triangle is entered
// at the point of its (clearance-shrunk) portal nearest to where the previous one was entered,
// so the costs follow the later string-pulled path closely; costs are seconds. By default a
// first A* over the router's convex polygons (search_graph.hpp) finds the corridor, and the
// triangle search runs inside it; RouteSearchGraph::Triangles searches all triangles.

#include "mesh_points.hpp"

#include <libfloor_rt/routing/router.hpp>

#include <cstdint>
#include <vector>

namespace libfloor::rt::detail {

struct ChannelStep {
    std::uint32_t triangle = 0;
    bool byElevator = false;  // reached from the previous step by an elevator ride
    std::uint32_t fromStop = 0, toStop = 0;
};

struct ChannelSearch {
    bool found = false;
    std::vector<ChannelStep> channel;   // start triangle first
    std::vector<std::uint32_t> reached; // every triangle the search settled (for explanations)
};

// Whether a step from triangle `from` to its neighbour `to` respects one-way escalators.
bool directionAllows(const Router& router, std::uint32_t from, std::uint32_t to);

ChannelSearch searchChannel(const Router& router, const std::vector<bool>& allowed, RouteProfile profile,
                            const NavLocation& start, const NavLocation& goal);

// The portal from `from` into its neighbour `to`, seen walking through it, shrunk by the clearance.
struct PortalEnds {
    std::uint32_t left = 0, right = 0;  // vertex ids
};
PortalEnds portalBetween(const NavMeshView& mesh, std::uint32_t from, std::uint32_t to);

// The edge from rightVertex to leftVertex shrunk by the clearance at its ends that are corners
// of the walkable boundary, each end's z taken along the original edge.
struct ShrunkPortal {
    MeshPoint right, left;
};
ShrunkPortal shrunkPortal(const Router& router, std::uint32_t leftVertex, std::uint32_t rightVertex, double clearance);

}  // namespace libfloor::rt::detail
