// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Size of the navigation mesh per floor and surface class (compare thesis Tables 6.15/6.16).

#include <libfloor/nav/nav_mesh.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace libfloor {

struct NavMeshStatisticsRow {
    std::string floorId;
    SurfaceClass surfaceClass = SurfaceClass::Floor;
    std::size_t triangles = 0;
    std::size_t vertices = 0;  // distinct vertices used by these triangles (shared ones count in every row)
    double area = 0.0;         // m²
    std::size_t bytes = 0;     // their triangle and vertex records
};

struct NavMeshStatistics {
    std::vector<NavMeshStatisticsRow> rows;  // floors in model order, classes in enum order; empty rows left out
    std::size_t triangles = 0;
    std::size_t vertices = 0;
    std::size_t elevatorStops = 0;
    double area = 0.0;
    std::size_t bytes = 0;  // all records plus the id strings (one byte each plus a terminator)
};

NavMeshStatistics computeNavMeshStatistics(const NavMesh& mesh);

}  // namespace libfloor
