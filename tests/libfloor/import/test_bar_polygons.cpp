// SPDX-License-Identifier: GPL-3.0-or-later
#include "bar_polygons.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace libfloor::geojson {
namespace {

TEST(BarPolygons, AnAxisParallelBarKeepsItsCoordinatesExactly) {
    const Bar bar = barOf({{7.9, 0.15}, {8.1, 0.15}, {8.1, 4.0}, {7.9, 4.0}});
    EXPECT_EQ(bar.start, (Vec2{(7.9 + 8.1) / 2.0, 0.15}));  // from the first corner's end
    EXPECT_EQ(bar.end, (Vec2{(7.9 + 8.1) / 2.0, 4.0}));
    EXPECT_NEAR(bar.thickness, 0.2, 1e-12);
    EXPECT_NEAR(bar.fill, 1.0, 1e-12);
}

TEST(BarPolygons, ATurnedBarAndAnLShape) {
    // 5 m x 0.3 m turned by 30 degrees.
    const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
    const auto at = [&](double x, double y) { return Vec2{x * c - y * s, x * s + y * c}; };
    const Bar bar = barOf({at(0, 0), at(5, 0), at(5, 0.3), at(0, 0.3)});
    EXPECT_NEAR(distance(bar.start, bar.end), 5.0, 1e-9);
    EXPECT_NEAR(bar.thickness, 0.3, 1e-9);
    EXPECT_NEAR(distance(bar.start, at(0, 0.15)), 0.0, 1e-9);

    const Bar ell = barOf({{0, 0}, {4, 0}, {4, 0.2}, {0.2, 0.2}, {0.2, 4}, {0, 4}});
    EXPECT_LT(ell.fill, 0.2);  // far from a bar: the importer falls back to its edges
}

}  // namespace
}  // namespace libfloor::geojson
