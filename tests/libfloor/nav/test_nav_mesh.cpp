// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/nav_mesh_statistics.hpp>
#include <libfloor/nav/nav_mesh_svg.hpp>

#include <libfloor_rt/nav_mesh_locator.hpp>

#include "nav_test_buildings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <set>

namespace libfloor {
namespace {

// Triangles reachable from `start` over shared edges (elevators not included).
std::vector<bool> reachable(const NavMesh& mesh, std::uint32_t start) {
    std::vector<bool> seen(mesh.triangles.size(), false);
    std::vector<std::uint32_t> queue{start};
    seen[start] = true;
    for (std::size_t head = 0; head < queue.size(); ++head)
        for (std::int32_t n : mesh.triangles[queue[head]].neighbour)
            if (n >= 0 && !seen[static_cast<std::size_t>(n)]) {
                seen[static_cast<std::size_t>(n)] = true;
                queue.push_back(static_cast<std::uint32_t>(n));
            }
    return seen;
}

std::optional<std::uint32_t> triangleAt(const NavMesh& mesh, double x, double y, double z) {
    rt::NavMeshLocator locator(mesh.view());
    const auto location = locator.locate({x, y, z});
    if (!location) return std::nullopt;
    return location->triangle;
}

std::size_t floorOf(const NavMesh& mesh, const std::string& id) {
    return static_cast<std::size_t>(std::find(mesh.floorIds.begin(), mesh.floorIds.end(), id) - mesh.floorIds.begin());
}

NavMesh meshOf(const Building& building, const NavMeshOptions& options = {}) {
    return buildNavMesh(building, computeWalkableSurface(building), options);
}

TEST(NavMesh, RoomWithDoorReachableRoomWithoutNot) {
    const NavMesh open = meshOf(test::twoRoomBuilding(0.8));
    const auto west = triangleAt(open, 2.5, 3.0, 0.0);
    const auto east = triangleAt(open, 6.5, 2.0, 0.0);
    const auto closet = triangleAt(open, 9.0, 5.0, 0.0);
    ASSERT_TRUE(west && east && closet);
    const auto seen = reachable(open, *west);
    EXPECT_TRUE(seen[*east]);
    EXPECT_FALSE(seen[*closet]);

    const NavMesh closed = meshOf(test::twoRoomBuilding(0.6));
    const auto west2 = triangleAt(closed, 2.5, 3.0, 0.0);
    const auto east2 = triangleAt(closed, 6.5, 2.0, 0.0);
    ASSERT_TRUE(west2 && east2);
    EXPECT_FALSE(reachable(closed, *west2)[*east2]);
}

TEST(NavMesh, OfficeEveryRoomWithADoorIsReachableFromTheCorridor) {
    const Building building = test::loadSample("samples/office/office.floorplan.json");
    ASSERT_EQ(building.floors.size(), 2u);
    const NavMesh mesh = meshOf(building);
    const auto corridor = triangleAt(mesh, 12.0, 7.5, 0.0);
    ASSERT_TRUE(corridor);
    const auto seen = reachable(mesh, *corridor);
    int rooms = 0;
    for (const Floor& floor : building.floors)
        for (const Room& room : floor.rooms) {
            if (!room.walkable) continue;
            // A point in the room, away from the stair and the corners.
            double cx = 0, cy = 0;
            for (Vec2 p : room.points) {
                cx += p.x / static_cast<double>(room.points.size());
                cy += p.y / static_cast<double>(room.points.size());
            }
            if (room.id.ends_with("room-10")) cy = 9.5;  // the stair runs through its middle
            const auto t = triangleAt(mesh, cx, cy, floor.elevation);
            ASSERT_TRUE(t) << room.id;
            EXPECT_TRUE(seen[*t]) << room.id << " is not reachable from the ground-floor corridor";
            ++rooms;
        }
    EXPECT_EQ(rooms, 24);
    // The closed non-walkable room has no triangles at all.
    EXPECT_FALSE(triangleAt(mesh, 26.4, 13.0, 0.0));
}

TEST(NavMesh, StairsAndElevatorsJoinExactlyTheirFloors) {
    const Building building = test::twoStoreyBuilding();
    const NavMesh mesh = meshOf(building);
    const std::size_t g = floorOf(mesh, "G"), u = floorOf(mesh, "U");
    // Stair triangles neighbour floor triangles of G (bottom) and U (top), nothing else.
    std::set<std::pair<std::size_t, std::uint8_t>> touched;
    for (const rt::NavTriangle& t : mesh.triangles) {
        if (mesh.elementIds[t.element] != "stair") continue;
        EXPECT_EQ(t.floor, g);
        for (std::int32_t n : t.neighbour)
            if (n >= 0) {
                const rt::NavTriangle& other = mesh.triangles[static_cast<std::size_t>(n)];
                if (mesh.elementIds[other.element] != "stair") touched.insert({other.floor, other.surfaceClass});
            }
    }
    EXPECT_TRUE(touched.count({g, static_cast<std::uint8_t>(SurfaceClass::Floor)}));
    EXPECT_TRUE(touched.count({u, static_cast<std::uint8_t>(SurfaceClass::Floor)}));
    for (const auto& [floor, cls] : touched) EXPECT_TRUE(floor == g || floor == u);
    // Walking: the upper floor is reachable from the lower one only through the stair.
    const auto start = triangleAt(mesh, 2.5, 1.0, 0.0);
    const auto upstairs = triangleAt(mesh, 2.5, 1.0, 3.0);
    ASSERT_TRUE(start && upstairs);
    EXPECT_TRUE(reachable(mesh, *start)[*upstairs]);
    // The elevator: one stop per floor served, in floor order, cabin triangles of its own class.
    ASSERT_EQ(mesh.elevatorStops.size(), 2u);
    EXPECT_EQ(mesh.elementIds[mesh.elevatorStops[0].element], "lift");
    EXPECT_EQ(mesh.elevatorStops[0].floor, g);
    EXPECT_EQ(mesh.elevatorStops[1].floor, u);
    EXPECT_EQ(mesh.elevatorStops[0].order, 0);
    EXPECT_EQ(mesh.elevatorStops[1].order, 1);
    for (const rt::NavElevatorStop& stop : mesh.elevatorStops) {
        ASSERT_GT(stop.cabinCount, 0u);
        for (std::uint32_t k = 0; k < stop.cabinCount; ++k) {
            const rt::NavTriangle& t = mesh.triangles[mesh.cabinTriangles[stop.firstCabin + k]];
            EXPECT_EQ(t.surfaceClass, static_cast<std::uint8_t>(SurfaceClass::Elevator));
            EXPECT_EQ(t.floor, stop.floor);
        }
    }
    // Without the stair, the floors are apart.
    Building noStair = building;
    noStair.stairs.clear();
    const NavMesh apart = meshOf(noStair);
    const auto s2 = triangleAt(apart, 2.5, 1.0, 0.0);
    const auto u2 = triangleAt(apart, 2.5, 1.0, 3.0);
    ASSERT_TRUE(s2 && u2);
    EXPECT_FALSE(reachable(apart, *s2)[*u2]);
}

TEST(NavMesh, AdjacencyIsEdgeToEdgeAcrossFloors) {
    for (const Building& building : {test::twoStoreyBuilding(), test::loadSample("samples/office/office.floorplan.json"),
                                     test::loadSample("samples/museum/museum.floorplan.json")}) {
        ASSERT_FALSE(building.floors.empty());
        const NavMesh mesh = meshOf(building);
        std::size_t crossFloor = 0;
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
            for (int i = 0; i < 3; ++i) {
                const std::int32_t n = mesh.triangles[t].neighbour[i];
                if (n < 0) continue;
                const rt::NavTriangle& other = mesh.triangles[static_cast<std::size_t>(n)];
                const std::uint32_t a = mesh.triangles[t].v[i], b = mesh.triangles[t].v[(i + 1) % 3];
                bool back = false;
                for (int j = 0; j < 3; ++j)
                    if (other.neighbour[j] == static_cast<std::int32_t>(t)) {
                        EXPECT_EQ(other.v[j], b);
                        EXPECT_EQ(other.v[(j + 1) % 3], a);
                        back = true;
                    }
                EXPECT_TRUE(back);
                if (other.floor != mesh.triangles[t].floor) ++crossFloor;
            }
        EXPECT_GT(crossFloor, 0u) << building.id << ": no stair joins two floors";
        // No T-junctions: no vertex lies inside a boundary edge at the same height.
        for (const rt::NavTriangle& t : mesh.triangles)
            for (int i = 0; i < 3; ++i) {
                if (t.neighbour[i] >= 0) continue;
                const rt::NavVertex& a = mesh.vertices[t.v[i]];
                const rt::NavVertex& b = mesh.vertices[t.v[(i + 1) % 3]];
                for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
                    const rt::NavVertex& p = mesh.vertices[v];
                    if (v == t.v[i] || v == t.v[(i + 1) % 3]) continue;
                    const double dx = b.x - a.x, dy = b.y - a.y;
                    const double len2 = dx * dx + dy * dy;
                    const double s = ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2;
                    if (s <= 1e-4 || s >= 1 - 1e-4) continue;
                    const double off = std::abs(dx * (p.y - a.y) - dy * (p.x - a.x)) / std::sqrt(len2);
                    const double z = a.z + s * (b.z - a.z);
                    EXPECT_FALSE(off < 1e-4 && std::abs(p.z - z) < 1e-3)
                        << building.id << ": vertex " << v << " at " << p.x << "," << p.y << "," << p.z << " splits a boundary edge";
                }
            }
    }
}

TEST(NavMesh, AngleAndEdgeLengthBounds) {
    NavMeshOptions options;
    options.maxEdgeLength = 1.5;
    for (const Building& building : {test::twoStoreyBuilding(), test::loadSample("samples/office/office.floorplan.json"),
                                     test::loadSample("samples/museum/museum.floorplan.json")}) {
        const NavMesh mesh = meshOf(building, options);
        ASSERT_GT(mesh.triangles.size(), 0u);
        const double bound = std::asin(std::sqrt(0.125)) * 180.0 / std::numbers::pi;  // 20.70°
        const std::set<std::uint32_t> excepted(mesh.smallAngleTriangles.begin(), mesh.smallAngleTriangles.end());
        std::size_t small = 0;
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const double angle = smallestAngleDegrees(mesh, t);
            if (angle < bound - 0.01) {
                ++small;
                EXPECT_TRUE(excepted.count(t)) << building.id << ": triangle " << t << " has a " << angle << "° angle";
            }
            for (int i = 0; i < 3; ++i) {
                const rt::NavVertex& a = mesh.vertices[mesh.triangles[t].v[i]];
                const rt::NavVertex& b = mesh.vertices[mesh.triangles[t].v[(i + 1) % 3]];
                EXPECT_LE(std::hypot(a.x - b.x, a.y - b.y), options.maxEdgeLength + 1e-3);
            }
        }
        // The exceptions are few: they sit at the acute corners of the input.
        EXPECT_LE(small, mesh.triangles.size() / 20) << building.id;
        std::printf("%s: %zu triangles, %zu below %.1f° at small input angles\n", building.id.c_str(), mesh.triangles.size(),
                    small, bound);
    }
}

TEST(NavMesh, AcuteInputCornerIsADocumentedException) {
    // A floor shaped like a narrow wedge: its 10° tip cannot be meshed with 20.7° angles.
    Building building;
    building.id = "wedge";
    Floor floor;
    floor.id = "W";
    floor.polygons.push_back({"wedge", "", PolygonRole::Add, false, {{0, 0}, {10, 0}, {10, 10 * std::tan(10 * std::numbers::pi / 180)}}});
    building.floors.push_back(floor);
    WalkableSurfaceOptions noClearance;
    noClearance.clearance = 0.0;
    const NavMesh mesh = buildNavMesh(building, computeWalkableSurface(building, noClearance));
    ASSERT_GT(mesh.triangles.size(), 0u);
    bool tipFound = false;
    for (std::uint32_t t : mesh.smallAngleTriangles) {
        EXPECT_LT(smallestAngleDegrees(mesh, t), 20.7);
        for (std::uint32_t v : mesh.triangles[t].v)
            if (std::abs(mesh.vertices[v].x) < 1e-6 && std::abs(mesh.vertices[v].y) < 1e-6) tipFound = true;
    }
    EXPECT_TRUE(tipFound);
}

TEST(NavMesh, TwoRunsGiveIdenticalMeshes) {
    const Building building = test::loadSample("samples/office/office.floorplan.json");
    const NavMesh a = meshOf(building);
    const NavMesh b = meshOf(building);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(rt::NavVertex)), 0);
    EXPECT_EQ(std::memcmp(a.triangles.data(), b.triangles.data(), a.triangles.size() * sizeof(rt::NavTriangle)), 0);
    EXPECT_EQ(a.elementIds, b.elementIds);
    EXPECT_EQ(renderNavMeshSvg(a, "F0"), renderNavMeshSvg(b, "F0"));
}

TEST(NavMesh, ClassesElementsHeightsAndArea) {
    const Building building = test::twoStoreyBuilding();
    const WalkableSurface surface = computeWalkableSurface(building);
    const NavMesh mesh = buildNavMesh(building, surface);
    double regionArea = 0.0;
    for (const SurfaceRegion& r : surface.regions) {
        regionArea += test::ringArea(r.area.outer);
        for (const auto& h : r.area.holes) regionArea += test::ringArea(h);  // clockwise: negative
    }
    double planArea = 0.0;
    for (const rt::NavTriangle& t : mesh.triangles) {
        const rt::NavVertex& a = mesh.vertices[t.v[0]];
        const rt::NavVertex& b = mesh.vertices[t.v[1]];
        const rt::NavVertex& c = mesh.vertices[t.v[2]];
        planArea += ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2.0;
        EXPECT_GT(t.area, 0.0f);
        const auto cls = static_cast<SurfaceClass>(t.surfaceClass);
        const double zMin = std::min({a.z, b.z, c.z}), zMax = std::max({a.z, b.z, c.z});
        if (cls == SurfaceClass::Stair) {
            EXPECT_EQ(mesh.elementIds[t.element], "stair");
            EXPECT_GE(zMin, -1e-4);
            EXPECT_LE(zMax, 3.0 + 1e-4);
        } else if (cls == SurfaceClass::Landing) {
            EXPECT_NEAR(zMin, 1.5, 1e-4);
            EXPECT_NEAR(zMax, 1.5, 1e-4);
        } else {
            EXPECT_NEAR(zMin, zMax, 1e-6);
            EXPECT_NEAR(zMin, t.floor == 0 ? 0.0 : 3.0, 1e-6);
        }
        if (cls == SurfaceClass::Stair || cls == SurfaceClass::Landing) EXPECT_TRUE(t.flags & rt::kNavNoWheelchair);
    }
    EXPECT_NEAR(planArea, regionArea, 1e-3 * regionArea);
    const NavMeshStatistics statistics = computeNavMeshStatistics(mesh);
    EXPECT_EQ(statistics.triangles, mesh.triangles.size());
    std::size_t rowTriangles = 0;
    for (const NavMeshStatisticsRow& row : statistics.rows) rowTriangles += row.triangles;
    EXPECT_EQ(rowTriangles, mesh.triangles.size());
    EXPECT_GE(statistics.bytes, mesh.triangles.size() * 36 + mesh.vertices.size() * 12);
}

TEST(NavMesh, SvgShowsClassesAndElevatorLinks) {
    const NavMesh mesh = meshOf(test::twoStoreyBuilding());
    const std::string svg = renderNavMeshSvg(mesh, "G");
    EXPECT_NE(svg.find("#f2a65a"), std::string::npos);  // stair
    EXPECT_NE(svg.find("#7cc47f"), std::string::npos);  // door
    EXPECT_NE(svg.find("lift ↕ G U"), std::string::npos);
    EXPECT_EQ(renderNavMeshSvg(mesh, "nowhere").find("<polygon"), std::string::npos);
    // Pictures of the samples for a human look (build/.../nav-mesh-*.svg).
    for (const char* sample : {"office", "museum"}) {
        const Building building = test::loadSample(std::string("samples/") + sample + "/" + sample + ".floorplan.json");
        const NavMesh m = meshOf(building);
        for (const std::string& floorId : m.floorIds) {
            std::ofstream(std::string(FLOOR_BINARY_DIR) + "/nav-mesh-" + sample + "-" + floorId + ".svg") << renderNavMeshSvg(m, floorId);
        }
    }
}

}  // namespace
}  // namespace libfloor
