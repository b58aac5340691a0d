// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Small hand-built buildings and polygon helpers for the walkable-surface and mesh tests.

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace libfloor::test {

inline std::vector<Vec2> box(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

inline Wall wall(std::string id, Vec2 a, Vec2 b, double thickness = 0.2) {
    Wall w;
    w.id = std::move(id);
    w.start = a;
    w.end = b;
    w.thickness = thickness;
    return w;
}

inline Door door(std::string id, double offset, double width) {
    Door d;
    d.id = std::move(id);
    d.offset = offset;
    d.width = width;
    return d;
}

// One 10 m x 6 m floor: outer walls, an inner wall at x = 5 with one door of `doorWidth`
// (none when 0) and a closed room (no door) in the corner of the east half.
inline Floor twoRoomFloor(const std::string& id, double elevation, double doorWidth) {
    Floor floor;
    floor.id = id;
    floor.elevation = elevation;
    floor.height = 3.0;
    floor.polygons.push_back({id + "-outline", "", PolygonRole::Add, false, box(0, 0, 10, 6)});
    floor.walls.push_back(wall(id + "-south", {0, 0}, {10, 0}));
    floor.walls.push_back(wall(id + "-east", {10, 0}, {10, 6}));
    floor.walls.push_back(wall(id + "-north", {10, 6}, {0, 6}));
    floor.walls.push_back(wall(id + "-west", {0, 6}, {0, 0}));
    Wall middle = wall(id + "-middle", {5, 0}, {5, 6});
    if (doorWidth > 0) middle.doors.push_back(door(id + "-door", 2.5, doorWidth));
    floor.walls.push_back(middle);
    // The closed room: walls at x = 8 and y = 4 around the north-east corner, no door.
    floor.walls.push_back(wall(id + "-closet-w", {8, 4}, {8, 6}));
    floor.walls.push_back(wall(id + "-closet-s", {8, 4}, {10, 4}));
    return floor;
}

inline Building twoRoomBuilding(double doorWidth) {
    Building b;
    b.id = "two-rooms";
    b.floors.push_back(twoRoomFloor("G", 0.0, doorWidth));
    return b;
}

// Two floors 3 m apart, joined by a straight stair (two sloped quads and a landing) and an
// elevator; the upper floor has the stairwell cut out.
inline Building twoStoreyBuilding() {
    Building b;
    b.id = "two-storeys";
    b.floors.push_back(twoRoomFloor("G", 0.0, 0.9));
    b.floors.push_back(twoRoomFloor("U", 3.0, 0.9));
    b.floors[1].polygons.push_back({"U-stairwell", "", PolygonRole::Remove, false, box(1.0, 2.3, 4.0, 3.7)});
    Stair stair;
    stair.id = "stair";
    stair.lowerFloor = "G";
    stair.upperFloor = "U";
    stair.quads = {{{1.0, 3.0, 0.0}, {2.2, 3.0, 1.5}, 1.2},
                   {{2.2, 3.0, 1.5}, {2.8, 3.0, 1.5}, 1.2},
                   {{2.8, 3.0, 1.5}, {4.0, 3.0, 3.0}, 1.2}};
    b.stairs.push_back(stair);
    Elevator elevator;
    elevator.id = "lift";
    elevator.shaft = box(6.0, 1.0, 7.5, 2.5);
    elevator.floors = {"G", "U"};
    b.elevators.push_back(elevator);
    return b;
}

inline Building loadSample(const std::string& relative) {
    LoadResult result = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/" + relative);
    if (!result.building) return {};
    return *result.building;
}

inline bool insideRing(const std::vector<Vec2>& ring, Vec2 p) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[i], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

inline bool insideRegion(const SurfaceRegion& region, Vec2 p) {
    if (!insideRing(region.area.outer, p)) return false;
    for (const auto& hole : region.area.holes)
        if (insideRing(hole, p)) return false;
    return true;
}

inline double ringArea(const std::vector<Vec2>& ring) {
    double a = 0.0;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) a += cross(ring[j], ring[i]);
    return a / 2.0;
}

inline double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + d * t);
}

}  // namespace libfloor::test
