// SPDX-License-Identifier: Apache-2.0
#pragma once

// Point location and straight moves on the navigation mesh (thesis 3.6.2, MP1 steps 3-5): from
// a cached triangle by a walk over the neighbourhood, from scratch by a per-floor bucket grid
// built once at load. Stacked triangles are at least a headroom apart, so the nearest surface
// height picks the level. All queries are const and thread-safe.

#include <libfloor_rt/nav_mesh.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace libfloor::rt {

struct NavPosition {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;  // absolute height of the ground under the pedestrian
};

struct NavLocation {
    std::uint32_t triangle = 0;
    double barycentric[3] = {0.0, 0.0, 0.0};  // weights of the triangle's v[0], v[1], v[2]
    NavPosition position;                     // z interpolated on the triangle
};

enum class MoveOutcome {
    Reached,      // the target lies on the mesh and the straight line stays on it
    Blocked,      // the line leaves the mesh (a wall, an obstacle, the edge of a floor)
    BadStart,     // the start triangle index is out of range
};

struct MoveResult {
    MoveOutcome outcome = MoveOutcome::BadStart;
    NavLocation location;  // Reached: the target; otherwise the start (particle stays in place)
};

class NavMeshLocator {
public:
    // `cellSize`: edge of the bucket-grid cells, metres.
    explicit NavMeshLocator(NavMeshView mesh, double cellSize = 2.0);

    // From scratch: the triangle under (x, y) whose surface height is nearest to z, within
    // `maxHeightDifference`.
    std::optional<NavLocation> locate(NavPosition position, double maxHeightDifference = 1.0) const;

    // From a cached triangle: breadth-first over neighbours, keeping to triangles within
    // `searchRadius` of the position in 2D (the reachable sub-mesh of MP1 step 4).
    std::optional<NavLocation> locateNear(NavPosition position, std::uint32_t startTriangle, double searchRadius,
                                          double maxHeightDifference = 1.0) const;

    // Straight-line walk from `start` (on `startTriangle`) to (targetX, targetY) across shared
    // edges; fails when the line leaves the mesh. Crosses floors on stairs; z comes from the
    // triangle the target lies in.
    MoveResult moveOnMesh(NavPosition start, std::uint32_t startTriangle, double targetX, double targetY) const;

    // Barycentric coordinates of (x, y) on a triangle and the interpolated height.
    NavLocation locationOn(std::uint32_t triangle, double x, double y) const;
    bool contains(std::uint32_t triangle, double x, double y) const;

    const NavMeshView& mesh() const { return m_mesh; }

private:
    struct FloorGrid {
        double minX = 0.0;
        double minY = 0.0;
        int columns = 0;
        int rows = 0;
        std::vector<std::uint32_t> cellStart;  // columns * rows + 1 offsets into `items`
        std::vector<std::uint32_t> items;      // triangle ids
    };

    double triangleDistance(std::uint32_t triangle, double x, double y) const;

    NavMeshView m_mesh;
    double m_cellSize = 2.0;
    std::vector<FloorGrid> m_grids;  // one per floor
};

}  // namespace libfloor::rt
