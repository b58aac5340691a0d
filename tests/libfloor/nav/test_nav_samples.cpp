// SPDX-License-Identifier: GPL-3.0-or-later
// Connectivity of the navigation mesh and grid of both samples and of a generated building:
// stairs, ramps and elevators join exactly the floors they serve, every walkable room is reached,
// and two runs give the same bytes.
#include <libfloor/bundle/nav_grid_chunk.hpp>
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_mesh.hpp>

#include <libfloor_rt/nav_mesh_locator.hpp>

#include "nav_test_buildings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace libfloor {
namespace {

struct Sample {
    std::string name;
    Building building;
    WalkableSurface surface;
    NavMesh mesh;
    NavGrid grid;
};

Sample build(const std::string& name) {
    Sample s;
    s.name = name;
    if (name == "generated") {
        // A small generated building: stairwells cut out of the upper floors, an elevator
        // serving every floor, thousands of computed coordinates.
        GeneratorOptions options;
        options.floors = 3;
        options.width = 60.0;
        options.depth = 40.0;
        options.accessPoints = 5;
        s.building = generateBuilding(options);
    } else {
        s.building = test::loadSample("samples/" + name + "/" + name + ".floorplan.json");
    }
    s.surface = computeWalkableSurface(s.building);
    s.mesh = buildNavMesh(s.building, s.surface);
    s.grid = buildNavGrid(s.building, s.surface);
    return s;
}

const std::vector<Sample>& samples() {
    static const std::vector<Sample> all{build("office"), build("museum"), build("generated")};
    return all;
}

// Heights compared in whole centimetres: the records store float.
long centimetres(double z) { return std::lround(z * 100.0); }

using FloorLevel = std::pair<std::string, long>;  // floor id, height in cm

std::set<FloorLevel> servedLevels(const Building& building, const std::vector<std::string>& floorIds) {
    std::set<FloorLevel> levels;
    for (const std::string& id : floorIds)
        if (const Floor* floor = findFloor(building, id)) levels.insert({id, centimetres(floor->elevation)});
    return levels;
}

// Mesh triangles reachable over shared edges and elevator links.
std::vector<bool> reachableInMesh(const NavMesh& mesh, std::uint32_t start) {
    std::vector<std::vector<std::uint32_t>> links(mesh.triangles.size());
    for (std::size_t a = 0; a < mesh.elevatorStops.size(); ++a)
        for (std::size_t b = 0; b < mesh.elevatorStops.size(); ++b) {
            const rt::NavElevatorStop& from = mesh.elevatorStops[a];
            const rt::NavElevatorStop& to = mesh.elevatorStops[b];
            if (a == b || from.element != to.element || to.cabinCount == 0) continue;
            for (std::uint32_t k = 0; k < from.cabinCount; ++k)
                links[mesh.cabinTriangles[from.firstCabin + k]].push_back(mesh.cabinTriangles[to.firstCabin]);
        }
    std::vector<bool> seen(mesh.triangles.size(), false);
    std::vector<std::uint32_t> queue{start};
    seen[start] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::uint32_t t = queue[head];
        std::vector<std::uint32_t> next = links[t];
        for (std::int32_t n : mesh.triangles[t].neighbour)
            if (n >= 0) next.push_back(static_cast<std::uint32_t>(n));
        for (std::uint32_t n : next)
            if (!seen[n]) {
                seen[n] = true;
                queue.push_back(n);
            }
    }
    return seen;
}

TEST(NavSamples, MeshStairsAndRampsJoinExactlyTheirTwoFloors) {
    for (const Sample& s : samples()) {
        ASSERT_FALSE(s.building.floors.empty()) << s.name;
        for (const Stair& stair : s.building.stairs) {
            std::set<FloorLevel> reached;
            std::size_t stairTriangles = 0;
            for (const rt::NavTriangle& t : s.mesh.triangles) {
                if (s.mesh.elementIds[t.element] != stair.id) continue;
                ++stairTriangles;
                for (std::int32_t n : t.neighbour) {
                    if (n < 0) continue;
                    const rt::NavTriangle& other = s.mesh.triangles[static_cast<std::size_t>(n)];
                    if (s.mesh.elementIds[other.element] == stair.id) continue;
                    reached.insert({s.mesh.floorIds[other.floor], centimetres(s.mesh.vertices[other.v[0]].z)});
                }
            }
            EXPECT_GT(stairTriangles, 0u) << s.name << " " << stair.id;
            EXPECT_EQ(reached, servedLevels(s.building, {stair.lowerFloor, stair.upperFloor})) << s.name << " " << stair.id;
        }
    }
}

TEST(NavSamples, MeshElevatorCabinsJoinTheFloorsTheyServeAndNoOther) {
    for (const Sample& s : samples()) {
        ASSERT_FALSE(s.building.elevators.empty()) << s.name;
        for (const Elevator& elevator : s.building.elevators) {
            std::set<FloorLevel> stops, joined;
            for (const rt::NavElevatorStop& stop : s.mesh.elevatorStops) {
                if (s.mesh.elementIds[stop.element] != elevator.id) continue;
                stops.insert({s.mesh.floorIds[stop.floor], centimetres(s.mesh.vertices[s.mesh.triangles[s.mesh.cabinTriangles[stop.firstCabin]].v[0]].z)});
                for (std::uint32_t k = 0; k < stop.cabinCount; ++k) {
                    const rt::NavTriangle& cabin = s.mesh.triangles[s.mesh.cabinTriangles[stop.firstCabin + k]];
                    for (std::int32_t n : cabin.neighbour) {
                        if (n < 0) continue;
                        const rt::NavTriangle& other = s.mesh.triangles[static_cast<std::size_t>(n)];
                        if (s.mesh.elementIds[other.element] == elevator.id) continue;
                        EXPECT_EQ(other.floor, stop.floor) << s.name << " " << elevator.id;
                        joined.insert({s.mesh.floorIds[other.floor], centimetres(s.mesh.vertices[other.v[0]].z)});
                    }
                }
            }
            const std::set<FloorLevel> served = servedLevels(s.building, elevator.floors);
            EXPECT_EQ(stops, served) << s.name << " " << elevator.id << ": one stop per floor served";
            // Every stop's cabin shares an edge with the ground (or a door) of its floor.
            EXPECT_EQ(joined, served) << s.name << " " << elevator.id << ": a cabin is cut off from its floor";
        }
    }
}

TEST(NavSamples, MeshEveryWalkableRoomIsReachedFromTheFirstFloor) {
    for (const Sample& s : samples()) {
        const rt::NavMeshLocator locator(s.mesh.view());
        // Start in the middle of the first walkable room of the first floor.
        const Floor& first = s.building.floors.front();
        std::optional<std::uint32_t> start;
        for (const Room& room : first.rooms)
            if (room.walkable && !start)
                for (double x = 0.2; x < 1.0 && !start; x += 0.1) {
                    Vec2 c{0, 0};
                    for (Vec2 p : room.points) c = c + p * (1.0 / static_cast<double>(room.points.size()));
                    if (auto l = locator.locate({c.x + x, c.y, first.elevation})) start = l->triangle;
                }
        ASSERT_TRUE(start) << s.name;
        const std::vector<bool> seen = reachableInMesh(s.mesh, *start);
        // Every triangle that lies in a walkable room is reached: with stairs and elevators, the
        // samples are one piece.
        std::size_t unreached = 0;
        for (std::uint32_t t = 0; t < s.mesh.triangles.size(); ++t)
            if (!seen[t]) {
                ++unreached;
                const rt::NavVertex& v = s.mesh.vertices[s.mesh.triangles[t].v[0]];
                ADD_FAILURE() << s.name << ": triangle " << t << " of " << s.mesh.elementIds[s.mesh.triangles[t].element] << " at ("
                              << v.x << ", " << v.y << ", " << v.z << ") is not reachable";
                if (unreached > 5) break;
            }
        // And each walkable room has triangles; the non-walkable ones have none at their centre.
        for (const Floor& floor : s.building.floors)
            for (const Room& room : floor.rooms) {
                std::size_t hits = 0, probes = 0;
                double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
                for (Vec2 p : room.points) {
                    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
                }
                for (double x = x0 + 0.5; x < x1 - 0.5; x += 0.5)
                    for (double y = y0 + 0.5; y < y1 - 0.5; y += 0.5) {
                        if (!test::insideRing(room.points, {x, y})) continue;
                        ++probes;
                        if (auto l = locator.locate({x, y, floor.elevation}, 0.01)) {
                            ++hits;
                            EXPECT_TRUE(seen[l->triangle]) << s.name << " " << room.id;
                        }
                    }
                if (room.walkable) EXPECT_GT(hits, probes / 2) << s.name << " " << room.id;
                else EXPECT_EQ(hits, 0u) << s.name << " " << room.id;
            }
    }
}

TEST(NavSamples, GridStairsElevatorsAndRoomsAreJoined) {
    for (const Sample& s : samples()) {
        ASSERT_FALSE(s.grid.empty()) << s.name;
        for (const Diagnostic& d : s.grid.diagnostics)
            EXPECT_NE(d.code, "nav-grid-unreachable") << s.name << " " << d.elementId << ": " << d.message;
        const rt::NavGridView view = s.grid.view();
        auto elementOf = [&](std::uint32_t v) -> const std::string& { return s.grid.sourceElements[s.grid.sourceRegion[v]]; };
        auto levelOf = [&](std::uint32_t v) {
            return FloorLevel{s.grid.floorIds[view.vertices[v].floorIndex], centimetres(view.vertices[v].z)};
        };
        for (const Stair& stair : s.building.stairs) {
            std::set<FloorLevel> reached;
            for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
                if (elementOf(v) != stair.id) continue;
                for (std::uint32_t u : view.neighboursOf(v))
                    if (elementOf(u) != stair.id) reached.insert(levelOf(u));
            }
            EXPECT_EQ(reached, servedLevels(s.building, {stair.lowerFloor, stair.upperFloor})) << s.name << " " << stair.id;
        }
        for (const Elevator& elevator : s.building.elevators) {
            // Cabin vertices at a stop: planar neighbours outside the cabin are on that floor.
            std::set<FloorLevel> joined;
            for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
                if (elementOf(v) != elevator.id || (view.vertices[v].flags & rt::kNavShaft) != 0) continue;
                for (std::uint32_t u : view.neighboursOf(v))
                    if (elementOf(u) != elevator.id) {
                        EXPECT_EQ(view.vertices[u].floorIndex, view.vertices[v].floorIndex) << s.name << " " << elevator.id;
                        joined.insert(levelOf(u));
                    }
            }
            EXPECT_EQ(joined, servedLevels(s.building, elevator.floors)) << s.name << " " << elevator.id;
        }
    }
}

TEST(NavSamples, TwoRunsGiveIdenticalRecords) {
    for (const Sample& s : samples()) {
        const Sample again = build(s.name);
        ASSERT_EQ(again.mesh.vertices.size(), s.mesh.vertices.size()) << s.name;
        ASSERT_EQ(again.mesh.triangles.size(), s.mesh.triangles.size()) << s.name;
        ASSERT_EQ(again.mesh.elevatorStops.size(), s.mesh.elevatorStops.size()) << s.name;
        EXPECT_EQ(std::memcmp(again.mesh.vertices.data(), s.mesh.vertices.data(), s.mesh.vertices.size() * sizeof(rt::NavVertex)), 0);
        EXPECT_EQ(std::memcmp(again.mesh.triangles.data(), s.mesh.triangles.data(), s.mesh.triangles.size() * sizeof(rt::NavTriangle)), 0);
        EXPECT_EQ(std::memcmp(again.mesh.elevatorStops.data(), s.mesh.elevatorStops.data(),
                              s.mesh.elevatorStops.size() * sizeof(rt::NavElevatorStop)),
                  0);
        EXPECT_EQ(again.mesh.cabinTriangles, s.mesh.cabinTriangles);
        EXPECT_EQ(again.mesh.smallAngleTriangles, s.mesh.smallAngleTriangles);
        EXPECT_EQ(navGridChunk(again.grid), navGridChunk(s.grid)) << s.name;
    }
}

}  // namespace
}  // namespace libfloor
