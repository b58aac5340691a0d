// SPDX-License-Identifier: GPL-3.0-or-later
#include "clean_building.hpp"

#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace libfloor {
namespace {

using test_support::cleanBuilding;
using test_support::dump;
using test_support::hasDiagnostic;
using test_support::withCode;

Wall& firstWall(Building& b) { return b.floors[0].walls[0]; }

TEST(ValidateWalls, ZeroLengthAndNonFiniteWalls) {
    Building b = cleanBuilding();
    b.floors[0].walls[1].end = b.floors[0].walls[1].start + Vec2{0.001, 0};
    b.floors[1].walls[1].start.x = std::numeric_limits<double>::quiet_NaN();
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "zero-length-wall", "wall-0-b", "/floors/0/walls/1"));
    EXPECT_NE(withCode(diagnostics, "zero-length-wall")[0].message.find("0.001 m"), std::string::npos);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-finite-number", "wall-1-b", "/floors/1/walls/1/start"));
}

TEST(ValidateWalls, MinimumLengthComesFromTheOptions) {
    Building b = cleanBuilding();
    b.floors[0].walls[1].end = b.floors[0].walls[1].start + Vec2{0.5, 0};
    EXPECT_TRUE(withCode(validateBuilding(b), "zero-length-wall").empty());
    ValidationOptions strict;
    strict.minWallLength = 1.0;
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b, strict), "zero-length-wall", "wall-0-b", "/floors/0/walls/1"));
}

TEST(ValidateWalls, NonPositiveThicknessAndHeight) {
    Building b = cleanBuilding();
    firstWall(b).thickness = 0.0;
    b.floors[0].walls[1].height = -1.0;
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-positive-size", "wall-0-a", "/floors/0/walls/0/thickness"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-positive-size", "wall-0-b", "/floors/0/walls/1/height"));
}

TEST(ValidateWalls, ThickerThanLongWarnsExceptForPillars) {
    Building b = cleanBuilding();
    b.floors[0].walls[1].end = {10, 0.3};
    b.floors[0].walls[1].thickness = 0.5;
    b.floors[0].walls[2].thickness = 2.0;  // a pillar: fine
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "wall-thicker-than-long", "wall-0-b", "/floors/0/walls/1/thickness"));
    EXPECT_EQ(withCode(diagnostics, "wall-thicker-than-long").size(), 1u) << dump(diagnostics);
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
}

TEST(ValidateWalls, OpeningsOutsideTheWall) {
    Building b = cleanBuilding();
    firstWall(b).doors[0].offset = -0.2;
    firstWall(b).windows[0].offset = 9.5;  // 9.5 + 1.2 > 10
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "door-outside-wall", "door-0", "/floors/0/walls/0/doors/0"));
    ASSERT_TRUE(hasDiagnostic(diagnostics, "window-outside-wall", "window-0", "/floors/0/walls/0/windows/0"));
    const Diagnostic window = withCode(diagnostics, "window-outside-wall")[0];
    EXPECT_NE(window.message.find("9.5 m to 10.7 m"), std::string::npos) << window.message;
    EXPECT_NE(window.message.find("10 m long"), std::string::npos) << window.message;
    EXPECT_NE(window.hint.find("8.8 m"), std::string::npos) << window.hint;
}

TEST(ValidateWalls, OpeningEndingExactlyAtTheWallEndIsFine) {
    Building b = cleanBuilding();
    firstWall(b).windows[0].offset = 8.8;
    EXPECT_TRUE(validateBuilding(b).empty()) << dump(validateBuilding(b));
}

TEST(ValidateWalls, OverlappingOpeningsNameBoth) {
    Building b = cleanBuilding();
    firstWall(b).windows[0].offset = 1.5;  // door spans 1..1.9
    firstWall(b).doors.push_back(Door{.id = "door-0b", .offset = 1.9, .width = 0.9});  // touches the door: fine
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "openings-overlap", "window-0", "/floors/0/walls/0/windows/0"))
        << dump(diagnostics);
    const auto found = withCode(diagnostics, "openings-overlap");
    EXPECT_EQ(found.size(), 2u) << dump(diagnostics);  // the window overlaps both doors
    EXPECT_NE(found[0].message.find("'door-0'"), std::string::npos) << found[0].message;
}

TEST(ValidateWalls, DoorAndWindowHeightsAgainstTheWall) {
    Building b = cleanBuilding();
    firstWall(b).height = 2.0;
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "door-taller-than-wall", "door-0", "/floors/0/walls/0/doors/0/height"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "window-above-wall", "window-0", "/floors/0/walls/0/windows/0/height"));
    const Diagnostic window = withCode(diagnostics, "window-above-wall")[0];
    EXPECT_NE(window.message.find("2.1 m"), std::string::npos) << window.message;
}

TEST(ValidateWalls, FloorHeightIsTheDefaultWallHeight) {
    Building b = cleanBuilding();
    b.floors[1].height = 2.05;
    b.stairs.clear();
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "door-taller-than-wall", "door-1", "/floors/1/walls/0/doors/0/height"));
}

TEST(ValidateWalls, OpeningSizes) {
    Building b = cleanBuilding();
    firstWall(b).doors[0].width = 0.0;
    firstWall(b).windows[0].sill = -0.5;
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-positive-size", "door-0", "/floors/0/walls/0/doors/0/width"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "negative-size", "window-0", "/floors/0/walls/0/windows/0/sill"));
}

}  // namespace
}  // namespace libfloor
