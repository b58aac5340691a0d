// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Size figures of a navigation grid, per floor and in total (for `mapcompiler info`, the
// benchmark, and the comparison with the thesis's Tables 6.15/6.16).

#include <libfloor/nav/nav_grid.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace libfloor {

struct NavGridFloorStats {
    std::string floorId;
    std::size_t vertices = 0;          // with floorIndex = this floor (stairs and shafts: their lower floor)
    std::size_t edges = 0;             // undirected, counted at the endpoint with the smaller index
    std::size_t doorVertices = 0;      // kNavDoor set
    std::size_t stairVertices = 0;     // stair, landing, ramp and escalator classes
    std::size_t elevatorVertices = 0;  // cabins and shaft levels
    std::size_t outdoorVertices = 0;
    std::size_t bytes = 0;             // its vertex records and neighbour entries
};

struct NavGridStats {
    double spacing = 0.0;          // gs, metres
    double verticalSpacing = 0.0;  // gsz, metres
    std::size_t vertices = 0;
    std::size_t edges = 0;
    std::size_t exteriorVertices = 0;
    std::size_t bytes = 0;          // the whole payload: header, vertices, neighbours, row index, padding
    double bytesPerVertex = 0.0;
    double meanNeighbours = 0.0;
    std::vector<NavGridFloorStats> floors;  // in building order
};

NavGridStats navGridStats(const NavGrid& grid);

// Bytes of the grid laid out as libfloor_rt/nav_grid.hpp describes (the bundle's NGRD payload,
// libfloor/bundle/nav_grid_chunk.hpp), from the offsets in its header, without writing them.
std::size_t navGridPayloadSize(const NavGrid& grid);

}  // namespace libfloor
