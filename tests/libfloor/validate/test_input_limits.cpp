// SPDX-License-Identifier: GPL-3.0-or-later
// The input limits (docs/limits.md): a floor just over each limit is refused with an error that
// names the limit, the element and the count; one just under is accepted. The floors are built
// here, not read from fixtures, and are counted in milliseconds.
#include <libfloor/validate/input_limits.hpp>

#include <gtest/gtest.h>

#include <string>

namespace libfloor {
namespace {

const InputLimits kLimits;

Wall wall(std::size_t index, Vec2 start, Vec2 end) {
    Wall w;
    w.id = "w" + std::to_string(index);
    w.start = start;
    w.end = end;
    w.thickness = 0.1;
    return w;
}

Building oneFloor(Floor floor) {
    Building building;
    building.id = "limits";
    floor.id = "F0";
    building.floors.push_back(std::move(floor));
    return building;
}

// `count` short walls 1 m apart on a lattice: none overlaps another.
Floor separateWalls(std::size_t count) {
    Floor floor;
    for (std::size_t i = 0; i < count; ++i) {
        const double x = static_cast<double>(i % 200), y = static_cast<double>(i / 200);
        floor.walls.push_back(wall(i, {x, y}, {x + 0.5, y}));
    }
    return floor;
}

// `count` crosses of two walls each, 2 m apart: exactly `count` overlapping pairs.
Floor crosses(std::size_t count) {
    Floor floor;
    for (std::size_t i = 0; i < count; ++i) {
        const double x = 2.0 * static_cast<double>(i % 100), y = 2.0 * static_cast<double>(i / 100);
        floor.walls.push_back(wall(2 * i, {x - 0.5, y}, {x + 0.5, y}));
        floor.walls.push_back(wall(2 * i + 1, {x, y - 0.5}, {x, y + 0.5}));
    }
    return floor;
}

std::vector<Vec2> star(std::size_t points) {
    std::vector<Vec2> ring;
    for (std::size_t i = 0; i < points; ++i) {
        const double angle = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(points);
        const double radius = i % 2 == 0 ? 50.0 : 49.0;
        ring.push_back({radius * std::cos(angle), radius * std::sin(angle)});
    }
    return ring;
}

std::string listing(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += formatDiagnostic(d, "limits") + "\n";
    return text;
}

TEST(InputLimits, FloorJustOverTheSegmentLimitIsRefused) {
    const std::vector<Diagnostic> found = checkInputLimits(oneFloor(separateWalls(kLimits.maxSegmentsPerFloor + 1)));
    ASSERT_EQ(found.size(), 1u) << listing(found);
    const Diagnostic& d = found[0];
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.code, "floor-too-many-segments");
    EXPECT_EQ(d.elementId, "F0");
    EXPECT_EQ(d.pointer, "/floors/0");
    EXPECT_NE(d.message.find("20001 segments (20001 walls, 0 floor polygon edges, 0 non-walkable room edges)"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("limit of 20000"), std::string::npos) << d.message;
    EXPECT_FALSE(d.hint.empty());
}

TEST(InputLimits, FloorAtTheSegmentLimitIsAccepted) {
    EXPECT_TRUE(checkInputLimits(oneFloor(separateWalls(kLimits.maxSegmentsPerFloor))).empty());
}

TEST(InputLimits, RoomAndPolygonEdgesCountAsSegments) {
    Floor floor = separateWalls(kLimits.maxSegmentsPerFloor - 10);
    floor.polygons.push_back(FloorPolygon{.id = "outline", .points = {{-1, -1}, {300, -1}, {300, 300}, {-1, 300}}});
    floor.rooms.push_back(Room{.id = "room", .points = {{-1, -1}, {2, -1}, {2, 2}, {-1, 2}}, .walkable = false});
    floor.rooms.push_back(Room{.id = "hall", .points = {{10, 10}, {20, 10}, {20, 20}, {10, 20}}});  // walkable: a label only
    EXPECT_TRUE(checkInputLimits(oneFloor(floor)).empty());
    floor.rooms.push_back(Room{.id = "room-2", .points = {{5, 5}, {6, 5}, {6, 6}}, .walkable = false});
    const std::vector<Diagnostic> found = checkInputLimits(oneFloor(floor));
    ASSERT_EQ(found.size(), 1u) << listing(found);
    EXPECT_NE(found[0].message.find("20001 segments (19990 walls, 4 floor polygon edges, 7 non-walkable room edges)"), std::string::npos)
        << found[0].message;
}

TEST(InputLimits, FloorJustOverTheOverlapLimitIsRefused) {
    const std::size_t pairs = kLimits.maxWallOverlapsPerFloor + 1;
    Building building = oneFloor(crosses(pairs));
    EXPECT_EQ(measureFloor(building.floors[0], SIZE_MAX).wallOverlaps, pairs);
    const std::vector<Diagnostic> found = checkInputLimits(building);
    ASSERT_EQ(found.size(), 1u) << listing(found);
    const Diagnostic& d = found[0];
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.code, "floor-too-many-wall-overlaps");
    EXPECT_EQ(d.elementId, "F0");
    EXPECT_EQ(d.pointer, "/floors/0");
    EXPECT_NE(d.message.find("4001 pairs of its 8002 walls overlap"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("limit of 4000"), std::string::npos) << d.message;
}

TEST(InputLimits, FloorAtTheOverlapLimitIsAccepted) {
    EXPECT_TRUE(checkInputLimits(oneFloor(crosses(kLimits.maxWallOverlapsPerFloor))).empty());
}

TEST(InputLimits, FloorOverBothLimitsHearsOfBoth) {
    const std::vector<Diagnostic> found = checkInputLimits(oneFloor(crosses(kLimits.maxSegmentsPerFloor / 2 + 1)));
    ASSERT_EQ(found.size(), 2u) << listing(found);
    EXPECT_EQ(found[0].code, "floor-too-many-segments");
    EXPECT_EQ(found[1].code, "floor-too-many-wall-overlaps");
    EXPECT_NE(found[1].message.find("10001 pairs of its 20002 walls overlap"), std::string::npos) << found[1].message;
}

TEST(InputLimits, FloorJustOverTheDoorLimitIsRefused) {
    Floor floor = separateWalls(10);
    for (std::size_t d = 0; d < kLimits.maxDoorsPerFloor; ++d)
        floor.walls[d % 10].doors.push_back(Door{.id = "d" + std::to_string(d), .offset = 0.0, .width = 0.01});
    EXPECT_TRUE(checkInputLimits(oneFloor(floor)).empty());
    floor.walls[3].doors.push_back(Door{.id = "one-more", .offset = 0.0, .width = 0.01});
    const std::vector<Diagnostic> found = checkInputLimits(oneFloor(floor));
    ASSERT_EQ(found.size(), 1u) << listing(found);
    EXPECT_EQ(found[0].code, "floor-too-many-doors");
    EXPECT_EQ(found[0].elementId, "F0");
    EXPECT_EQ(found[0].pointer, "/floors/0");
    EXPECT_NE(found[0].message.find("floor 'F0' has 801 doors, more than the limit of 800"), std::string::npos) << found[0].message;
}

TEST(InputLimits, FloorJustOverTheAreaLimitIsRefusedAndALongerEdgeAllowsMore) {
    Floor floor;
    floor.polygons.push_back(FloorPolygon{.id = "outline", .points = {{0, 0}, {500, 0}, {500, 500}, {0, 500}}});
    floor.polygons.push_back(FloorPolygon{.id = "shaft", .role = PolygonRole::Remove, .points = {{1, 1}, {2, 1}, {2, 2}}});
    EXPECT_TRUE(checkInputLimits(oneFloor(floor)).empty());  // 250 000 m², the limit
    floor.polygons.push_back(FloorPolygon{.id = "terrace", .points = {{600, 0}, {601, 0}, {601, 1}}});
    const std::vector<Diagnostic> found = checkInputLimits(oneFloor(floor));
    ASSERT_EQ(found.size(), 1u) << listing(found);
    EXPECT_EQ(found[0].code, "floor-too-large");
    EXPECT_EQ(found[0].elementId, "F0");
    EXPECT_EQ(found[0].pointer, "/floors/0/polygons");
    EXPECT_NE(found[0].message.find("floor 'F0' covers 250001 m² (its add polygons), more than the limit of 250000 m² at a longest mesh edge of 2 m"),
              std::string::npos)
        << found[0].message;
    EXPECT_TRUE(checkInputLimits(oneFloor(floor), kLimits, 2.01).empty());
    floor.polygons[0].points = {{0, 0}, {50000, 0}, {50000, 50000}, {0, 50000}};  // 50 km square: millimetres read as metres
    EXPECT_EQ(checkInputLimits(oneFloor(floor), kLimits, 100.0).size(), 1u);
}

TEST(InputLimits, JoinedWallsDoNotOverlapButATeeAndACopyDo) {
    Floor floor;
    // A room's four walls joined at their ends, and a wall split in two collinear pieces.
    floor.walls = {wall(0, {0, 0}, {4, 0}), wall(1, {4, 0}, {4, 3}), wall(2, {4, 3}, {0, 3}), wall(3, {0, 3}, {0, 0}),
                   wall(4, {10, 0}, {12, 0}), wall(5, {12, 0}, {14, 0})};
    EXPECT_EQ(measureFloor(floor, SIZE_MAX).wallOverlaps, 0u);
    floor.walls.push_back(wall(6, {2, 0}, {2, 3}));  // a tee at both ends: across the room
    EXPECT_EQ(measureFloor(floor, SIZE_MAX).wallOverlaps, 2u);
    floor.walls.push_back(wall(7, {20, 0}, {21, 0}));
    floor.walls.push_back(wall(8, {20.05, 0.02}, {21.05, 0.02}));  // a near copy, joined at neither end
    EXPECT_EQ(measureFloor(floor, SIZE_MAX).wallOverlaps, 3u);
    floor.walls.push_back(wall(9, {30, 0}, {31, 0}));
    floor.walls.push_back(wall(10, {30, 0.2}, {31, 0.2}));  // parallel, 0.1 m of air between the footprints
    EXPECT_EQ(measureFloor(floor, SIZE_MAX).wallOverlaps, 3u);
}

TEST(InputLimits, OverlapCountStopsPastItsCap) {
    Floor floor;
    // Parallel walls 0.01 m apart along x: each overlaps its ~50 neighbours on either side.
    for (std::size_t i = 0; i < 2000; ++i) {
        const double x = 0.01 * static_cast<double>(i);
        floor.walls.push_back(wall(i, {x, 0}, {x + 5, 1}));
    }
    EXPECT_EQ(measureFloor(floor, 100).wallOverlaps, 101u);
    EXPECT_GT(measureFloor(floor, SIZE_MAX).wallOverlaps, 90000u);
}

TEST(InputLimits, PolygonJustOverThePointLimitIsRefused) {
    Floor floor;
    floor.polygons.push_back(FloorPolygon{.id = "outline", .points = star(kLimits.maxPolygonPoints)});
    EXPECT_TRUE(checkInputLimits(oneFloor(floor)).empty());
    floor.polygons[0].points = {{-60, -60}, {60, -60}, {60, 60}, {-60, 60}};
    floor.rooms.push_back(Room{.id = "hall", .points = star(kLimits.maxPolygonPoints + 2)});
    const std::vector<Diagnostic> found = checkInputLimits(oneFloor(floor));
    ASSERT_EQ(found.size(), 1u) << listing(found);
    const Diagnostic& d = found[0];
    EXPECT_EQ(d.code, "polygon-too-many-points");
    EXPECT_EQ(d.elementId, "hall");
    EXPECT_EQ(d.pointer, "/floors/0/rooms/0/points");
    EXPECT_NE(d.message.find("room 'hall' has 10002 points, more than the limit of 10000"), std::string::npos) << d.message;
}

TEST(InputLimits, ShaftJustOverThePointLimitIsRefused) {
    Building building = oneFloor(Floor{});
    building.elevators.push_back(Elevator{.id = "lift", .shaft = star(kLimits.maxPolygonPoints + 2)});
    const std::vector<Diagnostic> found = checkInputLimits(building);
    ASSERT_EQ(found.size(), 1u) << listing(found);
    EXPECT_EQ(found[0].code, "polygon-too-many-points");
    EXPECT_EQ(found[0].pointer, "/elevators/0/shaft");
}

TEST(InputLimits, PredictionsJustOverTheLimitAreRefusedWithTheOptionsThatLowerThem) {
    const Building building = oneFloor(Floor{});
    const std::size_t aps = 1000, vertices = kLimits.maxPredictionValues / aps;
    EXPECT_FALSE(checkPredictionLimit(building, aps, vertices, 0, false));
    EXPECT_FALSE(checkPredictionLimit(building, aps, vertices, 5, false));  // the grid's points count only with the grid
    const std::optional<Diagnostic> meshOnly = checkPredictionLimit(building, aps, vertices + 1, 0, false);
    ASSERT_TRUE(meshOnly);
    EXPECT_EQ(meshOnly->code, "build-too-many-predictions");
    EXPECT_EQ(meshOnly->elementId, "limits");
    EXPECT_EQ(meshOnly->pointer, "/accessPoints");
    EXPECT_NE(meshOnly->message.find("1000 access points x 125001 mesh vertices = 125001000 values, more than the limit of 125000000"),
              std::string::npos)
        << meshOnly->message;
    EXPECT_EQ(meshOnly->hint.find("--no-grid"), std::string::npos) << meshOnly->hint;
    EXPECT_NE(meshOnly->hint.find("--prediction-budget"), std::string::npos) << meshOnly->hint;
    const std::optional<Diagnostic> withGrid = checkPredictionLimit(building, aps, vertices - 10, 11, true);
    ASSERT_TRUE(withGrid);
    EXPECT_NE(withGrid->message.find("124990 mesh vertices + 11 grid vertices"), std::string::npos) << withGrid->message;
    EXPECT_NE(withGrid->hint.find("--no-grid"), std::string::npos) << withGrid->hint;
    EXPECT_FALSE(checkPredictionLimit(building, 0, SIZE_MAX, 0, false));
    EXPECT_TRUE(checkPredictionLimit(building, SIZE_MAX, SIZE_MAX, 0, false));  // the product does not fit: still refused
}

TEST(InputLimits, BundleJustOverTheLimitIsRefused) {
    const Building building = oneFloor(Floor{});
    EXPECT_FALSE(checkBundleLimit(building, kLimits.maxBundleBytes, false));
    const std::optional<Diagnostic> tooLarge = checkBundleLimit(building, kLimits.maxBundleBytes + 1, true);
    ASSERT_TRUE(tooLarge);
    EXPECT_EQ(tooLarge->code, "bundle-too-large");
    EXPECT_NE(tooLarge->message.find("1073741825 bytes, more than the limit of 1073741824"), std::string::npos) << tooLarge->message;
    EXPECT_NE(tooLarge->hint.find("--prediction-budget"), std::string::npos);
    EXPECT_NE(tooLarge->hint.find("--no-grid"), std::string::npos);
}

TEST(InputLimits, WallsFarOutsideThePlanAreLeftToTheValidator) {
    Floor floor = crosses(3);
    floor.walls.push_back(wall(100, {1e308, 1e308}, {-1e308, 0}));
    floor.walls.push_back(wall(101, {0, 0}, {1, std::nan("")}));
    EXPECT_EQ(measureFloor(floor, SIZE_MAX).wallOverlaps, 3u);
}

TEST(InputLimits, SameInputSameOutput) {
    const Building building = oneFloor(crosses(kLimits.maxWallOverlapsPerFloor + 50));
    EXPECT_EQ(checkInputLimits(building), checkInputLimits(building));
}

}  // namespace
}  // namespace libfloor
