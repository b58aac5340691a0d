// SPDX-License-Identifier: GPL-3.0-or-later
// The runtime's point location and moves on meshes built from real floorplans.
#include <libfloor/nav/nav_mesh.hpp>

#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>

#include "nav_test_buildings.hpp"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace libfloor
