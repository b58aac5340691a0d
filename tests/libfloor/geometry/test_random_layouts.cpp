// SPDX-License-Identifier: GPL-3.0-or-later
// Property test: random wall layouts (seeded) with corners, T-junctions, X crossings, collinear
// overlaps, sub-millimetre gaps, nearly parallel and sharp joins, and openings.
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

using namespace libfloor;
using namespace libfloor::test;

namespace {

// Uniform numbers from the raw engine output, so the layouts are the same with every standard library.
class Random {
public:
    explicit Random(std::uint32_t seed) : m_engine(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(m_engine()) / 4294967296.0); }
    std::size_t index(std::size_t count) { return static_cast<std::size_t>(m_engine() % count); }

private:
    std::mt19937 m_engine;
};

Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

Floor randomLayout(Random& random) {
    Floor floor;
    floor.id = "f";
    const std::size_t count = 3 + random.index(6);
    for (std::size_t i = 0; i < count; ++i) {
        Wall wall;
        wall.id = "w" + std::to_string(i);
        wall.thickness = random.uniform(0.05, 0.4);
        const double len = random.uniform(0.5, 5.0);
        const std::size_t kind = floor.walls.empty() ? 2 : random.index(7);
        const Wall& other = floor.walls.empty() ? wall : floor.walls[random.index(floor.walls.size())];
        const Vec2 otherDir = length(other.end - other.start) > 0.0 ? (other.end - other.start) * (1.0 / length(other.end - other.start)) : Vec2{1, 0};
        switch (kind) {
            case 0: {  // shares an endpoint, any angle (sharp ones included)
                wall.start = random.index(2) ? other.end : other.start;
                wall.end = wall.start + direction(random.uniform(0, 2 * M_PI)) * len;
                break;
            }
            case 1: {  // T-junction on the other's centre line
                wall.start = other.start + (other.end - other.start) * random.uniform(0.2, 0.8);
                wall.end = wall.start + direction(random.uniform(0, 2 * M_PI)) * len;
                break;
            }
            case 3: {  // collinear overlap
                const double f = random.uniform(-0.5, 0.8);
                wall.start = other.start + (other.end - other.start) * f;
                wall.end = wall.start + otherDir * len;
                wall.thickness = other.thickness;
                break;
            }
            case 4: {  // sub-millimetre gap at a corner
                wall.start = other.end + direction(random.uniform(0, 2 * M_PI)) * random.uniform(0.0, 0.0009);
                wall.end = wall.start + direction(random.uniform(0, 2 * M_PI)) * len;
                break;
            }
            case 5: {  // nearly parallel, close by
                const Vec2 side = perpendicularLeft(otherDir) * random.uniform(0.0, 0.3);
                wall.start = other.start + side + otherDir * random.uniform(-1, 1);
                const double angle = std::atan2(otherDir.y, otherDir.x) + random.uniform(-0.02, 0.02);
                wall.end = wall.start + direction(angle) * len;
                break;
            }
            case 6: {  // continues the other wall at a shallow angle (5° and less)
                wall.start = other.end;
                const double angle = std::atan2(otherDir.y, otherDir.x) + random.uniform(-0.09, 0.09) +
                                     (random.index(2) ? M_PI : 0.0);
                wall.end = wall.start + direction(angle) * len;
                break;
            }
            default: {  // anywhere: crossings
                wall.start = {random.uniform(0, 8), random.uniform(0, 8)};
                wall.end = wall.start + direction(random.uniform(0, 2 * M_PI)) * len;
                break;
            }
        }
        if (random.index(20) == 0) {
            wall.end = wall.start;  // zero length
        }
        if (len > 2.0 && random.index(3) == 0) {
            Door door;
            door.id = wall.id + "-d";
            door.offset = random.uniform(0.0, len - 1.0);
            door.width = 0.8;
            wall.doors.push_back(door);
            if (door.offset + 0.9 + 1.0 < len) {
                Window window;
                window.id = wall.id + "-win";
                window.offset = door.offset + 0.9 + random.uniform(0.0, len - door.offset - 1.9);
                window.width = 0.9;
                wall.windows.push_back(window);
            }
        }
        floor.walls.push_back(wall);
    }
    return floor;
}

}  // namespace

TEST(RandomLayouts, SolidsClosedOrientedAndFootprintsDisjoint) {
    constexpr int kLayouts = 220;
    int solidsChecked = 0;
    for (int layout = 0; layout < kLayouts; ++layout) {
        Random random(static_cast<std::uint32_t>(1000 + layout));
        const Floor floor = randomLayout(random);
        SCOPED_TRACE("layout seed " + std::to_string(1000 + layout));
        const FloorFootprints footprints = computeWallFootprints(floor);
        ASSERT_EQ(footprintProblem(footprints), "");

        Building building;
        building.floors.push_back(floor);
        GeometryOptions options;
        options.doorLeaves = false;
        options.windowGlazing = false;
        const BuildingMesh mesh = buildBuildingMesh(building, options);
        for (const MeshPart& part : mesh.parts) {
            ASSERT_EQ(part.meshClass, MeshClass::Wall);
            const Wall* wall = nullptr;
            for (const Wall& w : floor.walls) {
                if (w.id == part.elementId) wall = &w;
            }
            ASSERT_NE(wall, nullptr);
            SCOPED_TRACE("wall " + part.elementId);
            EXPECT_FALSE(hasNaN(part));
            const bool openings = !wall->doors.empty() || !wall->windows.empty();
            if (openings) {
                EXPECT_EQ(closednessProblemWithTJunctions(part), "");
            } else {
                EXPECT_EQ(closednessProblem(part), "");
                double area = 0.0;
                for (const WallFootprint& footprint : footprints.walls) {
                    if (footprint.wallId == wall->id) area += polygonArea(footprint.outline);
                }
                EXPECT_NEAR(signedVolume(part), area * 3.0, 1e-9 + 1e-9 * area);
            }
            EXPECT_GT(signedVolume(part), 0.0);
            ++solidsChecked;
        }
    }
    EXPECT_GT(solidsChecked, kLayouts * 3);
}
