// SPDX-License-Identifier: GPL-3.0-or-later
// The building geometry stage: every floor's joined wall footprints, computed once and taken by
// the 3D model (and the walkable surface, tests/libfloor/nav) as they would compute them.
#include <libfloor/geometry/building_geometry.hpp>
#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

namespace libfloor {
namespace {

Wall wall(std::string id, Vec2 a, Vec2 b) {
    Wall w;
    w.id = std::move(id);
    w.start = a;
    w.end = b;
    return w;
}

// Two floors of one square room; floor F1 also has a wall shorter than 1 mm (its index 4).
Building twoFloors() {
    Building building;
    building.id = "b";
    for (const char* id : {"G", "F1"}) {
        Floor floor;
        floor.id = id;
        floor.elevation = 3.0 * static_cast<double>(building.floors.size());
        floor.walls = {wall(floor.id + "-s", {0, 0}, {6, 0}), wall(floor.id + "-e", {6, 0}, {6, 4}),
                       wall(floor.id + "-n", {6, 4}, {0, 4}), wall(floor.id + "-w", {0, 4}, {0, 0})};
        building.floors.push_back(std::move(floor));
    }
    building.floors[1].walls.push_back(wall("F1-dot", {3, 2}, {3, 2.0004}));
    return building;
}

void expectSameFootprints(const FloorFootprints& a, const FloorFootprints& b) {
    EXPECT_EQ(a.floorId, b.floorId);
    ASSERT_EQ(a.walls.size(), b.walls.size()) << a.floorId;
    for (std::size_t i = 0; i < a.walls.size(); ++i) {
        EXPECT_EQ(a.walls[i].wallId, b.walls[i].wallId);
        EXPECT_EQ(a.walls[i].wallIndex, b.walls[i].wallIndex);
        EXPECT_EQ(a.walls[i].outline, b.walls[i].outline) << a.walls[i].wallId;
        EXPECT_EQ(a.walls[i].baseZ, b.walls[i].baseZ);
        EXPECT_EQ(a.walls[i].topZ, b.walls[i].topZ);
    }
    EXPECT_EQ(a.diagnostics, b.diagnostics);
}

TEST(BuildingGeometry, HoldsEveryFloorsFootprintsWithTheFloorsPointer) {
    const Building building = twoFloors();
    const BuildingGeometry geometry = computeBuildingGeometry(building);
    ASSERT_EQ(geometry.floors.size(), 2u);
    expectSameFootprints(geometry.floors[0], computeWallFootprints(building.floors[0], "/floors/0"));
    expectSameFootprints(geometry.floors[1], computeWallFootprints(building.floors[1], "/floors/1"));
    EXPECT_EQ(geometry.floors[0].walls.size(), 4u);
    EXPECT_TRUE(geometry.floors[0].diagnostics.empty());
    ASSERT_EQ(geometry.floors[1].diagnostics.size(), 1u);
    EXPECT_EQ(geometry.floors[1].diagnostics[0].code, "wall-zero-length");
    EXPECT_EQ(geometry.floors[1].diagnostics[0].pointer, "/floors/1/walls/4");
}

TEST(BuildingGeometry, MeshFromItIsTheMeshThatComputesIt) {
    const LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/museum/museum.floorplan.json");
    ASSERT_TRUE(loaded.building.has_value());
    const Building& museum = *loaded.building;
    const BuildingMesh given = buildBuildingMesh(museum, computeBuildingGeometry(museum));
    const BuildingMesh own = buildBuildingMesh(museum);
    ASSERT_EQ(given.parts.size(), own.parts.size());
    // Not a comparison of nothing: the museum's walls are there (61 parts in all).
    EXPECT_GT(std::count_if(given.parts.begin(), given.parts.end(), [](const MeshPart& p) { return p.meshClass == MeshClass::Wall; }), 20);
    for (std::size_t i = 0; i < given.parts.size(); ++i) {
        EXPECT_EQ(given.parts[i].elementId, own.parts[i].elementId);
        EXPECT_EQ(given.parts[i].meshClass, own.parts[i].meshClass);
        EXPECT_EQ(given.parts[i].vertices, own.parts[i].vertices) << given.parts[i].elementId;
        EXPECT_EQ(given.parts[i].triangles, own.parts[i].triangles) << given.parts[i].elementId;
    }
    EXPECT_EQ(given.diagnostics, own.diagnostics);
}

std::string refusal(const Building& building, const BuildingGeometry& geometry) {
    try {
        buildBuildingMesh(building, geometry);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "not refused";
}

TEST(BuildingGeometry, OfAnotherBuildingIsRefusedNamingTheFloor) {
    const Building building = twoFloors();
    const BuildingGeometry geometry = computeBuildingGeometry(building);
    Building renamed = building;
    renamed.floors[1].id = "F2";
    EXPECT_EQ(refusal(renamed, geometry), "building geometry of floor 'F1' given for floor 'F2' (/floors/1)");
    Building smaller = building;
    smaller.floors.pop_back();
    EXPECT_EQ(refusal(smaller, geometry), "building geometry of 2 floors given for building 'b' of 1 floors");
}

TEST(BuildingGeometry, ReportsPerFloorAndStopsWhenAsked) {
    const Building building = twoFloors();
    std::vector<double> fractions;
    std::stop_source stop;
    computeBuildingGeometry(building, WorkProgress([&](double f) { fractions.push_back(f); }, stop.get_token()));
    EXPECT_EQ(fractions, (std::vector<double>{0.5, 1.0}));
    fractions.clear();
    stop.request_stop();
    EXPECT_THROW(computeBuildingGeometry(building, WorkProgress([&](double f) { fractions.push_back(f); }, stop.get_token())),
                 WorkCancelled);
    EXPECT_EQ(fractions, (std::vector<double>{0.5}));  // the first floor's report, then the stop
}

}  // namespace
}  // namespace libfloor
