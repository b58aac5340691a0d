// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace libfloor;
using namespace libfloor::test;

namespace {

bool hasPoint(const WallFootprint& footprint, Vec2 p, double tolerance = 1e-9) {
    for (const Vec2& q : footprint.outline) {
        if (distance(p, q) <= tolerance) return true;
    }
    return false;
}

double totalArea(const FloorFootprints& footprints) {
    double area = 0.0;
    for (const auto& w : footprints.walls) area += polygonArea(w.outline);
    return area;
}

}  // namespace

TEST(WallFootprints, StraightWallIsItsQuad) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("w", {0, 0}, {4, 0})}));
    ASSERT_EQ(fp.walls.size(), 1u);
    EXPECT_EQ(fp.walls[0].outline.size(), 4u);
    EXPECT_NEAR(polygonArea(fp.walls[0].outline), 0.8, 1e-12);
    EXPECT_TRUE(hasPoint(fp.walls[0], {0, -0.1}));
    EXPECT_TRUE(hasPoint(fp.walls[0], {4, 0.1}));
    EXPECT_DOUBLE_EQ(fp.walls[0].topZ, 3.0);
}

TEST(WallFootprints, LCornerMitersWithInnerAndOuterCorner) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("b", {4, 0}, {4, 3})}));
    ASSERT_EQ(fp.walls.size(), 2u);
    EXPECT_EQ(footprintProblem(fp), "");
    for (const auto& w : fp.walls) {
        EXPECT_EQ(w.outline.size(), 4u) << w.wallId;
        EXPECT_TRUE(hasPoint(w, {3.9, 0.1})) << w.wallId;   // inner corner
        EXPECT_TRUE(hasPoint(w, {4.1, -0.1})) << w.wallId;  // outer corner
    }
    // The union is the L without gaps or overlaps: 4.1 x 0.2 plus 0.2 x 2.9.
    EXPECT_NEAR(totalArea(fp), 4.1 * 0.2 + 2.9 * 0.2, 1e-9);
}

TEST(WallFootprints, ThroughAndButtPreferences) {
    Wall a = makeWall("a", {0, 0}, {4, 0});
    Wall b = makeWall("b", {4, 0}, {4, 3});
    a.joinAtEnd = WallJoin::Through;
    const FloorFootprints fp = computeWallFootprints(makeFloor({a, b}));
    ASSERT_EQ(fp.walls.size(), 2u);
    EXPECT_EQ(footprintProblem(fp), "");
    EXPECT_TRUE(hasPoint(fp.walls[0], {4.1, -0.1}));  // a runs to b's outer face
    EXPECT_TRUE(hasPoint(fp.walls[0], {4.1, 0.1}));
    EXPECT_TRUE(hasPoint(fp.walls[1], {3.9, 0.1}));   // b stops at a's inner face
    EXPECT_TRUE(hasPoint(fp.walls[1], {4.1, 0.1}));

    b.joinAtStart = WallJoin::Butt;
    a.joinAtEnd = WallJoin::Miter;
    const FloorFootprints butt = computeWallFootprints(makeFloor({a, b}));
    EXPECT_TRUE(hasPoint(butt.walls[0], {4.1, 0.1}));
    EXPECT_TRUE(hasPoint(butt.walls[1], {3.9, 0.1}));
}

TEST(WallFootprints, TJunctionStopsAtTheNearFace) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("host", {0, 0}, {6, 0}), makeWall("t", {3, 0}, {3, 4})}));
    ASSERT_EQ(fp.walls.size(), 2u);
    EXPECT_EQ(footprintProblem(fp), "");
    EXPECT_TRUE(hasPoint(fp.walls[1], {2.9, 0.1}));
    EXPECT_TRUE(hasPoint(fp.walls[1], {3.1, 0.1}));
    EXPECT_NEAR(polygonArea(fp.walls[1].outline), 3.9 * 0.2, 1e-9);
    EXPECT_NEAR(polygonArea(fp.walls[0].outline), 6 * 0.2, 1e-9);
}

TEST(WallFootprints, XCrossingSplitsTheLaterWall) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("b", {2, -2}, {2.5, 2})}));
    EXPECT_EQ(footprintProblem(fp), "");
    ASSERT_EQ(fp.walls.size(), 3u);  // a, and b in two pieces
    EXPECT_EQ(fp.walls[1].wallId, "b");
    EXPECT_EQ(fp.walls[2].wallId, "b");
    EXPECT_EQ(fp.walls[2].wallIndex, 1u);
}

TEST(WallFootprints, ThreeWallsAtOnePoint) {
    const FloorFootprints fp = computeWallFootprints(makeFloor(
        {makeWall("a", {0, 0}, {3, 0}), makeWall("b", {0, 0}, {-1.5, 2.6}), makeWall("c", {0, 0}, {-1.5, -2.6}, 0.3)}));
    ASSERT_EQ(fp.walls.size(), 3u);
    EXPECT_EQ(footprintProblem(fp), "");
    for (const auto& w : fp.walls) EXPECT_TRUE(hasPoint(w, {0, 0})) << w.wallId;  // the shared pivot
}

TEST(WallFootprints, StraightPairWithBranchRunsThrough) {
    const FloorFootprints fp = computeWallFootprints(
        makeFloor({makeWall("a", {0, 0}, {3, 0}), makeWall("b", {3, 0}, {6, 0}), makeWall("c", {3, 0}, {3, 2})}));
    ASSERT_EQ(fp.walls.size(), 3u);
    EXPECT_EQ(footprintProblem(fp), "");
    EXPECT_TRUE(hasPoint(fp.walls[2], {2.9, 0.1}));
    EXPECT_TRUE(hasPoint(fp.walls[2], {3.1, 0.1}));
    EXPECT_NEAR(totalArea(fp), 6 * 0.2 + 1.9 * 0.2, 1e-9);
}

TEST(WallFootprints, FiveDegreeJoinHasNoSpike) {
    const double angle = 5.0 * M_PI / 180.0;
    const FloorFootprints fp = computeWallFootprints(
        makeFloor({makeWall("a", {0, 0}, {5, 0}), makeWall("b", {0, 0}, {5 * std::cos(angle), 5 * std::sin(angle)})}));
    ASSERT_EQ(fp.walls.size(), 2u);
    EXPECT_EQ(footprintProblem(fp), "");
    for (const auto& w : fp.walls) {
        for (const Vec2& p : w.outline) EXPECT_GT(p.x, -0.6 - 1e-9) << w.wallId;  // bevelled: no corner 2 m behind
    }
}

TEST(WallFootprints, CollinearOverlapIsSubtracted) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("b", {2.5, 0}, {7, 0})}));
    EXPECT_EQ(footprintProblem(fp), "");
    EXPECT_NEAR(totalArea(fp), 7 * 0.2, 1e-9);
}

TEST(WallFootprints, DuplicateWallIsReportedAndLeftOut) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("copy", {1, 0}, {3, 0})}), "/floors/0");
    ASSERT_EQ(fp.walls.size(), 1u);
    ASSERT_EQ(fp.diagnostics.size(), 1u);
    EXPECT_EQ(fp.diagnostics[0].code, "wall-covered");
    EXPECT_EQ(fp.diagnostics[0].elementId, "copy");
    EXPECT_EQ(fp.diagnostics[0].pointer, "/floors/0/walls/1");
}

TEST(WallFootprints, SubMillimetreGapIsClosed) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("b", {4.0004, 0.0003}, {4, 3})}));
    ASSERT_EQ(fp.walls.size(), 2u);
    EXPECT_EQ(footprintProblem(fp), "");
    EXPECT_TRUE(hasPoint(fp.walls[0], {4.1, -0.1}, 1e-3));
    EXPECT_TRUE(hasPoint(fp.walls[1], {4.1, -0.1}, 1e-3));
    // A T-junction ending 0.5 mm short of the host's face closes as well.
    const FloorFootprints t = computeWallFootprints(makeFloor({makeWall("host", {0, 0}, {6, 0}), makeWall("t", {3, 0.1005}, {3, 4})}));
    EXPECT_EQ(footprintProblem(t), "");
    EXPECT_TRUE(hasPoint(t.walls[1], {2.9, 0.1}));
}

TEST(WallFootprints, ZeroLengthWallIsSkippedWithDiagnostic) {
    const FloorFootprints fp = computeWallFootprints(makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("dot", {1, 1}, {1, 1})}), "/floors/3");
    ASSERT_EQ(fp.walls.size(), 1u);
    ASSERT_EQ(fp.diagnostics.size(), 1u);
    EXPECT_EQ(fp.diagnostics[0].code, "wall-zero-length");
    EXPECT_EQ(fp.diagnostics[0].elementId, "dot");
    EXPECT_EQ(fp.diagnostics[0].pointer, "/floors/3/walls/1");
}

TEST(WallFootprints, NearlyParallelWallsStayValid) {
    const FloorFootprints fp = computeWallFootprints(makeFloor(
        {makeWall("a", {0, 0}, {5, 0}), makeWall("b", {5, 0}, {10, 0.0001}), makeWall("c", {0, 0.15}, {5, 0.1501})}));
    EXPECT_EQ(footprintProblem(fp), "");
    EXPECT_FALSE(fp.walls.empty());
}

TEST(WallFootprints, Deterministic) {
    const Floor floor = makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("b", {2, -2}, {2.5, 2}), makeWall("c", {4, 0}, {4, 3})});
    const FloorFootprints one = computeWallFootprints(floor);
    const FloorFootprints two = computeWallFootprints(floor);
    ASSERT_EQ(one.walls.size(), two.walls.size());
    for (std::size_t i = 0; i < one.walls.size(); ++i) EXPECT_EQ(one.walls[i].outline, two.walls[i].outline);
}
