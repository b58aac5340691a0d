// SPDX-License-Identifier: GPL-3.0-or-later
#include "full_building.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace libfloor {
namespace {

Building parseOrFail(const std::string& text) {
    LoadResult result = parseFloorplan(text);
    for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d, "<text>");
    EXPECT_TRUE(result.building.has_value());
    return result.building.value_or(Building{});
}

TEST(FloorplanRoundTrip, EveryFieldSurvives) {
    const Building original = test::makeFullBuilding();
    const std::string text = serializeFloorplan(original);
    const Building loaded = parseOrFail(text);
    EXPECT_EQ(loaded, original);
    // Per-part checks, so a failure points at the part that lost a field.
    ASSERT_EQ(loaded.floors.size(), original.floors.size());
    EXPECT_EQ(loaded.floors[0].walls, original.floors[0].walls);
    EXPECT_EQ(loaded.floors[0].background, original.floors[0].background);
    EXPECT_EQ(loaded.stairs, original.stairs);
    EXPECT_EQ(loaded.accessPoints, original.accessPoints);
    EXPECT_EQ(loaded.beacons, original.beacons);
    EXPECT_EQ(loaded.references, original.references);
    EXPECT_EQ(loaded.walks, original.walks);
    EXPECT_EQ(loaded.georeference, original.georeference);
}

TEST(FloorplanRoundTrip, ResaveIsByteIdentical) {
    const std::string first = serializeFloorplan(test::makeFullBuilding());
    const std::string second = serializeFloorplan(parseOrFail(first));
    EXPECT_EQ(first, second);
}

TEST(FloorplanRoundTrip, DefaultBuildingRoundTrips) {
    Building building;
    building.id = "empty";
    const std::string text = serializeFloorplan(building);
    EXPECT_EQ(parseOrFail(text), building);
    EXPECT_EQ(text,
              "{\n"
              "  \"formatVersion\": 1,\n"
              "  \"id\": \"empty\",\n"
              "  \"name\": \"\",\n"
              "  \"georeference\": {},\n"
              "  \"northAngleDeg\": 0.0,\n"
              "  \"groundAltitude\": 0.0\n"
              "}\n");
}

TEST(FloorplanRoundTrip, CanonicalFormShape) {
    const std::string text = serializeFloorplan(test::makeFullBuilding());
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    EXPECT_EQ(text.rfind("{\n  \"formatVersion\": 1,\n  \"id\": \"hs-bldg\",\n", 0), 0u);
    // UTF-8 kept as is, not \u-escaped.
    EXPECT_NE(text.find("星巴克 Starbucks"), std::string::npos);
    EXPECT_EQ(text.find("\\u"), std::string::npos);
    // Integers stay integers, whole doubles keep their ".0", enums are kebab-case names.
    EXPECT_NE(text.find("\"observations\": 321"), std::string::npos);
    EXPECT_NE(text.find("\"timeMs\": 1700000000123"), std::string::npos);
    EXPECT_NE(text.find("\"rssi\": -67.0"), std::string::npos);
    EXPECT_NE(text.find("\"material\": \"metallized-glass\""), std::string::npos);
    EXPECT_NE(text.find("\"kind\": \"double-swing\""), std::string::npos);
    // Defaults are written out; empty child lists and unset optionals are not.
    Building building = test::makeFullBuilding();
    building.floors[0].walls[0].doors.clear();
    building.floors[0].walls[0].height.reset();
    const std::string withoutDoors = serializeFloorplan(building);
    EXPECT_EQ(withoutDoors.find("\"doors\""), std::string::npos);
    EXPECT_EQ(withoutDoors.find("\"height\": 2.75"), std::string::npos);
    EXPECT_NE(withoutDoors.find("\"thickness\": 0.365"), std::string::npos);
}

TEST(FloorplanRoundTrip, NumbersRoundTripExactly) {
    Building building;
    building.id = "numbers";
    building.northAngleDeg = 0.1 + 0.2;  // 0.30000000000000004
    building.groundAltitude = std::numeric_limits<double>::denorm_min();
    Floor floor;
    floor.id = "f";
    floor.elevation = -1.0e300;
    floor.height = 1.0 / 3.0;
    building.floors.push_back(floor);
    const Building loaded = parseOrFail(serializeFloorplan(building));
    EXPECT_EQ(loaded, building);
    EXPECT_EQ(loaded.northAngleDeg, 0.1 + 0.2);
}

TEST(FloorplanRoundTrip, InvalidUtf8InCodeDoesNotThrow) {
    Building building;
    building.id = "b";
    building.name = "bad \xff byte";
    std::string text;
    EXPECT_NO_THROW(text = serializeFloorplan(building));
    // The bad byte becomes U+FFFD; the file still loads.
    EXPECT_NE(text.find("bad \xEF\xBF\xBD byte"), std::string::npos);
    EXPECT_TRUE(parseFloorplan(text).building.has_value());
}

TEST(FloorplanRoundTrip, MissingOptionalFieldsTakeDefaults) {
    const Building loaded = parseOrFail(R"({"formatVersion": 1, "id": "b",
        "floors": [{"id": "f0", "walls": [{"id": "w", "start": [0, 0], "end": [1, 0],
                     "doors": [{"id": "d", "offset": 0.2}]}]}],
        "stairs": [{"id": "s", "lowerFloor": "f0", "upperFloor": "f1",
                    "quads": [{"start": [0, 0, 0], "end": [1, 0, 1]}]}]})");
    ASSERT_EQ(loaded.floors.size(), 1u);
    const Floor& floor = loaded.floors[0];
    EXPECT_EQ(floor.height, Floor{}.height);
    EXPECT_EQ(floor.slabThickness, Floor{}.slabThickness);
    const Wall& wall = floor.walls.at(0);
    EXPECT_EQ(wall.thickness, Wall{}.thickness);
    EXPECT_FALSE(wall.height.has_value());
    EXPECT_EQ(wall.material, WallMaterial::Concrete);
    const Door& door = wall.doors.at(0);
    EXPECT_EQ(door.width, Door{}.width);
    EXPECT_EQ(door.access, Access{});
    const Stair& stair = loaded.stairs.at(0);
    EXPECT_EQ(stair.access, Stair{}.access);
    EXPECT_FALSE(stair.access.wheelchair);
    EXPECT_EQ(stair.quads.at(0).width, StairQuad{}.width);
}

TEST(FloorplanRoundTrip, IntegerValuedFloatsAreAcceptedForIntegerFields) {
    const Building loaded = parseOrFail(R"({"formatVersion": 1, "id": "b",
        "beacons": [{"id": "bc", "floor": "f", "position": [0, 0, 0], "major": 7.0}]})");
    ASSERT_EQ(loaded.beacons.size(), 1u);
    EXPECT_EQ(loaded.beacons[0].major, 7);
}

}  // namespace
}  // namespace libfloor
