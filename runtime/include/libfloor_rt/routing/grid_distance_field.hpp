// SPDX-License-Identifier: Apache-2.0
#pragma once

// Navigation on the grid (thesis 3.5.3): Dijkstra from the destination vertex, with no target,
// over the whole grid, with the wall-avoiding weight (3.31) w(e_ij) = dist_xyz(v_i, v_j) / ι_j
// where ι is the stored importance (3.30). Afterwards every vertex knows its weighted distance
// to the destination (the prior (3.32) of the grid transition) and the next vertex on the way
// there, so a route from any vertex is a walk down the field.

#include <libfloor_rt/nav_grid.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace libfloor::rt {

struct GridFieldOptions {
    bool useImportance = true;     // false: plain (3.29) edge lengths, paths hug walls
    bool stepFree = false;         // no stair or escalator vertices
    bool avoidEscalators = false;
    double minImportance = 0.05;   // lower clamp of ι, keeps (3.31) finite (thesis leaves ι → 0 open)
    double maxSnapHeight = 1.0;    // metres between the destination's z and its vertex
};

struct GridDistanceField {
    bool ok = false;
    std::string message;                 // why not, when !ok
    std::uint32_t destination = kNoVertex;
    std::vector<float> distance;         // per vertex, weighted metres; +inf where unreachable
    std::vector<std::uint32_t> next;     // per vertex: the neighbour one step closer; kNoVertex at the destination and where unreachable
};

GridDistanceField computeGridDistanceField(const NavGridView& grid, NavPoint destination, const GridFieldOptions& options = {});

// Vertices from `start` down the field to the destination (start first); empty when the start
// cannot reach it.
std::vector<std::uint32_t> gridRouteFrom(const GridDistanceField& field, std::uint32_t start);

}  // namespace libfloor::rt
