// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// "No obstacle in between" for navigation grid edges (thesis (3.17), L5386): the straight segment
// between two vertices must stay inside the walkable ground they stand on. Regions are gathered
// into level groups (one floor's flat regions at one height; one stair's quads and landings);
// a group's outer boundary is all its ring edges minus those two of its regions share. A segment
// is clear when it crosses no boundary edge of the union of its endpoints' groups; where it only
// touches the boundary (an endpoint on it), its midpoint must lie inside one of their regions.

#include "nav_grid_raster.hpp"

#include <cstdint>
#include <vector>

namespace libfloor::detail {

class LevelBoundaries {
public:
    // groups[g] lists region indices into surface.regions.
    LevelBoundaries(const WalkableSurface& surface, const std::vector<std::vector<std::uint32_t>>& groups,
                    double bucketSize);

    bool segmentClear(std::uint32_t groupA, std::uint32_t groupB, Vec2 p, Vec2 q) const;

private:
    struct Edge {
        Vec2 a;
        Vec2 b;
    };
    struct Group {
        std::vector<Edge> edges;
        std::vector<std::uint32_t> regions;
        Bounds2 bounds;
        std::int32_t columns = 0;
        std::int32_t rows = 0;
        std::vector<std::uint32_t> cellStart;  // per bucket, into cellEdges (CSR)
        std::vector<std::uint32_t> cellEdges;
    };

    void edgesNear(const Group& group, Vec2 p, Vec2 q, std::vector<Edge>& out) const;
    bool insideAny(std::uint32_t group, Vec2 point) const;

    const WalkableSurface& m_surface;
    std::vector<Group> m_groups;
    std::vector<Bounds2> m_regionBounds;
    double m_bucketSize;
};

}  // namespace libfloor::detail
