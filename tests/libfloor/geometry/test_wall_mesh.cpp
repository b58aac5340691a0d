// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::test;

namespace {

GeometryOptions wallsOnly() {
    GeometryOptions options;
    options.doorLeaves = false;
    options.windowGlazing = false;
    return options;
}

Building buildingWith(Floor floor) {
    Building building;
    building.id = "b";
    building.floors.push_back(std::move(floor));
    return building;
}

Wall wallWithDoorAndWindow() {
    Wall wall = makeWall("w", {0, 0}, {6, 0});
    Door door;
    door.id = "d";
    door.offset = 1.0;
    door.width = 0.9;
    door.height = 2.1;
    Window window;
    window.id = "win";
    window.offset = 3.5;
    window.width = 1.2;
    window.sill = 0.9;
    window.height = 1.2;
    wall.doors.push_back(door);
    wall.windows.push_back(window);
    return wall;
}

// Triangles whose normal points along `direction` (unit axis vector).
int trianglesFacing(const MeshPart& part, Vec3 direction) {
    int count = 0;
    for (const auto& t : part.triangles) {
        const Vec3 n = cross(part.vertices[t[1]] - part.vertices[t[0]], part.vertices[t[2]] - part.vertices[t[0]]);
        if (dot(n, direction) > 0.999 * length(n)) ++count;
    }
    return count;
}

}  // namespace

TEST(WallMesh, DoorAndWindowGiveThesis48Triangles) {
    const BuildingMesh mesh = buildBuildingMesh(buildingWith(makeFloor({wallWithDoorAndWindow()})), wallsOnly());
    ASSERT_EQ(mesh.parts.size(), 1u);
    const MeshPart& wall = mesh.parts[0];
    EXPECT_EQ(wall.meshClass, MeshClass::Wall);
    EXPECT_EQ(wall.triangles.size(), 48u);
    EXPECT_EQ(trianglesFacing(wall, {0, -1, 0}), 12);  // front face (right of start → end)
    EXPECT_EQ(trianglesFacing(wall, {0, 1, 0}), 12);   // back face
    EXPECT_FALSE(hasNaN(wall));
    EXPECT_EQ(closednessProblemWithTJunctions(wall), "");
    // Volume: the box minus the door and the window openings.
    const double expected = 6 * 0.2 * 3.0 - 0.9 * 0.2 * 2.1 - 1.2 * 0.2 * 1.2;
    EXPECT_NEAR(signedVolume(wall), expected, 1e-9);
    EXPECT_TRUE(mesh.diagnostics.empty());
}

TEST(WallMesh, LeavesAndGlazingAreSeparateParts) {
    const BuildingMesh mesh = buildBuildingMesh(buildingWith(makeFloor({wallWithDoorAndWindow()})));
    ASSERT_EQ(mesh.parts.size(), 3u);
    EXPECT_EQ(mesh.parts[1].meshClass, MeshClass::Door);
    EXPECT_EQ(mesh.parts[1].elementId, "d");
    EXPECT_EQ(mesh.parts[2].meshClass, MeshClass::Window);
    EXPECT_EQ(mesh.parts[2].elementId, "win");
    for (const MeshPart& part : mesh.parts) {
        EXPECT_GT(signedVolume(part), 0.0);
        if (part.meshClass != MeshClass::Wall) {
            EXPECT_EQ(part.triangles.size(), 12u);
            EXPECT_EQ(closednessProblem(part), "");
        }
    }
    EXPECT_NEAR(signedVolume(mesh.parts[2]), 1.2 * 1.2 * 0.01, 1e-12);
}

TEST(WallMesh, PlainWallIsAClosedPrismAtTheFloorsElevation) {
    Floor floor = makeFloor({makeWall("w", {0, 0}, {4, 0})});
    floor.elevation = 3.5;
    floor.walls[0].height = 2.5;
    const BuildingMesh mesh = buildBuildingMesh(buildingWith(floor), wallsOnly());
    ASSERT_EQ(mesh.parts.size(), 1u);
    EXPECT_EQ(mesh.parts[0].triangles.size(), 12u);
    EXPECT_EQ(closednessProblem(mesh.parts[0]), "");
    EXPECT_NEAR(signedVolume(mesh.parts[0]), 4 * 0.2 * 2.5, 1e-9);
    for (const Vec3& v : mesh.parts[0].vertices) {
        EXPECT_TRUE(v.z == 3.5 || v.z == 6.0);
    }
}

TEST(WallMesh, MiteredWallsWithOpeningsAreClosed) {
    Wall a = wallWithDoorAndWindow();
    Wall b = makeWall("b", {6, 0}, {8, 4}, 0.3);
    Window window;
    window.id = "bw";
    window.offset = 0.2;  // starts inside the mitered end
    window.width = 1.0;
    b.windows.push_back(window);
    Wall c = makeWall("c", {8, 4}, {0, 0}, 0.25);
    const BuildingMesh mesh = buildBuildingMesh(buildingWith(makeFloor({a, b, c})), wallsOnly());
    ASSERT_EQ(mesh.parts.size(), 3u);
    for (const MeshPart& part : mesh.parts) {
        EXPECT_FALSE(hasNaN(part)) << part.elementId;
        EXPECT_EQ(closednessProblemWithTJunctions(part), "") << part.elementId;
        EXPECT_GT(signedVolume(part), 0.0) << part.elementId;
    }
    EXPECT_EQ(closednessProblem(mesh.parts[2]), "");
}

TEST(WallMesh, GlassWallsAndBadOpenings) {
    Wall wall = makeWall("g", {0, 0}, {3, 0});
    wall.material = WallMaterial::Glass;
    Door outside;
    outside.id = "far";
    outside.offset = 5.0;
    Door overlapping;
    overlapping.id = "twin";
    overlapping.offset = 0.5;
    Door first;
    first.id = "first";
    first.offset = 0.2;
    wall.doors = {first, overlapping, outside};
    const BuildingMesh mesh = buildBuildingMesh(buildingWith(makeFloor({wall})), wallsOnly());
    ASSERT_EQ(mesh.parts.size(), 1u);
    EXPECT_EQ(mesh.parts[0].meshClass, MeshClass::Glass);
    ASSERT_EQ(mesh.diagnostics.size(), 2u);
    EXPECT_EQ(mesh.diagnostics[0].code, "opening-outside-wall");
    EXPECT_EQ(mesh.diagnostics[0].elementId, "far");
    EXPECT_EQ(mesh.diagnostics[0].pointer, "/floors/0/walls/0/doors/2");
    EXPECT_EQ(mesh.diagnostics[1].code, "opening-overlap");
    EXPECT_EQ(mesh.diagnostics[1].elementId, "twin");
    EXPECT_EQ(closednessProblemWithTJunctions(mesh.parts[0]), "");
}

TEST(WallMesh, FullHeightDoorSplitsTheSolid) {
    Wall wall = makeWall("w", {0, 0}, {3, 0});
    Door door;
    door.id = "d";
    door.offset = 1.0;
    door.width = 1.0;
    door.height = 3.5;  // taller than the floor
    wall.doors.push_back(door);
    const BuildingMesh mesh = buildBuildingMesh(buildingWith(makeFloor({wall})), wallsOnly());
    EXPECT_EQ(closednessProblemWithTJunctions(mesh.parts[0]), "");
    EXPECT_NEAR(signedVolume(mesh.parts[0]), 2 * 0.2 * 3.0, 1e-9);
}

TEST(WallMesh, ByteIdenticalOnRepeat) {
    const Building building = buildingWith(makeFloor({wallWithDoorAndWindow(), makeWall("b", {6, 0}, {6, 4})}));
    const BuildingMesh one = buildBuildingMesh(building);
    const BuildingMesh two = buildBuildingMesh(building);
    ASSERT_EQ(one.parts.size(), two.parts.size());
    for (std::size_t i = 0; i < one.parts.size(); ++i) {
        EXPECT_EQ(one.parts[i].vertices, two.parts[i].vertices);
        EXPECT_EQ(one.parts[i].triangles, two.parts[i].triangles);
    }
}
