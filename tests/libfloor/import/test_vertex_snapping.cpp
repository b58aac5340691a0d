// SPDX-License-Identifier: GPL-3.0-or-later
#include "vertex_snapping.hpp"

#include <gtest/gtest.h>

namespace libfloor::geojson {
namespace {

TEST(VertexSnapping, CornersWithinTheToleranceBecomeTheFirstOneSeen) {
    VertexSnapper snapper(0.02);
    EXPECT_EQ(snapper.snap({10.0, 2.0}), (Vec2{10.0, 2.0}));
    EXPECT_EQ(snapper.snap({10.009, 2.0}), (Vec2{10.0, 2.0}));
    EXPECT_EQ(snapper.snap({9.99, 1.99}), (Vec2{10.0, 2.0}));  // across a cell border
    EXPECT_EQ(snapper.snap({10.021, 2.0}), (Vec2{10.021, 2.0}));  // just outside: its own point
    EXPECT_EQ(snapper.snap({10.011, 2.0}), (Vec2{10.021, 2.0}));  // the nearer of two
}

TEST(VertexSnapping, ZeroToleranceKeepsEveryPoint) {
    VertexSnapper snapper(0.0);
    EXPECT_EQ(snapper.snap({1.0, 1.0}), (Vec2{1.0, 1.0}));
    EXPECT_EQ(snapper.snap({1.0001, 1.0}), (Vec2{1.0001, 1.0}));
}

TEST(VertexSnapping, SnappedRingsLoseRepeatsAndDegenerateOnesSayWhy) {
    VertexSnapper snapper(0.02);
    const std::vector<Vec2> ring = snapRing({{0, 0}, {5, 0}, {5.008, 0}, {5, 4}, {0, 4}, {0, 0.005}}, snapper);
    EXPECT_EQ(ring, (std::vector<Vec2>{{0, 0}, {5, 0}, {5, 4}, {0, 4}}));
    EXPECT_FALSE(ringDefect(ring));

    const std::vector<Vec2> sliver = snapRing({{10, 0}, {13, 0}, {13, 0.006}, {10, 0.006}}, snapper);
    EXPECT_EQ(sliver.size(), 2u);
    EXPECT_NE(ringDefect(sliver)->find("fewer than 3"), std::string::npos);
    EXPECT_NE(ringDefect({{0, 0}, {1, 0}, {2, 0.00001}})->find("1 cm²"), std::string::npos);
    EXPECT_NE(ringDefect({{0, 0}, {2, 2}, {2, 0}, {0, 2}})->find("cross"), std::string::npos);
}

}  // namespace
}  // namespace libfloor::geojson
