// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/walkable_surface.hpp>

#include "nav_test_buildings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace libfloor {
namespace {

using test::insideRegion;

bool hasDiagnostic(const WalkableSurface& surface, const std::string& code, const std::string& element) {
    return std::any_of(surface.diagnostics.begin(), surface.diagnostics.end(),
                       [&](const Diagnostic& d) { return d.code == code && d.elementId == element; });
}

std::vector<const SurfaceRegion*> regionsOf(const WalkableSurface& surface, SurfaceClass surfaceClass,
                                            const std::string& floorId = "") {
    std::vector<const SurfaceRegion*> result;
    for (const SurfaceRegion& r : surface.regions)
        if (r.surfaceClass == surfaceClass && (floorId.empty() || r.floorId == floorId)) result.push_back(&r);
    return result;
}

TEST(WalkableSurface, DoorOfEightyCentimetresStaysOpen) {
    const WalkableSurface surface = computeWalkableSurface(test::twoRoomBuilding(0.8));
    const auto doors = regionsOf(surface, SurfaceClass::Door);
    ASSERT_EQ(doors.size(), 1u);
    EXPECT_EQ(doors[0]->elementId, "G-door");
    EXPECT_FALSE(hasDiagnostic(surface, "door-too-narrow", "G-door"));
    EXPECT_FALSE(hasDiagnostic(surface, "door-blocked", "G-door"));
    // The opening spans the wall at x = 5 (thickness 0.2) plus the clearance on both sides.
    EXPECT_TRUE(insideRegion(*doors[0], {5.0, 2.9}));
    EXPECT_TRUE(insideRegion(*doors[0], {4.7, 2.9}));
    EXPECT_TRUE(insideRegion(*doors[0], {5.3, 2.9}));
    EXPECT_FALSE(insideRegion(*doors[0], {5.0, 2.4}));
}

TEST(WalkableSurface, DoorOfSixtyCentimetresClosesWithDiagnostic) {
    const WalkableSurface surface = computeWalkableSurface(test::twoRoomBuilding(0.6));
    EXPECT_TRUE(regionsOf(surface, SurfaceClass::Door).empty());
    EXPECT_TRUE(hasDiagnostic(surface, "door-too-narrow", "G-door"));
}

TEST(WalkableSurface, ErodesByTheClearanceAwayFromWalls) {
    const Building building = test::twoRoomBuilding(0.9);
    WalkableSurfaceOptions options;
    options.clearance = 0.3;
    const WalkableSurface surface = computeWalkableSurface(building, options);
    const auto floors = regionsOf(surface, SurfaceClass::Floor);
    ASSERT_FALSE(floors.empty());
    int tested = 0;
    for (double x = 0.05; x < 10; x += 0.1)
        for (double y = 0.05; y < 6; y += 0.1)
            for (const SurfaceRegion* region : floors)
                if (insideRegion(*region, {x, y})) {
                    ++tested;
                    for (const Wall& w : building.floors[0].walls)
                        EXPECT_GE(test::segmentDistance({x, y}, w.start, w.end), w.thickness / 2 + options.clearance - 1e-6)
                            << "at " << x << "," << y << " near " << w.id;
                }
    EXPECT_GT(tested, 2000);
    // Both halves and the closet keep some floor: (2.5, 3) west, (6.5, 3) east, (9, 5) closet.
    auto covered = [&](Vec2 p) {
        return std::any_of(floors.begin(), floors.end(), [&](const SurfaceRegion* r) { return insideRegion(*r, p); });
    };
    EXPECT_TRUE(covered({2.5, 3.0}));
    EXPECT_TRUE(covered({6.5, 3.0}));
    EXPECT_TRUE(covered({9.0, 5.0}));
    EXPECT_FALSE(covered({5.0, 3.0}));
}

TEST(WalkableSurface, RegionsOfOneFloorDoNotOverlap) {
    const Building building = test::twoStoreyBuilding();
    const WalkableSurface surface = computeWalkableSurface(building);
    for (const Floor& floor : building.floors)
        for (double x = 0.013; x < 10; x += 0.05)
            for (double y = 0.017; y < 6; y += 0.05) {
                int count = 0;
                for (const SurfaceRegion& r : surface.regions)
                    if (r.floorId == floor.id && insideRegion(r, {x, y})) ++count;
                ASSERT_LE(count, 1) << floor.id << " at " << x << "," << y;
            }
}

TEST(WalkableSurface, StairsLandingsElevatorsAndJoints) {
    const Building building = test::twoStoreyBuilding();
    const WalkableSurface surface = computeWalkableSurface(building);
    const auto stairs = regionsOf(surface, SurfaceClass::Stair, "G");
    const auto landings = regionsOf(surface, SurfaceClass::Landing, "G");
    ASSERT_EQ(stairs.size(), 2u);
    ASSERT_EQ(landings.size(), 1u);
    EXPECT_DOUBLE_EQ(landings[0]->z, 1.5);
    ASSERT_TRUE(stairs[0]->slope.has_value());
    EXPECT_NEAR(surfaceHeightAt(*stairs[0], {1.6, 3.0}), 0.75, 1e-9);
    EXPECT_NEAR(surfaceHeightAt(*stairs[1], {4.0, 3.3}), 3.0, 1e-9);
    // Nothing of the ground floor is left under the stair.
    for (const SurfaceRegion* r : regionsOf(surface, SurfaceClass::Floor, "G")) EXPECT_FALSE(insideRegion(*r, {3.5, 3.0}));
    // One elevator region per floor served.
    EXPECT_EQ(regionsOf(surface, SurfaceClass::Elevator, "G").size(), 1u);
    EXPECT_EQ(regionsOf(surface, SurfaceClass::Elevator, "U").size(), 1u);
    ASSERT_EQ(surface.joints.size(), 2u);
    EXPECT_EQ(surface.joints[0].floorId, "G");
    EXPECT_EQ(surface.joints[1].floorId, "U");
    EXPECT_TRUE(surface.joints[0].connected);
    EXPECT_TRUE(surface.joints[1].connected);
    EXPECT_DOUBLE_EQ(surface.joints[1].z, 3.0);
    EXPECT_FALSE(hasDiagnostic(surface, "stair-end-unconnected", "stair"));
}

TEST(WalkableSurface, CabinWithoutWallsMeetsTheFloorsItServesAndBlocksTheOthers) {
    // The lift (shaft 6..7.5 x 1..2.5, no walls) stops at G and U but passes M between them.
    Building building = test::twoStoreyBuilding();
    building.stairs.clear();
    building.floors.insert(building.floors.begin() + 1, test::twoRoomFloor("M", 1.5, 0.9));
    const WalkableSurface surface = computeWalkableSurface(building);
    auto covered = [&](const std::string& floorId, SurfaceClass surfaceClass, Vec2 p) {
        for (const SurfaceRegion* r : regionsOf(surface, surfaceClass, floorId))
            if (insideRegion(*r, p)) return true;
        return false;
    };
    for (const std::string floorId : {"G", "U"}) {
        // Not eroded by the shaft: the floor reaches its edge, the cabin fills it.
        EXPECT_TRUE(covered(floorId, SurfaceClass::Floor, {5.98, 1.75})) << floorId;
        EXPECT_TRUE(covered(floorId, SurfaceClass::Floor, {6.75, 2.52})) << floorId;
        EXPECT_TRUE(covered(floorId, SurfaceClass::Elevator, {6.02, 1.75})) << floorId;
        EXPECT_FALSE(covered(floorId, SurfaceClass::Floor, {6.75, 1.75})) << floorId;
    }
    // M keeps the clearance away from the shaft and has no cabin.
    EXPECT_TRUE(regionsOf(surface, SurfaceClass::Elevator, "M").empty());
    EXPECT_FALSE(covered("M", SurfaceClass::Floor, {5.85, 1.75}));
    EXPECT_FALSE(covered("M", SurfaceClass::Floor, {6.75, 1.75}));
    EXPECT_TRUE(covered("M", SurfaceClass::Floor, {5.7, 1.75}));
}

TEST(WalkableSurface, StairwellEdgeOffByRoundingStillMeetsTheStairEnd) {
    // The stair ends at x = 4; the stairwell, computed elsewhere, ends one double further out.
    // Without snapping, the sliver between them would be eroded to the clearance and the stair
    // would reach no floor.
    Building building = test::twoStoreyBuilding();
    building.floors[1].polygons.back().points = test::box(1.0, 2.3, std::nextafter(4.0, 5.0), 3.7);
    const WalkableSurface surface = computeWalkableSurface(building);
    ASSERT_EQ(surface.joints.size(), 2u);
    for (const SurfaceJoint& joint : surface.joints) EXPECT_TRUE(joint.connected) << joint.floorId;
    EXPECT_FALSE(hasDiagnostic(surface, "stair-end-unconnected", "stair"));
}

TEST(WalkableSurface, StairEndingInAWallIsReported) {
    Building building = test::twoStoreyBuilding();
    // Move the stair's top into the middle wall (x = 5) of the upper floor.
    building.stairs[0].quads[2].end = {5.0, 3.0, 3.0};
    building.floors[1].polygons[1].points = test::box(1.0, 2.3, 5.0, 3.7);
    building.floors[1].walls[4].doors[0].offset = 0.5;  // the door is elsewhere: the stair ends in the wall
    const WalkableSurface surface = computeWalkableSurface(building);
    EXPECT_TRUE(hasDiagnostic(surface, "stair-end-unconnected", "stair"));
}

TEST(WalkableSurface, StairToUnknownFloorIsAnErrorNotACrash) {
    Building building = test::twoStoreyBuilding();
    building.stairs[0].upperFloor = "nowhere";
    const WalkableSurface surface = computeWalkableSurface(building);
    EXPECT_TRUE(hasDiagnostic(surface, "stair-unknown-floor", "stair"));
    EXPECT_TRUE(regionsOf(surface, SurfaceClass::Stair).empty());
}

TEST(WalkableSurface, DegeneratePolygonIsSkippedWithDiagnostic) {
    Building building = test::twoRoomBuilding(0.9);
    building.floors[0].polygons.push_back({"bow-tie", "", PolygonRole::Add, false, {{20, 0}, {22, 2}, {22, 0}, {20, 2}}});
    const WalkableSurface surface = computeWalkableSurface(building);
    EXPECT_TRUE(hasDiagnostic(surface, "polygon-degenerate", "bow-tie"));
    EXPECT_FALSE(regionsOf(surface, SurfaceClass::Floor).empty());
}

TEST(WalkableSurface, OutdoorPolygonGivesOutdoorRegion) {
    Building building = test::twoRoomBuilding(0.9);
    building.floors[0].polygons.push_back({"terrace", "", PolygonRole::Add, true, test::box(10, 0, 14, 6)});
    const WalkableSurface surface = computeWalkableSurface(building);
    const auto outdoor = regionsOf(surface, SurfaceClass::Outdoor);
    ASSERT_FALSE(outdoor.empty());
    EXPECT_EQ(outdoor[0]->elementId, "terrace");
    EXPECT_TRUE(insideRegion(*outdoor[0], {12.0, 3.0}));
}

TEST(WalkableSurface, OfficeSampleHasStairsDoorsAndTwoElevatorStops) {
    const Building building = test::loadSample("samples/office/office.floorplan.json");
    ASSERT_EQ(building.floors.size(), 2u);
    const WalkableSurface surface = computeWalkableSurface(building);
    EXPECT_EQ(regionsOf(surface, SurfaceClass::Elevator).size(), 2u);
    EXPECT_EQ(regionsOf(surface, SurfaceClass::Landing).size(), 1u);
    EXPECT_EQ(regionsOf(surface, SurfaceClass::Stair).size(), 2u);
    // 0.8 m doors and wider stay open: F0 has 13 doors, all at least 0.8 m.
    std::size_t doorsF0 = 0;
    for (const SurfaceRegion* r : regionsOf(surface, SurfaceClass::Door, "F0"))
        if (r->elementId.rfind("F0-door-", 0) == 0) ++doorsF0;
    EXPECT_GE(doorsF0, 13u);
    for (const SurfaceJoint& joint : surface.joints) EXPECT_TRUE(joint.connected) << joint.elementId << " " << joint.floorId;
}

TEST(WalkableSurface, Deterministic) {
    const Building building = test::loadSample("samples/museum/museum.floorplan.json");
    ASSERT_FALSE(building.floors.empty());
    const WalkableSurface a = computeWalkableSurface(building);
    const WalkableSurface b = computeWalkableSurface(building);
    ASSERT_EQ(a.regions.size(), b.regions.size());
    for (std::size_t i = 0; i < a.regions.size(); ++i) {
        EXPECT_EQ(a.regions[i].elementId, b.regions[i].elementId);
        EXPECT_EQ(a.regions[i].area.outer, b.regions[i].area.outer);
        EXPECT_EQ(a.regions[i].area.holes, b.regions[i].area.holes);
    }
    EXPECT_EQ(a.diagnostics, b.diagnostics);
}

// The build hands the surface the building geometry it joined once: the surface from it is the
// one the overload without it computes, and another building's geometry is refused.
TEST(WalkableSurface, FromTheBuildingGeometryIsTheSurfaceThatComputesIt) {
    const Building building = test::loadSample("samples/museum/museum.floorplan.json");
    const BuildingGeometry geometry = computeBuildingGeometry(building);
    const WalkableSurface given = computeWalkableSurface(building, geometry);
    const WalkableSurface own = computeWalkableSurface(building);
    ASSERT_EQ(given.regions.size(), own.regions.size());
    ASSERT_FALSE(given.regions.empty());
    for (std::size_t i = 0; i < given.regions.size(); ++i) {
        EXPECT_EQ(given.regions[i].elementId, own.regions[i].elementId);
        EXPECT_EQ(given.regions[i].surfaceClass, own.regions[i].surfaceClass);
        EXPECT_EQ(given.regions[i].area.outer, own.regions[i].area.outer);
        EXPECT_EQ(given.regions[i].area.holes, own.regions[i].area.holes);
    }
    ASSERT_EQ(given.joints.size(), own.joints.size());
    for (std::size_t i = 0; i < given.joints.size(); ++i) EXPECT_EQ(given.joints[i].connected, own.joints[i].connected);
    EXPECT_EQ(given.diagnostics, own.diagnostics);

    Building renamed = building;
    renamed.floors.back().id += "-renamed";
    EXPECT_THROW(computeWalkableSurface(renamed, geometry), std::invalid_argument);
}

}  // namespace
}  // namespace libfloor
