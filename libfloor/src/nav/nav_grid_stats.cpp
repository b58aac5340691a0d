// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_grid_stats.hpp>

namespace libfloor {

std::size_t navGridPayloadSize(const NavGrid& grid) {
    if (grid.header.rowOffset == 0) return sizeof(rt::NavGridHeader);  // an empty grid: the header only
    return grid.header.rowOffset + sizeof(std::uint32_t) * grid.rowStart.size();
}

NavGridStats navGridStats(const NavGrid& grid) {
    NavGridStats stats;
    stats.spacing = grid.header.spacingCm / 100.0;
    stats.verticalSpacing = static_cast<double>(grid.header.verticalSpacing);
    stats.vertices = grid.vertices.size();
    stats.edges = grid.neighbours.size() / 2;
    stats.bytes = navGridPayloadSize(grid);
    for (const std::string& id : grid.floorIds) stats.floors.push_back({.floorId = id});
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v) {
        const rt::NavGridVertex& vertex = grid.vertices[v];
        if ((vertex.flags & rt::kNavExterior) != 0) ++stats.exteriorVertices;
        if (vertex.floorIndex >= stats.floors.size()) continue;
        NavGridFloorStats& floor = stats.floors[vertex.floorIndex];
        ++floor.vertices;
        for (std::uint32_t k = 0; k < vertex.neighbourCount; ++k)
            if (grid.neighbours[vertex.firstNeighbour + k] > v) ++floor.edges;
        const auto c = static_cast<rt::NavSurfaceClass>(vertex.surfaceClass);
        if ((vertex.flags & rt::kNavDoor) != 0) ++floor.doorVertices;
        if (c == rt::NavSurfaceClass::Stair || c == rt::NavSurfaceClass::Landing || c == rt::NavSurfaceClass::Ramp ||
            c == rt::NavSurfaceClass::Escalator)
            ++floor.stairVertices;
        if (c == rt::NavSurfaceClass::Elevator) ++floor.elevatorVertices;
        if (c == rt::NavSurfaceClass::Outdoor) ++floor.outdoorVertices;
        floor.bytes += sizeof(rt::NavGridVertex) + sizeof(std::uint32_t) * vertex.neighbourCount;
    }
    if (stats.vertices > 0) {
        stats.bytesPerVertex = static_cast<double>(stats.bytes) / static_cast<double>(stats.vertices);
        stats.meanNeighbours = static_cast<double>(grid.neighbours.size()) / static_cast<double>(stats.vertices);
    }
    return stats;
}

}  // namespace libfloor
