// SPDX-License-Identifier: GPL-3.0-or-later
// The navigation grid on hand-built walkable surfaces: every step of Algorithm G in isolation.

#include <libfloor/bundle/nav_grid_chunk.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_grid_stats.hpp>
#include <libfloor/nav/nav_grid_svg.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <span>

namespace libfloor {
namespace {

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

SurfaceRegion flat(std::string floor, SurfaceClass c, std::string element, std::vector<Vec2> outer, double z,
                   std::vector<std::vector<Vec2>> holes = {}) {
    SurfaceRegion r;
    r.floorId = std::move(floor);
    r.surfaceClass = c;
    r.elementId = std::move(element);
    r.area.outer = std::move(outer);
    r.area.holes = std::move(holes);
    r.z = z;
    return r;
}

Building floors(std::initializer_list<std::pair<const char*, double>> list) {
    Building b;
    b.id = "test";
    for (const auto& [id, elevation] : list) {
        Floor f;
        f.id = id;
        f.elevation = elevation;
        b.floors.push_back(f);
    }
    return b;
}

bool hasCode(const NavGrid& grid, const std::string& code, const std::string& element = "") {
    return std::any_of(grid.diagnostics.begin(), grid.diagnostics.end(), [&](const Diagnostic& d) {
        return d.code == code && (element.empty() || d.elementId == element);
    });
}

// Every edge appears in both directions and no vertex has more than 10 neighbours.
void expectWellFormed(const NavGrid& grid) {
    const rt::NavGridView view = grid.view();
    EXPECT_EQ(view.check(), rt::Status::Ok);
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v) EXPECT_LE(view.neighboursOf(v).size(), 10u);
}

std::size_t componentSize(const rt::NavGridView& view, std::uint32_t start,
                          const std::function<bool(std::uint32_t)>& allowed = nullptr) {
    std::vector<bool> seen(view.vertices.size(), false);
    std::vector<std::uint32_t> queue{start};
    seen[start] = true;
    for (std::size_t head = 0; head < queue.size(); ++head)
        for (std::uint32_t u : view.neighboursOf(queue[head]))
            if (!seen[u] && (!allowed || allowed(u))) {
                seen[u] = true;
                queue.push_back(u);
            }
    return queue.size();
}

TEST(NavGrid, RectangleHasOneVertexPerGridPointAndEightNeighboursInside) {
    const Building building = floors({{"G", 0.0}});
    WalkableSurface surface;
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "G-outline", rect(0, 0, 10, 5), 0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    ASSERT_FALSE(hasErrors(grid.diagnostics));
    // Half-open: x in [0, 10), y in [0, 5) at 25 cm gives 40 x 20 points.
    EXPECT_EQ(grid.vertices.size(), 800u);
    expectWellFormed(grid);
    const rt::NavGridView view = grid.view();
    const std::uint32_t centre = view.findVertex(5.0, 2.5, 0.0);
    ASSERT_NE(centre, rt::kNoVertex);
    EXPECT_EQ(view.neighboursOf(centre).size(), 8u);
    EXPECT_EQ(grid.vertices[centre].flags & rt::kNavExterior, 0);
    const std::uint32_t corner = view.findVertex(0.0, 0.0, 0.0);
    ASSERT_NE(corner, rt::kNoVertex);
    EXPECT_EQ(view.neighboursOf(corner).size(), 3u);
    EXPECT_NE(grid.vertices[corner].flags & rt::kNavExterior, 0);
    // Importance (3.30) rises away from the boundary, stays in (0, 1] and is floored.
    const double atEdge = view.importance(view.findVertex(0.0, 2.5, 0.0));
    const double inside = view.importance(view.findVertex(1.0, 2.5, 0.0));
    const double middle = view.importance(centre);
    EXPECT_GT(atEdge, 0.01);
    EXPECT_LT(atEdge, inside);
    EXPECT_LT(inside, middle);
    EXPECT_NEAR(middle, 1.0, 1e-3);
    // Nearest blocked position from (0, 2.5) is one spacing away: 1 - exp(-gs^2 / (2 sigma^2)).
    EXPECT_NEAR(atEdge, 1.0 - std::exp(-0.0625 / 0.5), 1e-4);
}

TEST(NavGrid, DoorRegionJoinsTwoRoomsAndCarriesTheDoorFlag) {
    const Building building = floors({{"G", 0.0}});
    WalkableSurface surface;
    // Two rooms with a 0.6 m gap (a wall plus clearance) between x = 4.7 and 5.3, and a door
    // region bridging it from y = 2 to 3, sharing its edges with both rooms.
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "west",
                                   {{0, 0}, {4.7, 0}, {4.7, 2}, {4.7, 3}, {4.7, 6}, {0, 6}}, 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "east",
                                   {{5.3, 0}, {10, 0}, {10, 6}, {5.3, 6}, {5.3, 3}, {5.3, 2}}, 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Door, "door-1", {{4.7, 2}, {5.3, 2}, {5.3, 3}, {4.7, 3}}, 0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    ASSERT_FALSE(hasErrors(grid.diagnostics));
    expectWellFormed(grid);
    const rt::NavGridView view = grid.view();
    const std::uint32_t west = view.findVertex(1.0, 1.0, 0.0), east = view.findVertex(9.0, 5.0, 0.0);
    ASSERT_NE(west, rt::kNoVertex);
    ASSERT_NE(east, rt::kNoVertex);
    EXPECT_EQ(componentSize(view, west), grid.vertices.size());
    // Door vertices: x in {4.75, 5.0, 5.25}, y in {2.0 .. 2.75}.
    std::size_t doors = 0;
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v)
        if (grid.vertices[v].flags & rt::kNavDoor) {
            ++doors;
            EXPECT_EQ(view.surfaceClass(v), rt::NavSurfaceClass::Door);
            const rt::NavPoint p = view.position(v);
            EXPECT_GT(p.x, 4.7);
            EXPECT_LT(p.x, 5.3);
        }
    EXPECT_EQ(doors, 12u);
    // No edge jumps the gap outside the door.
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v)
        for (std::uint32_t u : view.neighboursOf(v)) {
            const rt::NavPoint p = view.position(v), q = view.position(u);
            if ((p.x < 4.7) != (q.x < 4.7)) {
                EXPECT_GE(std::min(p.y, q.y), 2.0);
                EXPECT_LE(std::max(p.y, q.y), 3.0);
            }
        }
    // The door's centre is the farthest from walls in the door: a valid (3.31) weight everywhere.
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v) EXPECT_GE(view.importance(v), 0.01);
}

TEST(NavGrid, NoEdgeCutsTheCornerOfAHole) {
    const Building building = floors({{"G", 0.0}});
    WalkableSurface surface;
    // A pillar from (2.1, 2.1) to (2.9, 2.9): diagonals from (2.0, 2.0)… would be inside it.
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "hall", rect(0, 0, 5, 5), 0.0,
                                   {{{2.1, 2.1}, {2.1, 2.9}, {2.9, 2.9}, {2.9, 2.1}}}));
    const NavGrid grid = buildNavGrid(building, surface);
    expectWellFormed(grid);
    const rt::NavGridView view = grid.view();
    EXPECT_EQ(view.findVertex(2.5, 2.5, 0.0), rt::kNoVertex);
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v)
        for (std::uint32_t u : view.neighboursOf(v)) {
            const rt::NavPoint p = view.position(v), q = view.position(u);
            for (double t = 0.0; t <= 1.0; t += 0.05) {
                const double x = p.x + t * (q.x - p.x), y = p.y + t * (q.y - p.y);
                EXPECT_FALSE(x > 2.1 && x < 2.9 && y > 2.1 && y < 2.9) << "edge through the pillar";
            }
        }
}

// Two floors 3 m apart: a stair of two sloped quads and a landing from G to U, an elevator.
struct TwoStoreys {
    Building building = floors({{"G", 0.0}, {"U", 3.0}});
    WalkableSurface surface;
    TwoStoreys() {
        // Stair along x from 2 to 7 at y in [4, 5.2]: slope 1.5 m over 2 m, landing 1 m, slope.
        // Both floors leave the stairwell out; the floors' east edge meets a door to the lift.
        const std::vector<Vec2> stairwell{{2, 4}, {2, 5.2}, {7, 5.2}, {7, 4}};
        const std::vector<Vec2> outline{{0, 0}, {10, 0}, {10, 2.5}, {10, 3.0}, {10, 8}, {0, 8}};
        surface.regions.push_back(flat("G", SurfaceClass::Floor, "G-floor", outline, 0.0, {stairwell}));
        surface.regions.push_back(flat("U", SurfaceClass::Floor, "U-floor", outline, 3.0, {stairwell}));
        SurfaceRegion q1 = flat("G", SurfaceClass::Stair, "stair", {{2, 4}, {4, 4}, {4, 5.2}, {2, 5.2}}, 0.0);
        q1.slope = std::array<Vec3, 4>{Vec3{2, 4, 0}, Vec3{4, 4, 1.5}, Vec3{4, 5.2, 1.5}, Vec3{2, 5.2, 0}};
        SurfaceRegion landing = flat("G", SurfaceClass::Landing, "stair", {{4, 4}, {5, 4}, {5, 5.2}, {4, 5.2}}, 1.5);
        SurfaceRegion q2 = flat("G", SurfaceClass::Stair, "stair", {{5, 4}, {7, 4}, {7, 5.2}, {5, 5.2}}, 1.5);
        q2.slope = std::array<Vec3, 4>{Vec3{5, 4, 1.5}, Vec3{7, 4, 3.0}, Vec3{7, 5.2, 3.0}, Vec3{5, 5.2, 1.5}};
        surface.regions.push_back(q1);
        surface.regions.push_back(landing);
        surface.regions.push_back(q2);
        for (const auto& [floor, z] : {std::pair<const char*, double>{"G", 0.0}, {"U", 3.0}}) {
            surface.regions.push_back(flat(floor, SurfaceClass::Elevator, "lift", rect(11, 2, 12.5, 3.5), z));
            surface.regions.push_back(flat(floor, SurfaceClass::Door, std::string(floor) + "-lift-door",
                                           rect(10, 2.5, 11, 3.0), z));
        }
        for (SurfaceRegion& r : surface.regions)
            if (r.surfaceClass == SurfaceClass::Elevator) r.area.outer = {{11, 2}, {12.5, 2}, {12.5, 3.5}, {11, 3.5}, {11, 3.0}, {11, 2.5}};
    }
};

TEST(NavGrid, StairVerticesKeepTheSlopeHeightAndJoinExactlyTheirTwoFloors) {
    const TwoStoreys s;
    const NavGrid grid = buildNavGrid(s.building, s.surface);
    ASSERT_FALSE(hasErrors(grid.diagnostics));
    expectWellFormed(grid);
    const rt::NavGridView view = grid.view();
    // z on the first flight: 0.75 per metre, unrounded: at x = 3.25 it is 0.9375.
    const std::uint32_t onStair = view.findVertex(3.25, 4.5, 0.9);
    ASSERT_NE(onStair, rt::kNoVertex);
    EXPECT_EQ(view.surfaceClass(onStair), rt::NavSurfaceClass::Stair);
    EXPECT_FLOAT_EQ(grid.vertices[onStair].z, 0.9375f);
    EXPECT_EQ(view.neighboursOf(onStair).size(), 8u);
    // Floors touched by stair vertices' edges: exactly G (0) and U (1), at their elevations.
    std::set<std::pair<int, float>> reached;
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v) {
        const auto c = view.surfaceClass(v);
        if (c != rt::NavSurfaceClass::Stair && c != rt::NavSurfaceClass::Landing) continue;
        for (std::uint32_t u : view.neighboursOf(v)) {
            const auto cu = view.surfaceClass(u);
            if (cu != rt::NavSurfaceClass::Stair && cu != rt::NavSurfaceClass::Landing)
                reached.insert({grid.vertices[u].floorIndex, grid.vertices[u].z});
        }
    }
    EXPECT_EQ(reached, (std::set<std::pair<int, float>>{{0, 0.0f}, {1, 3.0f}}));
    // Walking from G to U over the stair alone (without the elevator).
    const std::uint32_t g = view.findVertex(1.0, 1.0, 0.0), u = view.findVertex(1.0, 7.0, 3.0);
    ASSERT_NE(g, rt::kNoVertex);
    ASSERT_NE(u, rt::kNoVertex);
    const auto noLift = [&](std::uint32_t x) { return view.surfaceClass(x) != rt::NavSurfaceClass::Elevator; };
    std::vector<bool> seen(grid.vertices.size(), false);
    std::vector<std::uint32_t> queue{g};
    seen[g] = true;
    for (std::size_t h = 0; h < queue.size(); ++h)
        for (std::uint32_t x : view.neighboursOf(queue[h]))
            if (!seen[x] && noLift(x)) {
                seen[x] = true;
                queue.push_back(x);
            }
    EXPECT_TRUE(seen[u]);
    // Stair edges are flagged for Algorithm 1's x2.5.
    bool anyStairEdge = false;
    for (std::uint32_t x : view.neighboursOf(onStair)) anyStairEdge = anyStairEdge || view.isStairEdge(onStair, x);
    EXPECT_TRUE(anyStairEdge);
}

TEST(NavGrid, ElevatorRidesAtVerticalSpacingBetweenItsFloors) {
    const TwoStoreys s;
    NavGridOptions options;
    options.verticalSpacing = 0.05;
    const NavGrid grid = buildNavGrid(s.building, s.surface, options);
    ASSERT_FALSE(hasErrors(grid.diagnostics));
    const rt::NavGridView view = grid.view();
    // One cabin column: 0 .. 3 m in 60 steps of 5 cm.
    const auto column = view.column((1175 - grid.header.originXCm) / grid.header.spacingCm,
                                    (275 - grid.header.originYCm) / grid.header.spacingCm);
    ASSERT_EQ(column.size(), 61u);
    for (std::size_t k = 0; k < column.size(); ++k) {
        EXPECT_EQ(static_cast<rt::NavSurfaceClass>(column[k].surfaceClass), rt::NavSurfaceClass::Elevator);
        EXPECT_NEAR(column[k].z, 0.05 * static_cast<double>(k), 1e-5);
        EXPECT_EQ((column[k].flags & rt::kNavShaft) != 0, k != 0 && k != 60);
    }
    // Inside the cabin: 8 planar neighbours plus up and down = 10 (thesis L5535).
    const std::uint32_t mid = view.vertexId(column[30]);
    EXPECT_EQ(view.neighboursOf(mid).size(), 10u);
    // From the ground cabin one reaches the upper cabin through elevator vertices only.
    const std::uint32_t bottom = view.vertexId(column[0]), top = view.vertexId(column[60]);
    std::vector<bool> seen(grid.vertices.size(), false);
    std::vector<std::uint32_t> queue{bottom};
    seen[bottom] = true;
    for (std::size_t h = 0; h < queue.size(); ++h)
        for (std::uint32_t x : view.neighboursOf(queue[h]))
            if (!seen[x] && view.surfaceClass(x) == rt::NavSurfaceClass::Elevator) {
                seen[x] = true;
                queue.push_back(x);
            }
    EXPECT_TRUE(seen[top]);
}

TEST(NavGrid, DuplicatesAreMergedAndTheDoorClassWins) {
    const Building building = floors({{"G", 0.0}});
    WalkableSurface surface;
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "a", rect(0, 0, 4, 4), 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Door, "overlap", rect(1, 1, 2, 2), 0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    EXPECT_EQ(grid.vertices.size(), 256u);
    const rt::NavGridView view = grid.view();
    EXPECT_EQ(view.surfaceClass(view.findVertex(1.5, 1.5, 0.0)), rt::NavSurfaceClass::Door);
    expectWellFormed(grid);
}

TEST(NavGrid, FloorTooCloseAboveAStairIsRemoved) {
    TwoStoreys s;
    // A floor region of U covering the stair's upper flight (the walkable surface would not do this).
    s.surface.regions.push_back(flat("U", SurfaceClass::Floor, "U-gallery", rect(5, 4, 7, 5.2), 3.0));
    const NavGrid grid = buildNavGrid(s.building, s.surface);
    EXPECT_TRUE(hasCode(grid, "nav-grid-headroom", "stair"));
    const rt::NavGridView view = grid.view();
    EXPECT_EQ(view.findVertex(6.0, 4.5, 3.0, 0.01), rt::kNoVertex);
    EXPECT_NE(view.findVertex(6.0, 4.5, 2.25, 0.01), rt::kNoVertex);  // the stair itself stays
}

TEST(NavGrid, DoorsAreEstimatedWhereThePlanHasNone) {
    const Building building = floors({{"G", 0.0}});
    WalkableSurface surface;
    // Two 4 m rooms joined by a 0.9 m gap through a 0.6 m blocked band; a 1.5 m wide corridor
    // leaves the east room.
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "plan",
                                   {{0, 0}, {4, 0}, {4, 1.55}, {4.6, 1.55}, {4.6, 0}, {8.6, 0}, {8.6, 1.2}, {14, 1.2},
                                    {14, 2.7}, {8.6, 2.7}, {8.6, 4}, {4.6, 4}, {4.6, 2.45}, {4, 2.45}, {4, 4}, {0, 4}},
                                   0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    ASSERT_FALSE(hasErrors(grid.diagnostics));
    const rt::NavGridView view = grid.view();
    const std::uint32_t gap = view.findVertex(4.25, 2.0, 0.0);
    ASSERT_NE(gap, rt::kNoVertex);
    EXPECT_NE(grid.vertices[gap].flags & rt::kNavDoorEstimated, 0);
    EXPECT_NE(grid.vertices[gap].flags & rt::kNavDoor, 0);
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v) {
        if ((grid.vertices[v].flags & rt::kNavDoor) == 0) continue;
        const rt::NavPoint p = view.position(v);
        EXPECT_GT(p.x, 3.4) << "door flag deep in the west room at " << p.x << ", " << p.y;
        EXPECT_LT(p.x, 5.2) << "door flag in the east room or corridor at " << p.x << ", " << p.y;
    }
    // With Never, nothing is estimated.
    NavGridOptions never;
    never.doorEstimation = DoorEstimation::Never;
    const NavGrid plain = buildNavGrid(building, surface, never);
    for (const rt::NavGridVertex& v : plain.vertices) EXPECT_EQ(v.flags & rt::kNavDoor, 0);
}

TEST(NavGrid, KeepsTheLargestComponentAndNamesWhatItDrops) {
    Building building = floors({{"G", 0.0}});
    Room closet;
    closet.id = "closet";
    closet.points = rect(20, 0, 23, 3);
    building.floors[0].rooms.push_back(closet);
    WalkableSurface surface;
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "main", rect(0, 0, 10, 10), 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "island", rect(20, 0, 23, 3), 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "speck", rect(30, 0, 30.3, 0.3), 0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    EXPECT_EQ(grid.vertices.size(), 1600u);
    EXPECT_TRUE(hasCode(grid, "nav-grid-unreachable", "closet"));
    EXPECT_TRUE(hasCode(grid, "nav-grid-fragments", "G"));
    expectWellFormed(grid);
}

// Projected plans (UTM metres) keep their coordinates far from the origin: the grid is the same
// there as at the origin, and only what its 32-bit centimetre origin cannot hold is left out.
TEST(NavGrid, WorksFarFromTheOriginAsAtIt) {
    const Building building = floors({{"G", 0.0}});
    constexpr double kEast = 566557.0;
    constexpr double kNorth = 5932837.0;
    WalkableSurface surface;
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "G-outline", rect(kEast, kNorth, kEast + 10, kNorth + 5), 0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    ASSERT_FALSE(hasErrors(grid.diagnostics)) << grid.diagnostics.front().message;
    EXPECT_FALSE(hasCode(grid, "nav-grid-bad-region"));
    EXPECT_EQ(grid.vertices.size(), 800u);
    expectWellFormed(grid);
    EXPECT_EQ(grid.header.originXCm, 56655700);
    EXPECT_EQ(grid.header.originYCm, 593283700);
    const rt::NavGridView view = grid.view();
    const std::uint32_t centre = view.findVertex(kEast + 5.0, kNorth + 2.5, 0.0);
    ASSERT_NE(centre, rt::kNoVertex);
    EXPECT_EQ(view.neighboursOf(centre).size(), 8u);

    WalkableSurface beyond;
    beyond.regions.push_back(flat("G", SurfaceClass::Floor, "ok", rect(0, 0, 3, 3), 0.0));
    beyond.regions.push_back(flat("G", SurfaceClass::Floor, "past-int32-cm", rect(2.2e7, 0, 2.2e7 + 3, 3), 0.0));
    const NavGrid kept = buildNavGrid(building, beyond);
    EXPECT_TRUE(hasCode(kept, "nav-grid-bad-region", "past-int32-cm"));
    EXPECT_EQ(kept.vertices.size(), 144u);
}

TEST(NavGrid, BadInputGivesDiagnosticsNotCrashes) {
    const Building building = floors({{"G", 0.0}});
    WalkableSurface surface;
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "ok", rect(0, 0, 3, 3), 0.0));
    surface.regions.push_back(flat("nowhere", SurfaceClass::Floor, "lost", rect(0, 0, 3, 3), 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "nan", {{0, 0}, {NAN, 1}, {1, 1}}, 0.0));
    surface.regions.push_back(flat("G", SurfaceClass::Floor, "line", {{0, 0}, {1, 1}}, 0.0));
    const NavGrid grid = buildNavGrid(building, surface);
    EXPECT_TRUE(hasCode(grid, "nav-grid-unknown-floor", "lost"));
    EXPECT_TRUE(hasCode(grid, "nav-grid-bad-region", "nan"));
    EXPECT_TRUE(hasCode(grid, "nav-grid-bad-region", "line"));
    EXPECT_EQ(grid.vertices.size(), 144u);

    NavGridOptions odd;
    odd.spacing = 0.123;
    EXPECT_TRUE(hasCode(buildNavGrid(building, surface, odd), "nav-grid-options"));
    odd.spacing = 0.25;
    odd.verticalSpacing = 0.3;
    EXPECT_TRUE(buildNavGrid(building, surface, odd).empty());

    WalkableSurface huge;
    huge.regions.push_back(flat("G", SurfaceClass::Floor, "far", rect(0, 0, 900, 1), 0.0));
    EXPECT_TRUE(hasCode(buildNavGrid(building, huge), "nav-grid-too-large", "far"));
    NavGridOptions small;
    small.maxVertices = 100;
    EXPECT_TRUE(hasCode(buildNavGrid(building, surface, small), "nav-grid-too-large"));
    EXPECT_TRUE(hasCode(buildNavGrid(building, WalkableSurface{}), "nav-grid-empty"));
}

TEST(NavGrid, PayloadRoundTripsThroughTheRuntimeParser) {
    const TwoStoreys s;
    const NavGrid grid = buildNavGrid(s.building, s.surface);
    const std::vector<std::byte> bytes = navGridChunk(grid);
    EXPECT_EQ(bytes.size(), navGridPayloadSize(grid));
    std::vector<std::uint64_t> aligned((bytes.size() + 7) / 8);
    std::memcpy(aligned.data(), bytes.data(), bytes.size());
    rt::NavGridView view;
    ASSERT_EQ(rt::parseNavGrid(std::span(reinterpret_cast<const std::byte*>(aligned.data()), bytes.size()), view),
              rt::Status::Ok);
    ASSERT_EQ(view.vertices.size(), grid.vertices.size());
    EXPECT_EQ(std::memcmp(view.vertices.data(), grid.vertices.data(), grid.vertices.size() * sizeof(rt::NavGridVertex)), 0);
    EXPECT_TRUE(std::equal(view.neighbours.begin(), view.neighbours.end(), grid.neighbours.begin(), grid.neighbours.end()));
    EXPECT_TRUE(std::equal(view.rowStart.begin(), view.rowStart.end(), grid.rowStart.begin(), grid.rowStart.end()));
    const NavGridStats stats = navGridStats(grid);
    EXPECT_EQ(stats.vertices, grid.vertices.size());
    EXPECT_EQ(stats.bytes, bytes.size());
    ASSERT_EQ(stats.floors.size(), 2u);
    EXPECT_EQ(stats.floors[0].vertices + stats.floors[1].vertices, stats.vertices);
    EXPECT_EQ(stats.floors[0].edges + stats.floors[1].edges, stats.edges);
    EXPECT_GT(stats.floors[0].stairVertices, 0u);
    EXPECT_GT(stats.floors[0].elevatorVertices, 60u);
}

TEST(NavGrid, SvgShowsTheFloorAndSaysWhenItIsUnknown) {
    const TwoStoreys s;
    const NavGrid grid = buildNavGrid(s.building, s.surface);
    const std::string svg = renderNavGridSvg(grid, "G");
    EXPECT_NE(svg.find("<circle"), std::string::npos);
    EXPECT_NE(svg.find("#ee8a1a"), std::string::npos);  // stair vertices
    EXPECT_NE(svg.find("#e0218a"), std::string::npos);  // door vertices
    EXPECT_NE(svg.find("<line"), std::string::npos);
    EXPECT_EQ(svg, renderNavGridSvg(grid, "G"));
    EXPECT_NE(renderNavGridSvg(grid, "X").find("no floor 'X'"), std::string::npos);
}

}  // namespace
}  // namespace libfloor
