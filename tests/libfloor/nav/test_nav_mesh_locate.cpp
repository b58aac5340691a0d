// SPDX-License-Identifier: GPL-3.0-or-later
// The runtime's point location and moves on meshes built from real floorplans.
#include <libfloor/nav/nav_mesh.hpp>

#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>

#include "nav_test_buildings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace libfloor {
namespace {

NavMesh officeMesh() {
    const Building building = test::loadSample("samples/office/office.floorplan.json");
    return buildNavMesh(building, computeWalkableSurface(building));
}

TEST(NavMeshLocate, EveryTriangleRoundTrips) {
    for (const NavMesh& mesh : {officeMesh(), buildNavMesh(test::twoStoreyBuilding(), computeWalkableSurface(test::twoStoreyBuilding()))}) {
        rt::NavMeshLocator locator(mesh.view());
        std::mt19937_64 random(7);
        std::uniform_real_distribution<double> uniform(0.0, 1.0);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            // An inner point (barycentric weights >= 0.1), so it belongs to this triangle alone.
            double u = 0.1 + 0.8 * uniform(random), v = 0.1 + 0.8 * uniform(random);
            if (u + v > 0.9) {
                u = 0.9 - u + 0.1;
                v = 0.9 - v + 0.1;
            }
            const rt::NavLocation sample = rt::samplePointOnTriangle(mesh.view(), t, u, v);
            const auto fromScratch = locator.locate(sample.position);
            ASSERT_TRUE(fromScratch) << "triangle " << t;
            EXPECT_EQ(fromScratch->triangle, t);
            EXPECT_NEAR(fromScratch->position.z, sample.position.z, 1e-4);
            // From a neighbour's cache.
            const std::int32_t n = mesh.triangles[t].neighbour[0] >= 0 ? mesh.triangles[t].neighbour[0] : static_cast<std::int32_t>(t);
            const auto near = locator.locateNear(sample.position, static_cast<std::uint32_t>(n), 5.0);
            ASSERT_TRUE(near) << "triangle " << t;
            EXPECT_EQ(near->triangle, t);
            double sum = 0.0;
            for (double w : near->barycentric) {
                EXPECT_GE(w, -1e-6);
                sum += w;
            }
            EXPECT_NEAR(sum, 1.0, 1e-9);
        }
    }
}

TEST(NavMeshLocate, MoveOnMeshRefusesToCrossAWall) {
    const NavMesh mesh = officeMesh();
    rt::NavMeshLocator locator(mesh.view());
    // Corridor (y 6.5..8.5) to room F0-room-2 (x 5..10, y < 6.5): through its door (x 8.6..9.5) yes,
    // straight through the wall at y = 6.5 elsewhere no.
    const rt::NavPosition start{9.05, 7.5, 0.0};
    const auto startLocation = locator.locate(start);
    ASSERT_TRUE(startLocation);
    const rt::MoveResult throughDoor = locator.moveOnMesh(start, startLocation->triangle, 9.05, 4.0);
    EXPECT_EQ(throughDoor.outcome, rt::MoveOutcome::Reached);
    EXPECT_NEAR(throughDoor.location.position.z, 0.0, 1e-6);
    EXPECT_TRUE(locator.contains(throughDoor.location.triangle, 9.05, 4.0));
    const rt::MoveResult throughWall = locator.moveOnMesh(start, startLocation->triangle, 6.5, 4.0);
    EXPECT_EQ(throughWall.outcome, rt::MoveOutcome::Blocked);
    EXPECT_EQ(throughWall.location.triangle, startLocation->triangle);  // stays in place
    const rt::MoveResult outOfRange = locator.moveOnMesh(start, static_cast<std::uint32_t>(mesh.triangles.size()), 1, 1);
    EXPECT_EQ(outOfRange.outcome, rt::MoveOutcome::BadStart);
}

TEST(NavMeshLocate, MoveUpTheStairChangesFloor) {
    const Building building = test::twoStoreyBuilding();
    const NavMesh mesh = buildNavMesh(building, computeWalkableSurface(building));
    rt::NavMeshLocator locator(mesh.view());
    // Along the stair's centre line (y = 3) from the ground floor west of it to the upper floor east.
    const rt::NavPosition start{0.6, 3.0, 0.0};
    const auto s = locator.locate(start);
    ASSERT_TRUE(s);
    const rt::MoveResult up = locator.moveOnMesh(start, s->triangle, 4.4, 3.0);
    ASSERT_EQ(up.outcome, rt::MoveOutcome::Reached);
    EXPECT_NEAR(up.location.position.z, 3.0, 1e-4);
    EXPECT_EQ(mesh.floorIds[mesh.triangles[up.location.triangle].floor], "U");
    // Halfway up the first flight the height is interpolated.
    const rt::MoveResult half = locator.moveOnMesh(start, s->triangle, 1.6, 3.0);
    ASSERT_EQ(half.outcome, rt::MoveOutcome::Reached);
    EXPECT_NEAR(half.location.position.z, 0.75, 1e-3);
}

TEST(NavMeshLocate, UniformSamplingByArea) {
    const NavMesh mesh = officeMesh();
    rt::NavMeshSampler sampler(mesh.view());
    rt::NavMeshLocator locator(mesh.view());
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    // The share of samples on the first floor matches its share of the area.
    double areaF0 = 0.0;
    for (const rt::NavTriangle& t : mesh.triangles)
        if (t.floor == 0) areaF0 += t.area;
    int onF0 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const rt::NavLocation l = sampler.sample(uniform(random), uniform(random), uniform(random));
        EXPECT_TRUE(locator.contains(l.triangle, l.position.x, l.position.y));
        if (mesh.triangles[l.triangle].floor == 0) ++onF0;
    }
    EXPECT_NEAR(static_cast<double>(onF0) / n, areaF0 / sampler.totalArea(), 0.015);
}

// Brute force over every triangle: the ones whose closed 2D triangle holds (x, y) and whose
// surface height is within maxDz of z, nearest height first. Ties within 1e-9 m all count, so
// a point on a shared edge accepts either side.
struct BruteHit {
    std::set<std::uint32_t> best;
    double dz = 0.0;
};

BruteHit bruteLocate(const NavMesh& mesh, const std::vector<std::uint32_t>& candidates, rt::NavPosition p, double maxDz) {
    BruteHit hit;
    hit.dz = maxDz;
    for (std::uint32_t t : candidates) {
        const rt::NavVertex& a = mesh.vertices[mesh.triangles[t].v[0]];
        const rt::NavVertex& b = mesh.vertices[mesh.triangles[t].v[1]];
        const rt::NavVertex& c = mesh.vertices[mesh.triangles[t].v[2]];
        const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        const double wa = ((c.x - b.x) * (p.y - b.y) - (c.y - b.y) * (p.x - b.x)) / area2;
        const double wb = ((a.x - c.x) * (p.y - c.y) - (a.y - c.y) * (p.x - c.x)) / area2;
        const double wc = 1.0 - wa - wb;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        const double dz = std::abs(wa * a.z + wb * b.z + wc * c.z - p.z);
        if (dz > hit.dz + 1e-9) continue;
        if (dz < hit.dz - 1e-9) hit.best.clear();
        hit.dz = std::min(hit.dz, dz);
        hit.best.insert(t);
    }
    return hit;
}

double uniform01(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

TEST(NavMeshLocate, LocateAndLocateNearAgreeWithBruteForceOnRandomPoints) {
    for (const char* sample : {"office", "museum"}) {
        const Building building = test::loadSample(std::string("samples/") + sample + "/" + sample + ".floorplan.json");
        ASSERT_FALSE(building.floors.empty()) << sample;
        const NavMesh mesh = buildNavMesh(building, computeWalkableSurface(building));
        rt::NavMeshLocator locator(mesh.view());
        double x0 = 1e9, y0 = 1e9, z0 = 1e9, x1 = -1e9, y1 = -1e9, z1 = -1e9;
        for (const rt::NavVertex& v : mesh.vertices) {
            x0 = std::min<double>(x0, v.x), y0 = std::min<double>(y0, v.y), z0 = std::min<double>(z0, v.z);
            x1 = std::max<double>(x1, v.x), y1 = std::max<double>(y1, v.y), z1 = std::max<double>(z1, v.z);
        }
        std::vector<std::uint32_t> all(mesh.triangles.size());
        for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
        std::mt19937_64 random(11);
        std::size_t found = 0, missed = 0, nearChecked = 0;
        for (int i = 0; i < 3000; ++i) {
            // Half the points at a floor's height, half anywhere in the building's height range.
            const double x = x0 - 1.0 + (x1 - x0 + 2.0) * uniform01(random);
            const double y = y0 - 1.0 + (y1 - y0 + 2.0) * uniform01(random);
            const Floor& floor = building.floors[static_cast<std::size_t>(random() % building.floors.size())];
            const double z = i % 2 == 0 ? floor.elevation : z0 - 0.5 + (z1 - z0 + 1.0) * uniform01(random);
            const rt::NavPosition p{x, y, z};
            const BruteHit expected = bruteLocate(mesh, all, p, 1.0);
            const auto located = locator.locate(p);
            ASSERT_EQ(located.has_value(), !expected.best.empty()) << sample << " at " << x << ", " << y << ", " << z;
            if (!located) {
                ++missed;
                continue;
            }
            ++found;
            EXPECT_TRUE(expected.best.count(located->triangle)) << sample << " at " << x << ", " << y << ", " << z;
            EXPECT_NEAR(std::abs(located->position.z - z), expected.dz, 1e-6);

            // From a cached triangle: the brute force over what a walk within the radius reaches.
            const double radius = 2.5;
            const std::uint32_t start = *expected.best.begin();
            const std::int32_t first = mesh.triangles[start].neighbour[random() % 3];
            const std::uint32_t cached = first >= 0 ? static_cast<std::uint32_t>(first) : start;
            std::vector<std::uint32_t> walk{cached};
            std::set<std::uint32_t> seen{cached};
            for (std::size_t h = 0; h < walk.size(); ++h)
                for (std::int32_t n : mesh.triangles[walk[h]].neighbour) {
                    if (n < 0 || seen.count(static_cast<std::uint32_t>(n))) continue;
                    seen.insert(static_cast<std::uint32_t>(n));
                    bool close = false;  // some point of the triangle within the radius
                    const rt::NavTriangle& t = mesh.triangles[static_cast<std::size_t>(n)];
                    for (int k = 0; k < 3 && !close; ++k) {
                        const rt::NavVertex& a = mesh.vertices[t.v[k]];
                        const rt::NavVertex& b = mesh.vertices[t.v[(k + 1) % 3]];
                        close = test::segmentDistance({x, y}, {a.x, a.y}, {b.x, b.y}) <= radius;
                    }
                    close = close || !bruteLocate(mesh, {static_cast<std::uint32_t>(n)}, {x, y, 0.0}, 1e9).best.empty();
                    if (close) walk.push_back(static_cast<std::uint32_t>(n));
                }
            const BruteHit nearExpected = bruteLocate(mesh, walk, p, 1.0);
            const auto near = locator.locateNear(p, cached, radius);
            ASSERT_EQ(near.has_value(), !nearExpected.best.empty()) << sample << " at " << x << ", " << y << ", " << z;
            if (near) EXPECT_TRUE(nearExpected.best.count(near->triangle) || std::abs(std::abs(near->position.z - z) - nearExpected.dz) < 1e-3);
            ++nearChecked;
        }
        // Both outcomes occur: the test sees points on and off the mesh.
        EXPECT_GT(found, 500u) << sample;
        EXPECT_GT(missed, 300u) << sample;
        std::printf("%s: %zu located, %zu off the mesh, %zu locateNear checks\n", sample, found, missed, nearChecked);
    }
}

}  // namespace
}  // namespace libfloor
