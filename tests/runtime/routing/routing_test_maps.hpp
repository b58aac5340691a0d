// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Routing maps built with libfloor for the router tests: a building's navigation mesh plus the
// element table the bundle carries (kind, door width, access, escalator direction).

#include <libfloor/bundle/nav_elements.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace libfloor::test {

struct TestRoutingMap {
    Building building;
    NavMesh mesh;  // the router views its arrays: keep this alive and unmoved
    // The element table exactly as the bundle writer makes it.
    rt::RoutingMap map() const {
        rt::RoutingMap result;
        result.mesh = mesh.view();
        result.elements = navElementsOf(building, mesh);
        for (const rt::NavElement& element : result.elements) result.directions.push_back(rt::travelDirectionOf(element));
        for (const Floor& floor : building.floors) result.floorNames.push_back(floor.id);
        return result;
    }
};

inline std::unique_ptr<TestRoutingMap> routingMapOfBuilding(Building building, const WalkableSurfaceOptions& options = {}) {
    auto result = std::make_unique<TestRoutingMap>();
    result->building = std::move(building);
    result->mesh = buildNavMesh(result->building, computeWalkableSurface(result->building, options));
    return result;
}

// A mesh straight from one flat walkable polygon with holes (no erosion), for geometry whose
// shortest path is known exactly.
inline std::unique_ptr<TestRoutingMap> routingMapOfPolygon(std::vector<Vec2> outer, std::vector<std::vector<Vec2>> holes) {
    auto result = std::make_unique<TestRoutingMap>();
    Floor floor;
    floor.id = "G";
    floor.polygons.push_back({"G-area", "", PolygonRole::Add, false, outer});
    result->building.id = "polygon";
    result->building.floors.push_back(floor);
    WalkableSurface surface;
    SurfaceRegion region;
    region.floorId = "G";
    region.elementId = "G-area";
    region.area.outer = std::move(outer);
    for (auto& hole : holes) {
        std::reverse(hole.begin(), hole.end());  // clockwise
        region.area.holes.push_back(std::move(hole));
    }
    surface.regions.push_back(region);
    result->mesh = buildNavMesh(result->building, surface);
    return result;
}

inline std::vector<Vec2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

inline Wall wall(std::string id, Vec2 a, Vec2 b) {
    Wall w;
    w.id = std::move(id);
    w.start = a;
    w.end = b;
    w.thickness = 0.2;
    return w;
}

inline Door door(std::string id, double offset, double width) {
    Door d;
    d.id = std::move(id);
    d.offset = offset;
    d.width = width;
    return d;
}

// 10 m x 6 m, a wall at x = 5 with one door.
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
    middle.doors.push_back(door(id + "-door", 2.5, doorWidth));
    floor.walls.push_back(middle);
    return floor;
}

// Two floors joined by a straight stair and (optionally) an elevator.
inline Building twoStoreys(bool withElevator, double upperDoorWidth = 0.9) {
    Building b;
    b.id = "two-storeys";
    b.floors.push_back(twoRoomFloor("G", 0.0, 0.9));
    b.floors.push_back(twoRoomFloor("U", 3.0, upperDoorWidth));
    b.floors[1].polygons.push_back({"U-stairwell", "", PolygonRole::Remove, false, box(1.0, 2.3, 4.0, 3.7)});
    Stair stair;
    stair.id = "stair";
    stair.lowerFloor = "G";
    stair.upperFloor = "U";
    stair.quads = {{{1.0, 3.0, 0.0}, {2.2, 3.0, 1.5}, 1.2}, {{2.2, 3.0, 1.5}, {2.8, 3.0, 1.5}, 1.2}, {{2.8, 3.0, 1.5}, {4.0, 3.0, 3.0}, 1.2}};
    b.stairs.push_back(stair);
    if (withElevator) {
        Elevator elevator;
        elevator.id = "lift";
        elevator.shaft = box(6.0, 1.0, 7.5, 2.5);
        elevator.floors = {"G", "U"};
        b.elevators.push_back(elevator);
    }
    return b;
}

inline Building loadSampleBuilding(const std::string& name) {
    LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/" + name + "/" + name + ".floorplan.json");
    return loaded.building ? *loaded.building : Building{};
}

}  // namespace libfloor::test
