// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/model/ids.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <stdexcept>
#include <tuple>

namespace libfloor {
namespace {

GeneratorOptions smallOptions() {
    GeneratorOptions options;
    options.floors = 3;
    options.width = 60.0;
    options.depth = 30.0;
    options.accessPoints = 12;
    options.seed = 3;
    return options;
}

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    return distance(p, a + ab * t);
}

std::size_t totalWalls(const Building& b) {
    std::size_t n = 0;
    for (const Floor& f : b.floors) n += f.walls.size();
    return n;
}

TEST(BuildingGenerator, SameSeedGivesTheSameBuildingAnotherSeedAnother) {
    const GeneratorOptions options = smallOptions();
    const Building a = generateBuilding(options);
    EXPECT_EQ(a, generateBuilding(options));
    GeneratorOptions other = options;
    other.seed = 4;
    const Building c = generateBuilding(other);
    EXPECT_NE(a, c);
    EXPECT_NE(a.floors[0].walls, c.floors[0].walls);
    EXPECT_NE(a.accessPoints, c.accessPoints);
}

TEST(BuildingGenerator, CountsScaleWithTheOptions) {
    GeneratorOptions options = smallOptions();
    const Building small = generateBuilding(options);
    ASSERT_EQ(small.floors.size(), 3u);
    EXPECT_EQ(small.stairs.size(), 2u);
    ASSERT_EQ(small.elevators.size(), 1u);
    EXPECT_EQ(small.elevators[0].floors, (std::vector<std::string>{"F0", "F1", "F2"}));
    EXPECT_EQ(small.accessPoints.size(), 12u);

    options.floors = 6;
    options.width = 120.0;
    options.depth = 60.0;
    options.accessPoints = 40;
    const Building big = generateBuilding(options);
    EXPECT_EQ(big.floors.size(), 6u);
    EXPECT_EQ(big.stairs.size(), 5u);
    EXPECT_EQ(big.elevators[0].floors.size(), 6u);
    EXPECT_EQ(big.accessPoints.size(), 40u);
    // Twice the floor area per floor and twice the floors: about four times the walls.
    EXPECT_GT(totalWalls(big), 3 * totalWalls(small));
    EXPECT_GT(big.floors[0].rooms.size(), small.floors[0].rooms.size());

    options.floors = 1;
    const Building single = generateBuilding(options);
    EXPECT_TRUE(single.stairs.empty());
    EXPECT_TRUE(single.elevators.empty());  // an elevator must serve two floors
}

TEST(BuildingGenerator, EveryFloorHasTheOfficeFeatures) {
    const Building b = generateBuilding(smallOptions());
    std::set<DoorKind> doorKinds;
    for (std::size_t f = 0; f < b.floors.size(); ++f) {
        const Floor& floor = b.floors[f];
        EXPECT_DOUBLE_EQ(floor.elevation, 3.5 * static_cast<double>(f));
        std::set<std::string> categories;
        std::set<WallMaterial> materials;
        std::size_t windows = 0;
        for (const Room& room : floor.rooms) categories.insert(room.category);
        for (const Wall& wall : floor.walls) {
            materials.insert(wall.material);
            windows += wall.windows.size();
            for (const Door& door : wall.doors) doorKinds.insert(door.kind);
        }
        EXPECT_TRUE(categories.count("office")) << floor.id;
        EXPECT_TRUE(categories.count("toilet")) << floor.id;
        EXPECT_TRUE(categories.count("kitchen")) << floor.id;
        EXPECT_TRUE(categories.count("corridor")) << floor.id;
        EXPECT_TRUE(materials.count(WallMaterial::Concrete)) << floor.id;
        EXPECT_TRUE(materials.count(WallMaterial::Drywall)) << floor.id;
        EXPECT_GT(windows, 8u) << floor.id;
        EXPECT_GE(floor.pois.size(), 3u) << floor.id;
        const std::size_t removes = static_cast<std::size_t>(std::count_if(
            floor.polygons.begin(), floor.polygons.end(),
            [](const FloorPolygon& p) { return p.role == PolygonRole::Remove; }));
        EXPECT_EQ(removes, f == 0 ? 0u : 1u) << floor.id;  // the stairwell opening from below
    }
    EXPECT_TRUE(doorKinds.count(DoorKind::Swing));
    EXPECT_TRUE(doorKinds.count(DoorKind::Sliding));
    EXPECT_TRUE(doorKinds.count(DoorKind::DoubleSwing));
    bool restricted = false;
    for (const Room& room : b.floors[0].rooms) restricted = restricted || room.access.restricted;
    EXPECT_TRUE(restricted);
}

TEST(BuildingGenerator, StairsAreThreeChainedQuadsReachingTheUpperFloor) {
    const Building b = generateBuilding(smallOptions());
    for (const Stair& stair : b.stairs) {
        ASSERT_EQ(stair.quads.size(), 3u) << stair.id;
        const double rise = findFloor(b, stair.upperFloor)->elevation - findFloor(b, stair.lowerFloor)->elevation;
        EXPECT_DOUBLE_EQ(stair.quads.front().start.z, 0.0);
        EXPECT_DOUBLE_EQ(stair.quads[0].end.z, rise / 2.0);
        EXPECT_DOUBLE_EQ(stair.quads[1].start.z, stair.quads[1].end.z) << "the landing is flat";
        EXPECT_DOUBLE_EQ(stair.quads.back().end.z, rise);
        for (std::size_t q = 1; q < stair.quads.size(); ++q) EXPECT_EQ(stair.quads[q].start, stair.quads[q - 1].end);
        // The arrival lies on the edge of the upper floor's opening, not inside it.
        const Floor* upper = findFloor(b, stair.upperFloor);
        ASSERT_NE(upper, nullptr);
        bool hasOpening = false;
        for (const FloorPolygon& p : upper->polygons) {
            if (p.role != PolygonRole::Remove) continue;
            hasOpening = true;
            const Vec2 end = xy(stair.quads.back().end);
            const Vec2 start = xy(stair.quads.front().start);
            EXPECT_TRUE(std::abs(end.x - p.points[0].x) < 1e-9 || std::abs(end.x - p.points[1].x) < 1e-9);
            EXPECT_GT(end.y, p.points[0].y);
            EXPECT_LT(end.y, p.points[2].y);
            EXPECT_TRUE(std::abs(start.x - p.points[0].x) < 1e-9 || std::abs(start.x - p.points[1].x) < 1e-9);
        }
        EXPECT_TRUE(hasOpening) << stair.upperFloor;
    }
}

TEST(BuildingGenerator, DoorsAndWindowsLieInsideTheirWallsAndNeverOverlap) {
    const Building b = generateBuilding(smallOptions());
    std::size_t doors = 0;
    for (const Floor& floor : b.floors) {
        for (const Wall& wall : floor.walls) {
            const double length = distance(wall.start, wall.end);
            std::vector<std::pair<double, double>> openings;
            for (const Door& door : wall.doors) {
                ++doors;
                EXPECT_GE(door.offset, 0.0) << door.id;
                EXPECT_LE(door.offset + door.width, length) << door.id;
                openings.emplace_back(door.offset, door.offset + door.width);
            }
            for (const Window& window : wall.windows) {
                EXPECT_GE(window.offset, 0.0) << window.id;
                EXPECT_LE(window.offset + window.width, length) << window.id;
                EXPECT_GT(window.width, 0.3) << window.id;
                openings.emplace_back(window.offset, window.offset + window.width);
            }
            std::sort(openings.begin(), openings.end());
            for (std::size_t i = 1; i < openings.size(); ++i) {
                EXPECT_LE(openings[i - 1].second, openings[i].first) << "overlapping openings on " << wall.id;
            }
        }
    }
    EXPECT_GT(doors, 30u);
}

TEST(BuildingGenerator, WallEndsAreCornersOrTJunctions) {
    const Building b = generateBuilding(smallOptions());
    for (const Floor& floor : b.floors) {
        for (const Wall& wall : floor.walls) {
            for (const Vec2 end : {wall.start, wall.end}) {
                bool joined = false;
                for (const Wall& other : floor.walls) {
                    if (&other == &wall) continue;
                    const bool corner = distance(end, other.start) < 1e-9 || distance(end, other.end) < 1e-9;
                    const bool tee = distanceToSegment(end, other.start, other.end) < 1e-9;
                    joined = joined || corner || tee;
                }
                EXPECT_TRUE(joined) << wall.id << " has a loose end";
            }
        }
    }
}

TEST(BuildingGenerator, IdsAreUniqueAndBssidsWellFormed) {
    const Building b = generateBuilding(smallOptions());
    std::set<std::string> ids;
    std::size_t count = 0;
    forEachElementId(b, [&](const std::string& id, const std::string&) {
        ++count;
        EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
    });
    EXPECT_GT(count, 200u);
    EXPECT_TRUE(ids.count("F1-wall-17"));
    const std::regex bssidPattern("^[0-9a-f]{2}(:[0-9a-f]{2}){5}$");
    std::set<std::string> bssids;
    std::size_t dualBand = 0;
    for (const AccessPoint& ap : b.accessPoints) {
        ASSERT_TRUE(ap.position.has_value()) << ap.id;
        EXPECT_NE(findFloor(b, ap.floor), nullptr) << ap.id;
        EXPECT_GT(ap.position->z, 0.0);
        EXPECT_LT(ap.position->z, findFloor(b, ap.floor)->height);
        if (ap.bssids.size() == 2) ++dualBand;
        for (const std::string& bssid : ap.bssids) {
            EXPECT_TRUE(std::regex_match(bssid, bssidPattern)) << bssid;
            EXPECT_TRUE(bssids.insert(bssid).second) << "duplicate BSSID " << bssid;
        }
    }
    EXPECT_GT(dualBand, 0u);
    EXPECT_LT(dualBand, b.accessPoints.size());
}

TEST(BuildingGenerator, UnknownPositionsLeaveOnlyBssids) {
    GeneratorOptions options = smallOptions();
    options.knownApPositions = false;
    const Building b = generateBuilding(options);
    ASSERT_EQ(b.accessPoints.size(), 12u);
    for (const AccessPoint& ap : b.accessPoints) {
        EXPECT_FALSE(ap.position.has_value()) << ap.id;
        EXPECT_TRUE(ap.floor.empty()) << ap.id;
        EXPECT_FALSE(ap.bssids.empty()) << ap.id;
    }
}

TEST(BuildingGenerator, RefusesOptionsItCannotBuild) {
    auto refused = [](auto change) {
        GeneratorOptions options = smallOptions();
        change(options);
        EXPECT_THROW(generateBuilding(options), std::invalid_argument);
    };
    refused([](GeneratorOptions& o) { o.floors = 0; });
    refused([](GeneratorOptions& o) { o.width = 10.0; });
    refused([](GeneratorOptions& o) { o.depth = 5.0; });
    refused([](GeneratorOptions& o) { o.depth = std::nan(""); });
    refused([](GeneratorOptions& o) { o.accessPoints = -1; });
    refused([](GeneratorOptions& o) { o.floorHeight = 1.0; });
    try {
        GeneratorOptions options = smallOptions();
        options.width = 10.0;
        generateBuilding(options);
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("width"), std::string::npos) << error.what();
    }
}

// leastDoorsPerFloor is what mapcompiler generate refuses by before generating: it must never
// exceed a floor's real count, and stay within a factor 2 of it so that it refuses early.
TEST(BuildingGenerator, LeastDoorsPerFloorIsALowerBoundOfEveryFloor) {
    for (const auto& [width, depth, seed] : {std::tuple{34.5, 12.0, 1}, std::tuple{60.0, 30.0, 3}, std::tuple{100.0, 60.0, 7},
                                             std::tuple{150.0, 130.0, 1}, std::tuple{200.0, 200.0, 2}, std::tuple{37.0, 91.0, 11}}) {
        GeneratorOptions options;
        options.floors = 3;
        options.width = width;
        options.depth = depth;
        options.accessPoints = 0;
        options.seed = static_cast<std::uint64_t>(seed);
        const std::size_t least = leastDoorsPerFloor(options);
        const Building building = generateBuilding(options);
        for (const Floor& floor : building.floors) {
            std::size_t doors = 0;
            for (const Wall& wall : floor.walls) doors += wall.doors.size();
            EXPECT_LE(least, doors) << width << " x " << depth << " floor " << floor.id;
            EXPECT_GE(2 * least, doors) << width << " x " << depth << " floor " << floor.id;
        }
    }
    GeneratorOptions refused;
    refused.width = 10.0;
    EXPECT_EQ(leastDoorsPerFloor(refused), 0u);
}

// Speed is measured by benchmarks, not here: this checks the default large building's shape.
TEST(BuildingGenerator, HundredByHundredFiveFloors) {
    GeneratorOptions options;  // 5 floors, 100 x 100 m, 50 APs
    const Building b = generateBuilding(options);
    EXPECT_EQ(b.floors.size(), 5u);
    EXPECT_EQ(b.accessPoints.size(), 50u);
    EXPECT_GT(totalWalls(b), 1000u);
}

}  // namespace
}  // namespace libfloor
