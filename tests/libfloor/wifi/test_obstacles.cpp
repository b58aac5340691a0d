// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic_survey.hpp"

#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/obstacle_counts.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

using testing::LayoutOptions;
using testing::makeLayout;

Building oneWall(WallKind kind = WallKind::Wall) {
    Building b = makeLayout({.floors = 2, .width = 20, .depth = 10});
    Wall w;
    w.id = "w";
    w.start = {10, 0};
    w.end = {10, 10};
    w.material = WallMaterial::Brick;
    w.kind = kind;
    w.height = 2.5;
    Door door;
    door.id = "d";
    door.offset = 1.0;
    door.width = 1.0;
    door.height = 2.0;
    w.doors.push_back(door);
    Window window;
    window.id = "win";
    window.offset = 5.0;
    window.width = 2.0;
    window.sill = 1.0;
    window.height = 1.0;
    w.windows.push_back(window);
    b.floors[0].walls.push_back(w);
    return b;
}

TEST(WifiModelKind, NamesRoundTrip) {
    for (WifiModelKind kind : allWifiModelKinds()) {
        EXPECT_EQ(wifiModelKindFromString(toString(kind)), kind);
    }
    EXPECT_EQ(toString(WifiModelKind::LdcPerFloorInside), "ldc-per-floor-inside");
    EXPECT_FALSE(wifiModelKindFromString("oLDC").has_value());
    EXPECT_EQ(obstacleClassFromName("door"), kDoorObstacle);
    EXPECT_EQ(obstacleClassFromName("metallized-glass"), obstacleClassOf(WallMaterial::MetallizedGlass));
    EXPECT_FALSE(obstacleClassFromName("steel").has_value());
}

TEST(WifiEnvironment, CountsWallMaterialDoorAndWindow) {
    const WifiEnvironment env(oneWall());
    const auto brick = obstacleClassOf(WallMaterial::Brick);
    const auto glass = obstacleClassOf(WallMaterial::Glass);
    // Solid part of the wall at phone height.
    ObstacleCounts c = env.countObstacles({5, 4, 1.2}, {15, 4, 1.2});
    EXPECT_EQ(c.walls[brick], 1);
    EXPECT_EQ(c.slabs, 0);
    // Through the door opening (offset 1..2 m along the wall, up to 2 m high): a closed door.
    c = env.countObstacles({5, 1.5, 1.0}, {15, 1.5, 1.0});
    EXPECT_EQ(c.walls[kDoorObstacle], 1);
    EXPECT_EQ(c.walls[brick], 0);
    // Through the window (5..7 m along, 1..2 m high).
    c = env.countObstacles({5, 6, 1.5}, {15, 6, 1.5});
    EXPECT_EQ(c.walls[glass], 1);
    // Below the window sill: the wall itself.
    c = env.countObstacles({5, 6, 0.5}, {15, 6, 0.5});
    EXPECT_EQ(c.walls[brick], 1);
    // Above the wall's 2.5 m height: nothing.
    c = env.countObstacles({5, 4, 2.8}, {15, 4, 2.8});
    EXPECT_EQ(c.walls[brick], 0);
    // Not reaching the wall.
    c = env.countObstacles({5, 4, 1.2}, {9.8, 4, 1.2});
    EXPECT_EQ(c, ObstacleCounts{});
}

TEST(WifiEnvironment, HandrailsAttenuateNothing) {
    const WifiEnvironment env(oneWall(WallKind::Handrail));
    EXPECT_EQ(env.wallCount(), 0u);
    EXPECT_EQ(env.countObstacles({5, 4, 1.2}, {15, 4, 1.2}), ObstacleCounts{});
}

TEST(WifiEnvironment, WallThicknessClosesCorners) {
    Building b = makeLayout({.floors = 1, .width = 20, .depth = 20});
    Wall w;
    w.id = "w";
    w.start = {10, 0};
    w.end = {10, 10};
    w.thickness = 0.4;
    b.floors[0].walls.push_back(w);
    const WifiEnvironment env(b);
    // Passes 0.1 m beyond the wall's end point: inside the half thickness, so it counts.
    EXPECT_EQ(env.countObstacles({5, 10.1, 1}, {15, 10.1, 1}).walls[0], 1);
    EXPECT_EQ(env.countObstacles({5, 10.3, 1}, {15, 10.3, 1}).walls[0], 0);
}

TEST(WifiEnvironment, CountsSlabsOnlyInsideTheFloorArea) {
    Building b = makeLayout({.floors = 3, .width = 20, .depth = 20});
    FloorPolygon atrium;
    atrium.id = "atrium";
    atrium.role = PolygonRole::Remove;
    atrium.points = {{12, 12}, {18, 12}, {18, 18}, {12, 18}};
    b.floors[1].polygons.push_back(atrium);
    const WifiEnvironment env(b);
    // From floor 0 to floor 2 through the slabs of floors 1 and 2.
    EXPECT_EQ(env.countObstacles({5, 5, 1.2}, {5, 5, 7.2}).slabs, 2);
    // Through the atrium of floor 1: only the slab of floor 2.
    EXPECT_EQ(env.countObstacles({15, 15, 1.2}, {15, 15, 7.2}).slabs, 1);
    // Same floor: none.
    EXPECT_EQ(env.countObstacles({5, 5, 1.2}, {15, 5, 2.2}).slabs, 0);
    // From outside the building (x < 0) to floor 2: the line meets slab planes outside the area.
    EXPECT_EQ(env.countObstacles({-30, 5, 1.2}, {-25, 5, 7.2}).slabs, 0);
    // Through the roof from above.
    EXPECT_EQ(env.countObstacles({5, 5, 12.0}, {5, 5, 7.2}).slabs, 1);
    EXPECT_TRUE(env.isInside({5, 5, 4.0}));
    EXPECT_FALSE(env.isInside({15, 15, 4.0}));  // in the atrium of floor 1
    EXPECT_FALSE(env.isInside({25, 5, 1.0}));
    EXPECT_NEAR(env.distanceOutside({25, 5, 1.0}), 5.0, 1e-9);
    EXPECT_NEAR(env.distanceOutside({5, 5, 11.0}), 2.0, 1e-9);
}

TEST(WifiEnvironment, AcceleratedAndNaiveCountsAgreeOnRandomRays) {
    Building b = makeLayout({.floors = 3, .width = 60, .depth = 40, .wallsAcross = 17, .wallsAlong = 9,
                             .outerGlass = true});
    // Diagonal and short walls with openings, so that all directions and classes occur.
    std::mt19937_64 rng(7);
    for (std::size_t f = 0; f < b.floors.size(); ++f) {
        for (int i = 0; i < 150; ++i) {
            Wall w;
            w.id = "extra-" + std::to_string(f) + "-" + std::to_string(i);
            w.start = {testing::uniform(rng, 0, 60), testing::uniform(rng, 0, 40)};
            w.end = w.start + Vec2{testing::uniform(rng, -6, 6), testing::uniform(rng, -6, 6)};
            w.material = static_cast<WallMaterial>(rng() % kWallMaterialCount);
            w.height = testing::uniform(rng, 1.0, 3.0);
            if (i % 3 == 0) {
                Door door;
                door.id = w.id + "-door";
                door.offset = 0.5;
                w.doors.push_back(door);
            }
            if (i % 4 == 0) {
                Window window;
                window.id = w.id + "-window";
                window.offset = 1.5;
                w.windows.push_back(window);
            }
            b.floors[f].walls.push_back(w);
        }
    }
    for (double cell : {0.0, 0.7, 5.0}) {
        const WifiEnvironment env(b, {.gridCellSize = cell});
        int crossings = 0;
        for (int i = 0; i < 20000; ++i) {
            const Vec3 from{testing::uniform(rng, -10, 70), testing::uniform(rng, -10, 50), testing::uniform(rng, -1, 10)};
            Vec3 to{testing::uniform(rng, -10, 70), testing::uniform(rng, -10, 50), testing::uniform(rng, -1, 10)};
            if (i % 5 == 0) to.z = from.z;           // horizontal rays
            if (i % 7 == 0) to.x = from.x;           // axis-parallel in the plan
            if (i % 11 == 0) to.y = from.y;
            if (i % 13 == 0) to = from + Vec3{0.3, 0.2, 0.0};  // short rays inside one cell
            const ObstacleCounts fast = env.countObstacles(from, to);
            const ObstacleCounts naive = env.countObstaclesNaive(from, to);
            ASSERT_EQ(fast, naive) << "ray " << i << " cell size " << cell;
            for (int n : fast.walls) crossings += n;
        }
        EXPECT_GT(crossings, 20000);  // the rays really cross walls
    }
}

// A wall is tested once per ray however many grid cells list it (per-thread stamps): rays of two
// environments of different sizes, interleaved on one thread, still count like the naive loop.
TEST(WifiEnvironment, InterleavedEnvironmentsCountLikeTheNaiveLoop) {
    const Building large = makeLayout({.floors = 2, .width = 60, .depth = 40, .wallsAcross = 20, .wallsAlong = 10});
    const Building small = makeLayout({.floors = 1, .width = 20, .depth = 10, .wallsAcross = 3, .wallsAlong = 1});
    const WifiEnvironment a(large, {.gridCellSize = 0.5});  // long walls listed by many cells
    const WifiEnvironment b(small, {.gridCellSize = 0.5});
    std::mt19937_64 rng(11);
    int crossings = 0;
    for (int i = 0; i < 5000; ++i) {
        const WifiEnvironment& env = i % 2 == 0 ? a : b;
        const Box3& box = env.bounds();
        auto point = [&] {
            return Vec3{testing::uniform(rng, box.min.x, box.max.x), testing::uniform(rng, box.min.y, box.max.y),
                        testing::uniform(rng, box.min.z, box.max.z)};
        };
        const Vec3 from = point();
        const Vec3 to = point();
        const ObstacleCounts fast = env.countObstacles(from, to);
        ASSERT_EQ(fast, env.countObstaclesNaive(from, to)) << "ray " << i;
        for (int n : fast.walls) crossings += n;
    }
    EXPECT_GT(crossings, 10000);
}

TEST(Propagation, LogDistanceWithClampAndAttenuations) {
    const Building b = oneWall();
    const WifiEnvironment env(b);
    PropagationParams p;
    p.position = {5, 4, 1.2};
    p.txPower = -40;
    p.exponent = 2.0;
    p.slabAttenuation = -10;
    p.wallAttenuation[obstacleClassOf(WallMaterial::Brick)] = -6;
    const WifiModelTraits ld = traitsOf(WifiModelKind::Ld);
    const WifiModelTraits ldcw = traitsOf(WifiModelKind::Ldcw);
    EXPECT_NEAR(predictRssi(env, p, ld, {5, 14, 1.2}), -60.0, 1e-9);    // 10 m
    EXPECT_NEAR(predictRssi(env, p, ld, {5, 4.5, 1.2}), -40.0, 1e-9);   // clamped to 1 m
    EXPECT_NEAR(predictRssi(env, p, ld, {5, 4, 1.2}), -40.0, 1e-9);     // at the AP: finite
    EXPECT_NEAR(predictRssi(env, p, ld, {15, 4, 1.2}), -60.0, 1e-9);    // LD ignores the wall
    EXPECT_NEAR(predictRssi(env, p, ldcw, {15, 4, 1.2}), -66.0, 1e-9);  // LDCW does not
    EXPECT_NEAR(predictRssi(env, p, traitsOf(WifiModelKind::Ldc), {5, 4, 4.2}), -40 - 20 * std::log10(3.0) - 10, 1e-9);
}

TEST(Propagation, CompileReportsUnusableEntries) {
    Building b = oneWall();
    AccessPoint ap;
    ap.id = "ap-x";
    WifiModelParams entry;
    entry.model = "ldcw";
    entry.position = Vec3{1, 1, 2};
    entry.floor = "F0";
    entry.wallAttenuation["steel"] = -5;
    ap.models.push_back(entry);
    b.accessPoints.push_back(ap);
    const WifiEnvironment env(b);
    std::vector<Diagnostic> diagnostics;
    EXPECT_FALSE(compileAccessPointModel(env, b, 0, WifiModelKind::Ldcw, diagnostics).has_value());
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].elementId, "ap-x");
    EXPECT_NE(diagnostics[0].message.find("steel"), std::string::npos);
    EXPECT_NE(diagnostics[0].pointer.find("/models/0"), std::string::npos);
    diagnostics.clear();
    EXPECT_FALSE(compileAccessPointModel(env, b, 0, WifiModelKind::Ld, diagnostics).has_value());
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].code, "wifi-model-missing");
}

}  // namespace
}  // namespace libfloor
