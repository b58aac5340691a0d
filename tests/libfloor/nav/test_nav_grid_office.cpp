// SPDX-License-Identifier: GPL-3.0-or-later
// The navigation grid of the office sample, built from its computed walkable surface.

#include <libfloor/bundle/nav_grid_chunk.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_grid_stats.hpp>
#include <libfloor/nav/nav_grid_svg.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace libfloor {
namespace {

struct Office {
    Building building;
    WalkableSurface surface;
    NavGrid grid;
    explicit Office(double spacing = 0.25) {
        LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/office/office.floorplan.json");
        if (!loaded.building) throw std::runtime_error("office sample does not load");
        building = std::move(*loaded.building);
        surface = computeWalkableSurface(building);
        NavGridOptions options;
        options.spacing = spacing;
        grid = buildNavGrid(building, surface, options);
    }
};

const Office& office() {
    static const Office instance;
    return instance;
}

double ringArea(const std::vector<Vec2>& ring) {
    double twice = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k) twice += cross(ring[k], ring[(k + 1) % ring.size()]);
    return std::abs(twice) / 2.0;
}

bool insidePolygon(const std::vector<Vec2>& polygon, Vec2 p) {
    bool inside = false;
    for (std::size_t k = 0, n = polygon.size(); k < n; ++k) {
        const Vec2 a = polygon[k], b = polygon[(k + 1) % n];
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    }
    return inside;
}

// Whether the segment p-q enters the open rectangle [s0, s1] x (-h, h) of wall coordinates
// (s along the wall from its start, t across it), by Liang-Barsky clipping.
bool entersWallPiece(Vec2 p, Vec2 q, const Wall& wall, double s0, double s1) {
    const double length = distance(wall.start, wall.end);
    const Vec2 along = (wall.end - wall.start) * (1.0 / length), across = perpendicularLeft(along);
    const double ps = dot(p - wall.start, along), pt = dot(p - wall.start, across);
    const double ds = dot(q - p, along), dt = dot(q - p, across);
    const double h = wall.thickness / 2.0 - 1e-9;
    double enter = 0.0, leave = 1.0;
    auto clip = [&](double denominator, double numerator) {  // keeps denominator * u <= numerator
        if (std::abs(denominator) < 1e-15) return numerator > 0.0;
        const double u = numerator / denominator;
        if (denominator > 0) leave = std::min(leave, u);
        else enter = std::max(enter, u);
        return enter < leave;
    };
    return clip(-ds, ps - (s0 + 1e-9)) && clip(ds, (s1 - 1e-9) - ps) && clip(-dt, pt + h) && clip(dt, h - pt) &&
           leave - enter > 1e-9;
}

bool isFlat(rt::NavSurfaceClass c) {
    return c == rt::NavSurfaceClass::Floor || c == rt::NavSurfaceClass::Door || c == rt::NavSurfaceClass::Outdoor ||
           c == rt::NavSurfaceClass::Elevator;
}

TEST(NavGridOffice, BuildsWithoutErrors) {
    const Office& o = office();
    for (const Diagnostic& d : o.grid.diagnostics) ADD_FAILURE() << d.code << " " << d.elementId << ": " << d.message;
    ASSERT_FALSE(o.grid.empty());
    EXPECT_EQ(o.grid.view().check(), rt::Status::Ok);
    for (std::uint32_t v = 0; v < o.grid.vertices.size(); ++v) EXPECT_LE(o.grid.vertices[v].neighbourCount, 10);
}

TEST(NavGridOffice, VertexCountIsWalkableAreaOverSpacingSquared) {
    for (double spacing : {0.25, 0.5}) {
        const Office o(spacing);
        double area = 0.0;
        for (const SurfaceRegion& region : o.surface.regions) {
            area += ringArea(region.area.outer);
            for (const auto& hole : region.area.holes) area -= ringArea(hole);
        }
        std::size_t placed = 0;
        for (const rt::NavGridVertex& v : o.grid.vertices) placed += (v.flags & rt::kNavShaft) == 0;
        const double predicted = area / (spacing * spacing);
        // Boundary effects are about perimeter / (2 gs) either way; dropped fragments are tiny.
        EXPECT_NEAR(static_cast<double>(placed), predicted, 0.10 * predicted) << "gs = " << spacing;
    }
}

TEST(NavGridOffice, OneConnectedComponent) {
    const rt::NavGridView view = office().grid.view();
    std::vector<bool> seen(view.vertices.size(), false);
    std::vector<std::uint32_t> queue{0};
    seen[0] = true;
    for (std::size_t h = 0; h < queue.size(); ++h)
        for (std::uint32_t u : view.neighboursOf(queue[h]))
            if (!seen[u]) {
                seen[u] = true;
                queue.push_back(u);
            }
    EXPECT_EQ(queue.size(), view.vertices.size());
}

TEST(NavGridOffice, StairJoinsExactlyTheFloorsItServes) {
    const Office& o = office();
    const rt::NavGridView view = o.grid.view();
    for (const Stair& stair : o.building.stairs) {
        std::set<std::pair<std::string, float>> reached;
        std::size_t stairVertices = 0;
        for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
            if (o.grid.sourceElements[o.grid.sourceRegion[v]] != stair.id) continue;
            ++stairVertices;
            for (std::uint32_t u : view.neighboursOf(v))
                if (o.grid.sourceElements[o.grid.sourceRegion[u]] != stair.id)
                    reached.insert({o.grid.floorIds[o.grid.vertices[u].floorIndex], o.grid.vertices[u].z});
        }
        EXPECT_GT(stairVertices, 30u) << stair.id;
        const Floor* lower = findFloor(o.building, stair.lowerFloor);
        const Floor* upper = findFloor(o.building, stair.upperFloor);
        ASSERT_TRUE(lower && upper);
        const std::set<std::pair<std::string, float>> expected{{lower->id, static_cast<float>(lower->elevation)},
                                                               {upper->id, static_cast<float>(upper->elevation)}};
        EXPECT_EQ(reached, expected) << stair.id;
    }
}

TEST(NavGridOffice, ElevatorConnectsItsFloors) {
    const Office& o = office();
    const rt::NavGridView view = o.grid.view();
    for (const Elevator& elevator : o.building.elevators) {
        // Starting in the cabin on its first floor, ride through elevator vertices only.
        std::vector<bool> seen(view.vertices.size(), false);
        std::vector<std::uint32_t> queue;
        for (std::uint32_t v = 0; v < view.vertices.size() && queue.empty(); ++v)
            if (o.grid.sourceElements[o.grid.sourceRegion[v]] == elevator.id &&
                o.grid.floorIds[o.grid.vertices[v].floorIndex] == elevator.floors.front() &&
                (o.grid.vertices[v].flags & rt::kNavShaft) == 0)
                queue.push_back(v);
        ASSERT_EQ(queue.size(), 1u) << elevator.id;
        seen[queue[0]] = true;
        std::set<std::string> floorsReached;
        for (std::size_t h = 0; h < queue.size(); ++h) {
            const std::uint32_t v = queue[h];
            if ((view.vertices[v].flags & rt::kNavShaft) == 0) floorsReached.insert(o.grid.floorIds[view.vertices[v].floorIndex]);
            for (std::uint32_t u : view.neighboursOf(v))
                if (!seen[u] && view.surfaceClass(u) == rt::NavSurfaceClass::Elevator) {
                    seen[u] = true;
                    queue.push_back(u);
                }
        }
        EXPECT_EQ(floorsReached, std::set<std::string>(elevator.floors.begin(), elevator.floors.end())) << elevator.id;
    }
}

TEST(NavGridOffice, EveryWalkableRoomIsReachedFromTheCorridorOnItsFloor) {
    const Office& o = office();
    const rt::NavGridView view = o.grid.view();
    for (std::size_t f = 0; f < o.building.floors.size(); ++f) {
        const Floor& floor = o.building.floors[f];
        const std::uint32_t start = view.findVertex(15.0, 7.5, floor.elevation, 0.01);  // the corridor
        ASSERT_NE(start, rt::kNoVertex) << floor.id;
        // Only this floor's level: no stairs, no elevator rides.
        auto onLevel = [&](std::uint32_t v) {
            return view.vertices[v].floorIndex == f && isFlat(view.surfaceClass(v)) &&
                   (view.vertices[v].flags & rt::kNavShaft) == 0;
        };
        std::vector<bool> seen(view.vertices.size(), false);
        std::vector<std::uint32_t> queue{start};
        seen[start] = true;
        for (std::size_t h = 0; h < queue.size(); ++h)
            for (std::uint32_t u : view.neighboursOf(queue[h]))
                if (!seen[u] && onLevel(u)) {
                    seen[u] = true;
                    queue.push_back(u);
                }
        for (const Room& room : floor.rooms) {
            if (!room.walkable) continue;
            std::size_t inside = 0, reached = 0;
            for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
                if (!onLevel(v)) continue;
                const rt::NavPoint p = view.position(v);
                if (!insidePolygon(room.points, {p.x, p.y})) continue;
                ++inside;
                reached += seen[v];
            }
            EXPECT_GT(inside, 0u) << room.id;
            EXPECT_EQ(reached, inside) << room.id;
        }
    }
}

TEST(NavGridOffice, NoEdgeCrossesAWall) {
    const Office& o = office();
    const rt::NavGridView view = o.grid.view();
    // The check itself sees a walk through a solid wall (wall 5 of F0 runs along y = 6.5).
    const Wall& corridorWall = o.building.floors[0].walls[4];
    ASSERT_TRUE(entersWallPiece({1.0, 6.25}, {1.25, 6.75}, corridorWall, 0.0, 3.6));
    ASSERT_FALSE(entersWallPiece({4.0, 6.25}, {4.0, 6.75}, corridorWall, 0.0, 3.6));  // through door 2
    std::size_t checked = 0;
    for (std::size_t f = 0; f < o.building.floors.size(); ++f) {
        const Floor& floor = o.building.floors[f];
        for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
            if (view.vertices[v].floorIndex != f) continue;
            for (std::uint32_t u : view.neighboursOf(v)) {
                if (u < v || view.vertices[u].floorIndex != f) continue;
                const rt::NavPoint p = view.position(v), q = view.position(u);
                if (p.x == q.x && p.y == q.y) continue;  // elevator rides
                ++checked;
                for (const Wall& wall : floor.walls) {
                    // The solid pieces of the wall: between its doors.
                    std::vector<std::pair<double, double>> openings;
                    for (const Door& door : wall.doors) openings.emplace_back(door.offset, door.offset + door.width);
                    std::sort(openings.begin(), openings.end());
                    const double length = distance(wall.start, wall.end);
                    openings.emplace_back(length, length);
                    double from = 0.0;
                    for (const auto& [open, close] : openings) {
                        if (open > from)
                            EXPECT_FALSE(entersWallPiece({p.x, p.y}, {q.x, q.y}, wall, from, open))
                                << "edge (" << p.x << ", " << p.y << ") - (" << q.x << ", " << q.y << ") crosses wall " << wall.id;
                        from = std::max(from, close);
                    }
                }
            }
        }
    }
    EXPECT_GT(checked, 10000u);
}

TEST(NavGridOffice, DoorFlagIsSetInEveryDoor) {
    const Office& o = office();
    const rt::NavGridView view = o.grid.view();
    const double clearance = WalkableSurfaceOptions{}.clearance;
    for (const Floor& floor : o.building.floors)
        for (const Wall& wall : floor.walls) {
            const double length = distance(wall.start, wall.end);
            const Vec2 along = (wall.end - wall.start) * (1.0 / length);
            const Vec2 across = perpendicularLeft(along);
            for (const Door& door : wall.doors) {
                std::size_t flagged = 0;
                for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
                    if ((view.vertices[v].flags & rt::kNavDoor) == 0) continue;
                    const rt::NavPoint p = view.position(v);
                    const Vec2 rel = Vec2{p.x, p.y} - wall.start;
                    const double s = dot(rel, along), t = dot(rel, across);
                    if (s > door.offset && s < door.offset + door.width &&
                        std::abs(t) < wall.thickness / 2.0 + clearance + 0.02 &&
                        std::abs(p.z - floor.elevation) < 1e-3)
                        ++flagged;
                }
                EXPECT_GE(flagged, 2u) << door.id;
            }
        }
}

TEST(NavGridOffice, TwoRunsGiveIdenticalBytes) {
    const Office first, second;
    EXPECT_EQ(navGridChunk(first.grid), navGridChunk(second.grid));
    EXPECT_EQ(renderNavGridSvg(first.grid, "F0"), renderNavGridSvg(second.grid, "F0"));
}

TEST(NavGridOffice, LookupFindsEachVertexFromItsPositionAndWithinHalfASpacing) {
    const Office& o = office();
    const rt::NavGridView view = o.grid.view();
    const double gs = view.spacing();
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> offset(-0.49 * gs, 0.49 * gs);
    for (std::uint32_t v = 0; v < view.vertices.size(); ++v) {
        const rt::NavPoint p = view.position(v);
        ASSERT_EQ(view.findVertex(p.x, p.y, p.z, 0.01), v);
        EXPECT_EQ(view.findVertex(p.x + offset(random), p.y + offset(random), p.z, 0.01), v);
    }
    EXPECT_EQ(view.findVertex(-50.0, 3.0, 0.0), rt::kNoVertex);
    EXPECT_EQ(view.findVertex(15.0, 7.5, 1.5, 0.5), rt::kNoVertex);  // between the floors
}

std::size_t countOf(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

double attribute(const std::string& text, std::size_t from, const std::string& name) {
    const std::size_t at = text.find(" " + name + "=\"", from);
    return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + name.size() + 3));
}

struct SvgSize {
    double width = 0.0;
    double height = 0.0;
};

SvgSize svgSize(const std::string& svg) {
    const std::size_t root = svg.find("<svg ");
    return {attribute(svg, root, "width"), attribute(svg, root, "height")};
}

std::vector<std::pair<double, double>> circleCentres(const std::string& svg) {
    std::vector<std::pair<double, double>> centres;
    for (std::size_t at = svg.find("<circle "); at != std::string::npos; at = svg.find("<circle ", at + 1))
        centres.emplace_back(attribute(svg, at, "cx"), attribute(svg, at, "cy"));
    return centres;
}

TEST(NavGridOffice, StatsAndPictures) {
    const Office& o = office();
    const NavGridStats stats = navGridStats(o.grid);
    EXPECT_EQ(stats.vertices, o.grid.vertices.size());
    EXPECT_GT(stats.meanNeighbours, 6.5);
    EXPECT_LT(stats.bytesPerVertex, 60.0);
    const std::filesystem::path dir = std::filesystem::path(FLOOR_BINARY_DIR) / "test-output";
    std::filesystem::create_directories(dir);
    const rt::NavGridView view = o.grid.view();
    for (std::size_t f = 0; f < o.building.floors.size(); ++f) {
        const Floor& floor = o.building.floors[f];
        NavGridSvgOptions options;
        options.surface = &o.surface;
        const std::string svg = renderNavGridSvg(o.grid, floor.id, options);
        std::ofstream(dir / ("nav_grid_office_" + floor.id + ".svg")) << svg;
        // One line per grid edge of the floor (shaft vertices are not drawn), one dot per vertex
        // at least (stair vertices arriving from below are drawn too), every dot in the picture.
        std::size_t edges = 0;
        std::size_t vertices = 0;
        auto drawn = [&](std::uint32_t v) {
            return o.grid.vertices[v].floorIndex == f && (o.grid.vertices[v].flags & rt::kNavShaft) == 0;
        };
        for (std::uint32_t v = 0; v < o.grid.vertices.size(); ++v) {
            if (!drawn(v)) continue;
            ++vertices;
            for (std::uint32_t u : view.neighboursOf(v)) edges += u > v && drawn(u) ? 1 : 0;
        }
        ASSERT_GT(vertices, 0u) << floor.id;
        EXPECT_EQ(countOf(svg, "<line "), edges) << floor.id;
        EXPECT_GE(countOf(svg, "<circle "), vertices) << floor.id;
        const SvgSize size = svgSize(svg);
        for (const auto& [x, y] : circleCentres(svg)) {
            EXPECT_GE(x, 0.0) << floor.id;
            EXPECT_LE(x, size.width) << floor.id;
            EXPECT_GE(y, 0.0) << floor.id;
            EXPECT_LE(y, size.height) << floor.id;
        }
        options.colouring = NavGridColouring::Importance;
        options.drawEdges = false;
        const std::string importance = renderNavGridSvg(o.grid, floor.id, options);
        std::ofstream(dir / ("nav_grid_office_" + floor.id + "_importance.svg")) << importance;
        EXPECT_EQ(countOf(importance, "<line "), 0u) << floor.id;
        EXPECT_EQ(countOf(importance, "<circle "), countOf(svg, "<circle ")) << floor.id;
    }
}

}  // namespace
}  // namespace libfloor
