// SPDX-License-Identifier: GPL-3.0-or-later
// No two parts of the 3D model may have faces in one plane, facing the same way and overlapping:
// viewers without a depth offset z-fight there. The main case is a wall whose top reaches the
// next floor's walking surface, the top of that floor's slab.
#include "coplanar_faces.hpp"
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <algorithm>
#include <iostream>

using namespace libfloor;
using namespace libfloor::test;

namespace {

FloorPolygon addPolygon(std::string id, std::vector<Vec2> points) {
    FloorPolygon polygon;
    polygon.id = std::move(id);
    polygon.points = std::move(points);
    return polygon;
}

Wall wallWithHeight(std::string id, Vec2 start, Vec2 end, std::optional<double> height) {
    Wall wall = makeWall(std::move(id), start, end);
    wall.height = height;
    return wall;
}

// Two floors, 3 m apart; the upper one covers only x in [0, 6] of the lower one's 10 × 10 m.
Building twoFloors() {
    Building building;
    Floor lower;
    lower.id = "L0";
    lower.polygons.push_back(addPolygon("L0-area", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
    lower.walls.push_back(wallWithHeight("covered", {3, 2}, {3, 8}, std::nullopt));
    lower.walls.push_back(wallWithHeight("uncovered", {8, 2}, {8, 8}, std::nullopt));
    lower.walls.push_back(wallWithHeight("partly", {4, 9}, {9, 9}, std::nullopt));
    lower.walls.push_back(wallWithHeight("into-slab", {1, 2}, {1, 8}, 2.9));   // top inside the slab
    lower.walls.push_back(wallWithHeight("through-slab", {2, 2}, {2, 8}, 3.1));  // the author's choice
    lower.walls.push_back(wallWithHeight("low", {5, 2}, {5, 8}, 2.5));
    Wall withDoor = wallWithHeight("with-door", {0.5, 0.5}, {5.5, 0.5}, std::nullopt);
    Door door;
    door.id = "tall-door";
    door.offset = 1.0;
    door.width = 1.0;
    door.height = 3.0;  // reaches the wall's nominal top
    withDoor.doors.push_back(door);
    lower.walls.push_back(withDoor);
    Floor upper;
    upper.id = "L1";
    upper.elevation = 3.0;
    upper.polygons.push_back(addPolygon("L1-area", {{0, 0}, {6, 0}, {6, 10}, {0, 10}}));
    upper.walls.push_back(wallWithHeight("roof-wall", {1, 1}, {1, 9}, std::nullopt));
    building.floors = {lower, upper};
    return building;
}

double topOf(const BuildingMesh& mesh, const std::string& elementId) {
    double top = -1e300;
    for (const MeshPart& part : mesh.parts) {
        if (part.elementId == elementId) {
            for (const Vec3& v : part.vertices) top = std::max(top, v.z);
        }
    }
    return top;
}

std::string listOf(const std::vector<CoplanarOverlap>& overlaps) {
    std::string text;
    for (const CoplanarOverlap& overlap : overlaps) text += describe(overlap) + "\n";
    return text;
}

bool names(const std::vector<CoplanarOverlap>& overlaps, const std::string& first, const std::string& second) {
    return std::any_of(overlaps.begin(), overlaps.end(), [&](const CoplanarOverlap& o) {
        return (o.first == first && o.second == second) || (o.first == second && o.second == first);
    });
}

Building loadSample(const std::string& relative) {
    const LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/" + relative);
    EXPECT_TRUE(loaded.building.has_value()) << relative;
    return loaded.building.value_or(Building{});
}

}  // namespace

TEST(CoplanarFaces, CheckerFindsHandBuiltOverlapAndIgnoresTouching) {
    auto box = [](std::string id, MeshClass meshClass, double x0, double x1, double z0, double z1) {
        MeshPart part;
        part.elementId = std::move(id);
        part.floorId = "f";
        part.meshClass = meshClass;
        const std::array<Vec3, 8> corners{Vec3{x0, 0, z0}, Vec3{x1, 0, z0}, Vec3{x1, 1, z0}, Vec3{x0, 1, z0},
                                          Vec3{x0, 0, z1}, Vec3{x1, 0, z1}, Vec3{x1, 1, z1}, Vec3{x0, 1, z1}};
        part.vertices.assign(corners.begin(), corners.end());
        part.triangles = {{0, 3, 2}, {0, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
        return part;
    };
    BuildingMesh mesh;
    mesh.parts.push_back(box("slab", MeshClass::Slab, 0, 4, -0.2, 0));
    mesh.parts.push_back(box("standing", MeshClass::Wall, 1, 2, 0, 3));    // bottom on the slab's top: touching
    mesh.parts.push_back(box("flush", MeshClass::Wall, 3, 4, -3, 0));      // top in the slab's top plane
    mesh.parts.push_back(box("beside", MeshClass::Wall, 4, 6, -3, 0));     // same planes, only shares edges
    mesh.parts.push_back(box("under", MeshClass::Wall, 0, 1, -3, -0.2));   // top against the slab's bottom: touching
    const auto overlaps = findCoplanarOverlaps(mesh, true);
    ASSERT_EQ(overlaps.size(), 1u) << listOf(overlaps);
    EXPECT_EQ(overlaps[0].first, "slab slab (floor f)");
    EXPECT_EQ(overlaps[0].second, "wall flush (floor f)");
    EXPECT_DOUBLE_EQ(overlaps[0].offset, 0.0);
    EXPECT_NEAR(overlaps[0].area, 0.5, 1e-12);  // the largest single pair of triangles
    // With vertical faces too: "flush" lies inside the slab's edge, so its sides at y = 0, y = 1
    // and x = 4 are in the planes of the slab's sides.
    EXPECT_EQ(findCoplanarOverlaps(mesh, false).size(), 3u) << listOf(findCoplanarOverlaps(mesh, false));
}

TEST(CoplanarFaces, TwoFloorsWallsStopUnderTheSlabAbove) {
    const Building building = twoFloors();
    const BuildingMesh mesh = buildBuildingMesh(building);
    EXPECT_EQ(listOf(findCoplanarOverlaps(mesh, false)), "");
    EXPECT_DOUBLE_EQ(topOf(mesh, "covered"), 2.8);
    EXPECT_DOUBLE_EQ(topOf(mesh, "partly"), 2.8);       // partly covered: the whole wall stops
    EXPECT_DOUBLE_EQ(topOf(mesh, "uncovered"), 3.0);    // beyond the upper floor: keeps its height
    EXPECT_DOUBLE_EQ(topOf(mesh, "into-slab"), 2.8);    // explicit, but its top was inside the slab
    EXPECT_DOUBLE_EQ(topOf(mesh, "through-slab"), 3.1); // explicit and above the slab: never changed
    EXPECT_DOUBLE_EQ(topOf(mesh, "low"), 2.5);
    EXPECT_DOUBLE_EQ(topOf(mesh, "with-door"), 2.8);
    EXPECT_DOUBLE_EQ(topOf(mesh, "tall-door"), 2.8);    // the leaf follows the lowered wall
    EXPECT_DOUBLE_EQ(topOf(mesh, "roof-wall"), 6.0);    // nothing above
    for (const MeshPart& part : mesh.parts) {
        EXPECT_EQ(closednessProblemWithTJunctions(part), "") << part.elementId;
        EXPECT_GT(signedVolume(part), 0.0) << part.elementId;
    }
    // The model itself is untouched: Wi-Fi models and navigation read these heights.
    EXPECT_FALSE(building.floors[0].walls[0].height.has_value());
    EXPECT_EQ(building.floors[0].walls[3].height, 2.9);
}

TEST(CoplanarFaces, WallOfAnUpperFloorGivesWayToALowerFloorsWall) {
    Building building;
    Floor hall;
    hall.id = "hall";
    hall.height = 4.5;
    hall.polygons.push_back(addPolygon("hall-area", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
    hall.walls.push_back(wallWithHeight("hall-east", {10, -1}, {10, 11}, std::nullopt));
    Floor wing;
    wing.id = "wing";
    wing.elevation = 1.5;
    wing.height = 3.0;
    wing.polygons.push_back(addPolygon("wing-area", {{10, 0}, {20, 0}, {20, 10}, {10, 10}}));
    wing.walls.push_back(wallWithHeight("wing-south", {10, 0}, {20, 0}, std::nullopt));  // runs into hall-east
    wing.walls.push_back(wallWithHeight("wing-copy", {10, 2}, {10, 8}, std::nullopt));  // inside hall-east
    building.floors = {hall, wing};
    const BuildingMesh mesh = buildBuildingMesh(building);
    EXPECT_EQ(listOf(findCoplanarOverlaps(mesh, false)), "");
    double start = 1e300;
    for (const MeshPart& part : mesh.parts) {
        EXPECT_NE(part.elementId, "wing-copy");
        if (part.elementId == "wing-south") {
            for (const Vec3& v : part.vertices) start = std::min(start, v.x);
            EXPECT_EQ(closednessProblemWithTJunctions(part), "");
            EXPECT_GT(signedVolume(part), 0.0);
        }
    }
    EXPECT_NEAR(start, 10.1, 1e-9);  // hall-east's face
    ASSERT_EQ(mesh.diagnostics.size(), 1u);
    EXPECT_EQ(mesh.diagnostics[0].code, "wall-covered");
    EXPECT_EQ(mesh.diagnostics[0].elementId, "wing-copy");
    EXPECT_EQ(mesh.diagnostics[0].pointer, "/floors/1/walls/1");
}

TEST(CoplanarFaces, PlainRuleZFightsAndTheCheckerSaysWhere) {
    GeometryOptions plain;
    plain.clearOfSlabTops = false;
    const auto overlaps = findCoplanarOverlaps(buildBuildingMesh(twoFloors(), plain), true);
    EXPECT_TRUE(names(overlaps, "wall covered (floor L0)", "slab L1 (floor L1)")) << listOf(overlaps);
    EXPECT_TRUE(names(overlaps, "wall partly (floor L0)", "slab L1 (floor L1)")) << listOf(overlaps);
    EXPECT_TRUE(names(overlaps, "wall with-door (floor L0)", "slab L1 (floor L1)")) << listOf(overlaps);
    EXPECT_TRUE(names(overlaps, "door tall-door (floor L0)", "slab L1 (floor L1)")) << listOf(overlaps);
    EXPECT_FALSE(names(overlaps, "wall uncovered (floor L0)", "slab L1 (floor L1)")) << listOf(overlaps);
    EXPECT_EQ(overlaps.size(), 4u) << listOf(overlaps);
}

TEST(CoplanarFaces, MuseumHasNoCoplanarOverlaps) {
    const Building building = loadSample("samples/museum/museum.floorplan.json");
    const BuildingMesh mesh = buildBuildingMesh(building);
    const auto after = findCoplanarOverlaps(mesh, false);
    EXPECT_EQ(listOf(after), "");
    // The east wing's walls (L1, from 1.2 m) ran into the main hall's (L0) and shared their tops
    // and outer faces; they now start where L0's walls end.
    double wingStart = 1e300;
    for (const MeshPart& part : mesh.parts) {
        if (part.elementId == "L1-wall-1") {
            for (const Vec3& v : part.vertices) wingStart = std::min(wingStart, v.x);
        }
    }
    EXPECT_NEAR(wingStart, 24.15, 1e-9);
    // The walls named in the report that found the problem reach 4.5 m, L2's walking surface.
    GeometryOptions plain;
    plain.clearOfSlabTops = false;
    const auto before = findCoplanarOverlaps(buildBuildingMesh(building, plain), true);
    std::cout << "museum, plain rule:\n" << listOf(before);
    EXPECT_TRUE(names(before, "stair stair-1 (floor L0)", "slab L1 (floor L1)")) << listOf(before);  // last tread on L1
    EXPECT_TRUE(names(before, "stair stair-2 (floor L1)", "slab L2 (floor L2)")) << listOf(before);  // top landing
    for (const char* wall : {"L0-wall-2", "L1-wall-4", "L1-wall-3"}) {
        EXPECT_TRUE(std::any_of(before.begin(), before.end(), [&](const CoplanarOverlap& o) {
            return (o.first.find(std::string(" ") + wall + " ") != std::string::npos && o.second == "slab L2 (floor L2)") ||
                   (o.second.find(std::string(" ") + wall + " ") != std::string::npos && o.first == "slab L2 (floor L2)");
        })) << wall << "\n" << listOf(before);
    }
}

TEST(CoplanarFaces, OfficeHasNoCoplanarOverlaps) {
    const Building building = loadSample("samples/office/office.floorplan.json");
    EXPECT_EQ(listOf(findCoplanarOverlaps(buildBuildingMesh(building), false)), "");
    GeometryOptions plain;
    plain.clearOfSlabTops = false;
    const auto before = findCoplanarOverlaps(buildBuildingMesh(building, plain), true);
    EXPECT_FALSE(before.empty());
    for (const CoplanarOverlap& overlap : before) {
        EXPECT_EQ(overlap.second, "slab F1 (floor F1)") << describe(overlap);  // F0's walls under F1
    }
}

TEST(CoplanarFaces, GeneratedBuildingHasNoCoplanarOverlaps) {
    GeneratorOptions options;
    options.floors = 3;
    options.width = 60.0;
    options.depth = 40.0;
    options.accessPoints = 4;
    options.seed = 7;
    const BuildingMesh mesh = buildBuildingMesh(generateBuilding(options));
    EXPECT_EQ(listOf(findCoplanarOverlaps(mesh, false)), "");
}
