// SPDX-License-Identifier: GPL-3.0-or-later
#include "clean_building.hpp"

#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

using test_support::cleanBuilding;
using test_support::dump;
using test_support::hasDiagnostic;
using test_support::withCode;

TEST(ValidateStairs, NoQuads) {
    Building b = cleanBuilding();
    b.stairs[0].quads.clear();
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b), "stair-without-quads", "stair-1", "/stairs/0/quads"));
}

TEST(ValidateStairs, LowerFloorMustBeBelowUpperFloor) {
    Building b = cleanBuilding();
    std::swap(b.stairs[0].lowerFloor, b.stairs[0].upperFloor);
    b.stairs[1].upperFloor = "f0";
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "stair-floor-order", "stair-1", "/stairs/0/upperFloor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "stair-floor-order", "ramp-1", "/stairs/1/upperFloor"));
}

TEST(ValidateStairs, StartAndEndHeights) {
    Building b = cleanBuilding();
    b.stairs[0].quads[0].start.z = 0.2;
    b.stairs[0].quads[2].end.z = 2.8;
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "stair-start-height", "stair-1", "/stairs/0/quads/0/start"));
    ASSERT_TRUE(hasDiagnostic(diagnostics, "stair-end-height", "stair-1", "/stairs/0/quads/2/end"));
    const Diagnostic end = withCode(diagnostics, "stair-end-height")[0];
    EXPECT_NE(end.message.find("2.8 m"), std::string::npos) << end.message;
    EXPECT_NE(end.message.find("3 m above"), std::string::npos) << end.message;
}

TEST(ValidateStairs, EndWithinToleranceIsFine) {
    Building b = cleanBuilding();
    b.stairs[0].quads[2].end.z = 3.04;
    EXPECT_TRUE(validateBuilding(b).empty()) << dump(validateBuilding(b));
    ValidationOptions strict;
    strict.stairEndTolerance = 0.01;
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b, strict), "stair-end-height", "stair-1", "/stairs/0/quads/2/end"));
}

TEST(ValidateStairs, QuadsMustJoin) {
    Building b = cleanBuilding();
    b.stairs[0].quads[1].start = {3.5, 2, 1.5};
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "stair-quads-not-joined", "stair-1", "/stairs/0/quads/1/start"));
    EXPECT_NE(withCode(diagnostics, "stair-quads-not-joined")[0].message.find("0.5 m"), std::string::npos);
}

TEST(ValidateStairs, ZeroLengthQuadAndTreadDepth) {
    Building b = cleanBuilding();
    b.stairs[0].quads[1].end = b.stairs[0].quads[1].start;
    b.stairs[0].quads[2].start = b.stairs[0].quads[1].start;
    b.stairs[0].treadDepth = 0.0;
    b.stairs[0].quads[0].width = -1.0;
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "zero-length-stair-quad", "stair-1", "/stairs/0/quads/1"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-positive-size", "stair-1", "/stairs/0/treadDepth"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "non-positive-size", "stair-1", "/stairs/0/quads/0/width"));
}

TEST(ValidateStairs, SteepStairsAndRampsAreWarnings) {
    Building b = cleanBuilding();
    b.stairs[0].quads[0].end = {2, 2, 1.5};       // 1.5 up over 1 m: 56 degrees
    b.stairs[0].quads[1].start = {2, 2, 1.5};
    b.stairs[1].quads[0].end = {20, 8, 3.0};      // 15 %
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "stair-too-steep", "stair-1", "/stairs/0/quads/0"));
    ASSERT_TRUE(hasDiagnostic(diagnostics, "ramp-too-steep", "ramp-1", "/stairs/1/quads/0"));
    EXPECT_NE(withCode(diagnostics, "stair-too-steep")[0].message.find("56.31 degrees"), std::string::npos)
        << dump(diagnostics);
    EXPECT_NE(withCode(diagnostics, "ramp-too-steep")[0].message.find("15 %"), std::string::npos) << dump(diagnostics);
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
}

TEST(ValidateElevators, TooFewFloorsUnknownFloorsAndRepeats) {
    Building b = cleanBuilding();
    b.elevators[0].floors = {"f0", "f0"};
    b.elevators.push_back(Elevator{.id = "lift-2", .shaft = {{0, 0}, {1, 0}, {1, 1}}, .floors = {"f0", "nope"}});
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "elevator-duplicate-floor", "lift-1", "/elevators/0/floors/1"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "elevator-too-few-floors", "lift-1", "/elevators/0/floors"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "lift-2", "/elevators/1/floors/1"));
}

}  // namespace
}  // namespace libfloor
