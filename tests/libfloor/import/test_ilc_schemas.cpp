// SPDX-License-Identifier: GPL-3.0-or-later
// ILC-layout floors from survey exports that mark the outline and the floor in other properties
// (tests/data/ilc/make_schema_fixtures.py writes them).
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace libfloor {
namespace {

const std::string kIlc = FLOOR_SOURCE_DIR "/tests/data/ilc";

std::vector<const Diagnostic*> withCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    std::vector<const Diagnostic*> found;
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code) found.push_back(&d);
    }
    return found;
}

double shortestWall(const Building& building) {
    double shortest = 1e9;
    for (const Floor& floor : building.floors) {
        for (const Wall& wall : floor.walls) shortest = std::min(shortest, distance(wall.start, wall.end));
    }
    return shortest;
}

TEST(IlcSchemas, OutlineByFloorPropertyWithoutType) {
    const ImportResult r = importIlcLayout({kIlc + "/mall-floor-property/F1", kIlc + "/mall-floor-property/F2"});
    ASSERT_TRUE(r.building) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
    EXPECT_TRUE(withCode(r.diagnostics, "ilc-no-outline").empty());
    EXPECT_TRUE(withCode(r.diagnostics, "ilc-outline-not-first").empty());  // feature 0, as in that mall
    const Floor& f1 = r.building->floors[0];
    EXPECT_EQ(f1.id, "F1");
    ASSERT_EQ(f1.polygons.size(), 2u);  // the outline and its atrium
    EXPECT_EQ(f1.polygons[0].id, "F1-outline-1");
    EXPECT_EQ(f1.polygons[1].id, "F1-outline-1-hole-1");
    EXPECT_EQ(f1.rooms.size(), 6u);  // six shops; the sliver is left out
    EXPECT_EQ(r.building->floors[1].rooms.size(), 6u);
    EXPECT_DOUBLE_EQ(r.building->floors[1].elevation, 5.0);
}

TEST(IlcSchemas, NearCoincidentCornersAreSnappedAndSliversDroppedWithAWarning) {
    const ImportResult r = importIlcLayout({kIlc + "/mall-floor-property/F1"});
    ASSERT_TRUE(r.building);
    const Floor& f1 = r.building->floors[0];
    // s3's extra corner 8 mm from (35, 10) is gone, so s3 keeps 4 corners and 4 walls. Shop s2's
    // corners drawn 9 mm off s1's stay (snapping is within each ring: units are walled each on
    // its own), and make no short wall.
    const auto room = [&](const std::string& id) {
        return *std::find_if(f1.rooms.begin(), f1.rooms.end(), [&](const Room& x) { return x.id == id; });
    };
    const Room s1 = room("F1-unit-1");
    const Room s2 = room("F1-unit-2");
    const Room s3 = room("F1-unit-3");
    EXPECT_NEAR(distance(s2.points[0], s1.points[1]), 0.009, 0.0005);
    EXPECT_NEAR(distance(s2.points[3], s1.points[2]), 0.009, 0.0005);
    EXPECT_EQ(s3.points.size(), 4u);
    EXPECT_GE(shortestWall(*r.building), 7.99);  // every wall a whole shop side

    const auto slivers = withCode(r.diagnostics, "import-degenerate-ring");
    ASSERT_EQ(slivers.size(), 1u);
    EXPECT_EQ(slivers[0]->severity, Severity::Warning);
    EXPECT_EQ(slivers[0]->elementId, "F1-unit-7");
    EXPECT_EQ(slivers[0]->pointer, "/features/7/geometry/coordinates/0");
    EXPECT_NE(slivers[0]->message.find("feature 7 (id 'sliver')"), std::string::npos) << slivers[0]->message;
    EXPECT_NE(slivers[0]->message.find("mall-floor-property/F1/geojson_map.json"), std::string::npos);

    const std::vector<Diagnostic> validation = validateBuilding(*r.building);
    EXPECT_FALSE(hasErrors(validation)) << validation.front().code << ": " << validation.front().message;
}

TEST(IlcSchemas, WithoutSnappingShortEdgesMakeNoWallAndAreReported) {
    IlcLayoutOptions options;
    options.snapTolerance = 0.0;
    const ImportResult r = importIlcLayout({kIlc + "/mall-floor-property/F1"}, options);
    ASSERT_TRUE(r.building);
    // s3's 8 mm edge, and the two 6 mm ends of the sliver (kept as a room: it has area enough);
    // s2's corners 9 mm off s1's make long walls.
    const auto shortEdges = withCode(r.diagnostics, "import-short-wall");
    ASSERT_EQ(shortEdges.size(), 3u);
    EXPECT_EQ(shortEdges[1]->elementId, "F1-unit-7");
    EXPECT_EQ(shortEdges[2]->elementId, "F1-unit-7");
    EXPECT_EQ(shortEdges[0]->elementId, "F1-unit-3");
    EXPECT_EQ(shortEdges[0]->pointer, "/features/3/geometry/coordinates/0/2");
    EXPECT_NE(shortEdges[0]->message.find("feature 3 (id 's3')"), std::string::npos);
    EXPECT_NE(shortEdges[0]->message.find("edge 2 is 8.0 mm long"), std::string::npos) << shortEdges[0]->message;
    EXPECT_GE(shortestWall(*r.building), 0.01);
    EXPECT_FALSE(hasErrors(validateBuilding(*r.building)));
}

TEST(IlcSchemas, OutlineByCategoryAndElevationFromFloorNum) {
    const ImportResult r = importIlcLayout({kIlc + "/mall-category/first", kIlc + "/mall-category/ground"});
    ASSERT_TRUE(r.building) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
    ASSERT_EQ(r.building->floors.size(), 2u);
    EXPECT_EQ(r.building->floors[0].id, "ground");
    EXPECT_DOUBLE_EQ(r.building->floors[0].elevation, 0.0);
    EXPECT_EQ(r.building->floors[1].id, "first");
    EXPECT_DOUBLE_EQ(r.building->floors[1].elevation, 5.0);
    EXPECT_EQ(r.building->floors[0].polygons.size(), 1u);
    EXPECT_EQ(r.building->floors[0].rooms.size(), 3u);
    const auto fromProperty = withCode(r.diagnostics, "ilc-floor-elevation-property");
    ASSERT_EQ(fromProperty.size(), 2u);
    EXPECT_EQ(fromProperty[0]->pointer, "/features/2/properties/floor_num");
    EXPECT_TRUE(withCode(r.diagnostics, "ilc-floor-name").empty());
    const auto notFirst = withCode(r.diagnostics, "ilc-outline-not-first");
    ASSERT_EQ(notFirst.size(), 2u);
    EXPECT_NE(notFirst[0]->message.find("properties.category is \"floor\""), std::string::npos) << notFirst[0]->message;
}

TEST(IlcSchemas, UnlabelledOutlineIsTheLargestPolygonHoldingTheUnits) {
    const ImportResult r = importIlcLayout({kIlc + "/mall-unlabelled/1F", kIlc + "/mall-unlabelled/B1"});
    ASSERT_TRUE(r.building) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
    ASSERT_EQ(r.building->floors.size(), 2u);
    EXPECT_EQ(r.building->floors[0].id, "B1");
    EXPECT_DOUBLE_EQ(r.building->floors[0].elevation, -5.0);
    EXPECT_EQ(r.building->floors[1].id, "1F");
    EXPECT_DOUBLE_EQ(r.building->floors[1].elevation, 0.0);
    const Floor& ground = r.building->floors[1];
    ASSERT_EQ(ground.polygons.size(), 2u);  // the concourse (feature 1) and its atrium
    EXPECT_EQ(ground.polygons[0].name, "Concourse");
    EXPECT_EQ(ground.rooms.size(), 4u);  // the kiosk and three stores
    const auto notFirst = withCode(r.diagnostics, "ilc-outline-not-first");
    ASSERT_EQ(notFirst.size(), 2u);
    EXPECT_EQ(notFirst[0]->pointer, "/features/1");
    EXPECT_NE(notFirst[0]->message.find("largest"), std::string::npos);
}

TEST(IlcSchemas, FloorNamesInTheirCommonForms) {
    const ImportResult r = importIlcLayout({kIlc + "/mall-unlabelled/1F"});
    ASSERT_TRUE(r.building);
    EXPECT_TRUE(withCode(r.diagnostics, "ilc-floor-name").empty());
}

}  // namespace
}  // namespace libfloor
