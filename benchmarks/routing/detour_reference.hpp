// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Recast/Detour (zlib licence, Debian's librecast-dev) as the reference the router is compared
// with: a single-tile nav mesh built from the building's triangles (the 3D building without door
// leaves, as `mapcompiler export --format obj` writes it) and path queries on it. Benchmark
// only: nothing of Recast is ever linked into the runtime.

#include <libfloor/geometry/building_mesh.hpp>

#include <cstddef>
#include <memory>
#include <string>

namespace libfloor::bench {

struct DetourSettings {
    double cellSize = 0.1;       // m, horizontal voxel size
    double cellHeight = 0.1;     // m, vertical voxel size
    double agentRadius = 0.25;   // m, how far the mesh keeps off walls
    double agentHeight = 1.8;    // m; with 2.0 the voxels close the 2.1 m doors
    double agentMaxClimb = 0.4;  // m, a stair step is lower
    double maxSlopeDegrees = 45.0;
    double maxEdgeLength = 12.0; // m along the contours; 0: unbounded
    int maxVerticesPerPolygon = 6;
};

struct DetourBuild {
    bool ok = false;
    std::string error;       // which Recast stage failed
    double seconds = 0.0;    // rasterize .. dtNavMesh::init
    std::size_t bytes = 0;   // the tile's data (dtCreateNavMeshData)
    int polygons = 0;
};

struct DetourPath {
    bool found = false;     // start and end snapped and a path reaches the end polygon
    bool partial = false;   // Detour stopped short of the end polygon
    std::size_t corners = 0;
    double length = 0.0;    // metres along the straight path
};

// A Detour nav mesh plus a query object (not thread-safe, like dtNavMeshQuery).
class DetourReference {
public:
    DetourReference();
    ~DetourReference();
    DetourReference(const DetourReference&) = delete;
    DetourReference& operator=(const DetourReference&) = delete;

    // From the building's triangles in the building frame (z up); Recast's frame is y up.
    DetourBuild build(const BuildingMesh& mesh, const DetourSettings& settings);
    // Snap both points (building frame) onto the mesh, find the corridor and pull the string.
    DetourPath findPath(double fromX, double fromY, double fromZ, double toX, double toY, double toZ);

private:
    struct State;
    std::unique_ptr<State> m_state;
};

}  // namespace libfloor::bench
