// SPDX-License-Identifier: GPL-3.0-or-later
#include "clean_building.hpp"

#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace libfloor {
namespace {

using test_support::cleanBuilding;
using test_support::dump;
using test_support::hasDiagnostic;
using test_support::withCode;

TEST(ValidateClean, CleanBuildingHasNoDiagnostics) {
    const auto diagnostics = validateBuilding(cleanBuilding());
    EXPECT_TRUE(diagnostics.empty()) << dump(diagnostics);
}

TEST(ValidateIds, DuplicateIdNamesBothPlaces) {
    Building b = cleanBuilding();
    b.floors[1].walls[1].doors.push_back(Door{.id = "room-0", .offset = 5.0});
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "duplicate-id", "room-0", "/floors/1/walls/1/doors/0"));
    const auto found = withCode(diagnostics, "duplicate-id");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].message.find("/floors/0/rooms/0"), std::string::npos) << found[0].message;
    EXPECT_EQ(found[0].severity, Severity::Error);
}

TEST(ValidateIds, EmptyIdGivesPointer) {
    Building b = cleanBuilding();
    b.beacons[1].id.clear();
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "empty-id", "", "/beacons/1"));
}

TEST(ValidateFloors, UnknownFloorReferencesAreErrors) {
    Building b = cleanBuilding();
    b.stairs[0].upperFloor = "f9";
    b.elevators[0].floors[1] = "wall-0-a";  // an id, but not of a floor
    b.accessPoints[0].floor = "f7";
    b.beacons[0].floor = "f7";
    b.references[0].floor = "f7";
    b.walks[0].floor = "f7";
    b.groundTruth[0].floor = "f7";
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "stair-1", "/stairs/0/upperFloor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "lift-1", "/elevators/0/floors/1"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "ap-1", "/accessPoints/0/floor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "beacon-1", "/beacons/0/floor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "ref-1", "/references/0/floor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "walk-1", "/walks/0/floor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "gt-1", "/groundTruth/0/floor"));
    const auto lift = withCode(diagnostics, "unknown-floor");
    const auto it = std::find_if(lift.begin(), lift.end(), [](const Diagnostic& d) { return d.elementId == "lift-1"; });
    ASSERT_NE(it, lift.end());
    EXPECT_NE(it->message.find("/floors/0/walls/0"), std::string::npos) << it->message;
    EXPECT_NE(it->hint.find("'f0'"), std::string::npos) << it->hint;
}

TEST(ValidateFloors, MissingFloorOnlyWhenAPositionNeedsOne) {
    Building b = cleanBuilding();
    b.accessPoints[0].floor.clear();  // has a position
    b.accessPoints[1].floor.clear();  // has none: fine
    b.stairs[1].lowerFloor.clear();
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "missing-floor", "ap-1", "/accessPoints/0/floor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "missing-floor", "ramp-1", "/stairs/1/lowerFloor"));
    EXPECT_EQ(withCode(diagnostics, "missing-floor").size(), 2u) << dump(diagnostics);
}

TEST(ValidateFloors, FloorSizes) {
    Building b = cleanBuilding();
    b.floors[0].height = 0.0;
    b.floors[1].slabThickness = -0.1;
    b.floors[1].elevation = std::numeric_limits<double>::quiet_NaN();
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-positive-size", "f0", "/floors/0/height"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "negative-size", "f1", "/floors/1/slabThickness"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-finite-number", "f1", "/floors/1/elevation"));
}

TEST(ValidateFloors, OverlappingElevationsAreAWarning) {
    Building b = cleanBuilding();
    b.floors[1].elevation = 2.5;  // f0 spans 0..3
    b.stairs.clear();
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "floor-elevation-overlap", "f1", "/floors/1"));
    const auto found = withCode(diagnostics, "floor-elevation-overlap");
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].severity, Severity::Warning);
    EXPECT_NE(found[0].message.find("2.5 m to 5.5 m"), std::string::npos) << found[0].message;
    EXPECT_NE(found[0].message.find("'f0'"), std::string::npos) << found[0].message;
}

// A split level: a wing half a storey up beside the main floor overlaps it in height, not in plan.
TEST(ValidateFloors, SplitLevelBesideTheFloorIsFine) {
    Building b = cleanBuilding();
    b.floors[1].elevation = 1.5;  // f0 spans 0..3
    for (FloorPolygon& polygon : b.floors[1].polygons)
        for (Vec2& p : polygon.points) p.x += 40.0;  // f0's outline is 20 m wide
    for (Wall& wall : b.floors[1].walls) {
        wall.start.x += 40.0;
        wall.end.x += 40.0;
    }
    for (Room& room : b.floors[1].rooms)
        for (Vec2& p : room.points) p.x += 40.0;
    b.stairs.clear();
    b.elevators.clear();
    EXPECT_TRUE(withCode(validateBuilding(b), "floor-elevation-overlap").empty());
}

TEST(ValidateFloors, FloorWithoutAddPolygonIsAWarning) {
    Building b = cleanBuilding();
    b.floors[1].polygons.erase(b.floors[1].polygons.begin());
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "floor-without-area", "f1", "/floors/1"));
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
}

TEST(ValidatePolygons, TooFewPointsZeroAreaAndCrossing) {
    Building b = cleanBuilding();
    b.floors[0].polygons[0].points = {{0, 0}, {20, 0}, {0, 0}};
    b.floors[0].rooms[0].points = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
    b.floors[1].rooms[0].points = {{0, 0}, {4, 4}, {4, 0}, {0, 4}};  // a bow tie
    b.elevators[0].shaft = {{0, 0}, {1, 0}};
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "polygon-too-few-points", "outline-0", "/floors/0/polygons/0/points"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "polygon-zero-area", "room-0", "/floors/0/rooms/0/points"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "polygon-self-intersection", "room-1", "/floors/1/rooms/0/points"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "polygon-too-few-points", "lift-1", "/elevators/0/shaft"));
    const auto crossing = withCode(diagnostics, "polygon-self-intersection");
    ASSERT_EQ(crossing.size(), 1u);
    EXPECT_NE(crossing[0].message.find("[0, 0] to [4, 4]"), std::string::npos) << crossing[0].message;
}

TEST(ValidatePolygons, ClosedRingAndRepeatsAreWarnings) {
    Building b = cleanBuilding();
    b.floors[0].rooms[0].points = {{6, 1}, {9, 1}, {9, 1}, {9, 4}, {6, 4}, {6, 1}};
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "polygon-repeated-point", "room-0", "/floors/0/rooms/0/points/2"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "polygon-repeated-point", "room-0", "/floors/0/rooms/0/points/5"));
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
}

TEST(ValidatePolygons, NonFinitePointNamesTheIndex) {
    Building b = cleanBuilding();
    b.floors[1].polygons[1].points[2].y = std::numeric_limits<double>::infinity();
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-finite-number", "stairwell-1", "/floors/1/polygons/1/points/2"));
}

TEST(ValidateFloors, EmptyBuildingWarnsAndDoesNotCrash) {
    const auto diagnostics = validateBuilding(Building{});
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
    EXPECT_EQ(withCode(diagnostics, "building-without-floors").size(), 1u);
    EXPECT_EQ(withCode(diagnostics, "not-georeferenced").size(), 1u);
}

}  // namespace
}  // namespace libfloor
