// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The building as the radio models see it: floor elevations, floor/ceiling slabs and walls with
// their materials and openings, prepared once for fast obstacle counting along straight lines.
//
// All positions here are absolute: building-frame x/y, and z = floor elevation + floor-local z.
// - A slab lies at each floor's elevation (its walking surface) and covers that floor's area
//   (add polygons minus remove polygons); a roof lies at the top floor's elevation + height.
//   A line crosses a slab when it passes the slab's plane inside the slab's area, so an atrium,
//   a stairwell cut-out or a transmitter outside the building crosses no slab there.
// - A wall is its centre line, lengthened by half its thickness at both ends so that corners
//   close, standing from its floor's elevation up to its height (default: the floor's height).
//   A line crosses it where it passes the centre line within that height range. The crossing
//   counts as the window's material inside a window opening, as "door" inside a door opening
//   (doors are assumed closed), and as the wall's material elsewhere. Handrails are left out.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/wifi/floor_area.hpp>
#include <libfloor/wifi/obstacle_counts.hpp>
#include <libfloor/wifi/segment_grid.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

struct WifiEnvironmentOptions {
    double gridCellSize = 0.0;  // metres; 0 picks one per floor from its wall count
};

struct Box3 {
    Vec3 min;
    Vec3 max;
};

class WifiEnvironment {
public:
    explicit WifiEnvironment(const Building& building, const WifiEnvironmentOptions& options = {});

    std::size_t floorCount() const { return m_floors.size(); }
    const std::string& floorId(std::size_t floor) const { return m_floors[floor].id; }
    std::optional<std::size_t> floorIndex(std::string_view floorId) const;
    double floorElevation(std::size_t floor) const { return m_floors[floor].elevation; }
    double floorHeight(std::size_t floor) const { return m_floors[floor].height; }
    Vec3 toAbsolute(std::size_t floor, Vec3 floorLocal) const {
        return {floorLocal.x, floorLocal.y, floorLocal.z + m_floors[floor].elevation};
    }
    const FloorArea& floorArea(std::size_t floor) const { return m_floors[floor].area; }
    // Floor indices by ascending elevation.
    const std::vector<std::size_t>& floorsByElevation() const { return m_byElevation; }
    // Of every floor polygon and wall; z from the lowest floor to the top of the highest.
    const Box3& bounds() const { return m_bounds; }
    std::size_t wallCount() const { return m_wallCount; }

    // Slabs and (when `walls`) walls crossed by the straight line from → to, using the grids.
    ObstacleCounts countObstacles(Vec3 from, Vec3 to, bool walls = true) const;
    // The same by testing every wall: the reference the grids are checked against.
    ObstacleCounts countObstaclesNaive(Vec3 from, Vec3 to, bool walls = true) const;

    // Whether an absolute point lies inside the building: inside the area of the floor whose
    // storey (elevation to elevation + height) holds its z.
    bool isInside(Vec3 point) const;
    // 0 inside; otherwise roughly how far outside (vertical gap plus horizontal distance), metres.
    double distanceOutside(Vec3 point) const;

    // Problems met while preparing (walls left out, floors without an area), as warnings.
    const std::vector<Diagnostic>& diagnostics() const { return m_diagnostics; }

private:
    struct WallOpening {
        double from = 0.0;  // along the lengthened centre line
        double to = 0.0;
        double bottom = 0.0;  // absolute z
        double top = 0.0;
        std::uint8_t obstacleClass = 0;
    };
    struct WallObstacle {
        Vec2 a;
        Vec2 b;
        double length = 0.0;  // of a→b
        double bottom = 0.0;  // absolute z
        double top = 0.0;
        std::uint8_t obstacleClass = 0;
        std::uint32_t firstOpening = 0;
        std::uint32_t openingCount = 0;
    };
    struct FloorData {
        std::string id;
        double elevation = 0.0;
        double height = 3.0;
        FloorArea area;
        std::vector<WallObstacle> walls;
        std::vector<WallOpening> openings;
        SegmentGrid grid;
        std::uint32_t firstWall = 0;  // of this floor's walls in the building-wide numbering
        double wallBottom = 0.0;
        double wallTop = 0.0;
    };
    struct Slab {
        double z = 0.0;
        std::size_t floor = 0;  // whose area it covers
    };

    int countSlabs(Vec3 from, Vec3 to) const;
    // The obstacle class of the crossing, or -1 when the line does not cross the wall.
    int crossingClass(const FloorData& floor, const WallObstacle& wall, Vec3 from, Vec3 to) const;

    std::vector<FloorData> m_floors;
    std::vector<std::size_t> m_byElevation;
    std::vector<Slab> m_slabs;
    std::size_t m_wallCount = 0;
    Box3 m_bounds;
    std::vector<Diagnostic> m_diagnostics;
};

}  // namespace libfloor
