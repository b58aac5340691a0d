// SPDX-License-Identifier: GPL-3.0-or-later
// The navigation priors: the mesh's distance-to-destination field agrees with routed path
// lengths and knows unreachable ground; the grid's Dijkstra with (3.31) reaches everything
// connected and keeps its paths away from walls.
#include "routing_test_maps.hpp"

#include <libfloor/nav/nav_grid.hpp>

#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/routing/destination_field.hpp>
#include <libfloor_rt/routing/grid_distance_field.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace libfloor {
namespace {

double uniform(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

rt::RouteQuery towards(double x, double y, int floor, rt::RouteProfile profile = rt::RouteProfile::Default) {
    rt::RouteQuery q;
    q.to = {x, y, floor, std::nullopt};
    q.profile = profile;
    return q;
}

TEST(DestinationField, AgreesWithRouteLengthsAroundAPillar) {
    const auto m = test::routingMapOfPolygon(test::box(0, 0, 10, 10), {test::box(4, 4, 6, 6)});
    rt::RouterSettings exact;
    exact.clearance = 0.0;
    const rt::Router router(m->map(), exact);
    const rt::DestinationField field = rt::DestinationField::compute(router, towards(9, 5, 0));
    ASSERT_TRUE(field.ok()) << field.message();
    const rt::NavMeshSampler sampler(m->mesh.view());
    std::mt19937_64 random(3);
    for (int i = 0; i < 100; ++i) {
        const rt::NavLocation at = sampler.sample(uniform(random), uniform(random), uniform(random));
        rt::RouteQuery q = towards(9, 5, 0);
        q.from = {at.position.x, at.position.y, 0, std::nullopt};
        const rt::RouteResult route = router.route(q);
        ASSERT_TRUE(route.ok()) << route.message;
        const double d = field.distanceAt(at);
        const double error = std::abs(d - route.length) / std::max(route.length, 1.0);
        EXPECT_LT(error, 0.03) << "at (" << at.position.x << ", " << at.position.y << "): field " << d << ", route " << route.length;
    }
    EXPECT_NEAR(field.distanceAt(field.destination()), 0.0, 1e-9);
}

TEST(DestinationField, FollowsRoutesAcrossFloorsAndDecreasesAlongThem) {
    const auto m = test::routingMapOfBuilding(test::loadSampleBuilding("office"));
    const rt::Router router(m->map());
    const rt::DestinationField field = rt::DestinationField::compute(router, towards(22.0, 4.0, 1));
    ASSERT_TRUE(field.ok()) << field.message();
    rt::RouteQuery q = towards(22.0, 4.0, 1);
    q.from = {8.0, 4.0, 0, std::nullopt};
    const rt::RouteResult route = router.route(q);
    ASSERT_TRUE(route.ok()) << route.message;
    const double atStart = field.distanceAt(route.points.front().triangle, route.points.front().x, route.points.front().y);
    // The route keeps a clearance the field does not: the field is a little shorter, in
    // walking-equivalent metres (time x walking speed).
    const double routeEquivalent = route.time * router.settings().walkingSpeed;
    EXPECT_LT(atStart, routeEquivalent * 1.02);
    EXPECT_GT(atStart, routeEquivalent * 0.85);
    double previous = atStart + 1e-6;
    for (const rt::RoutePoint& p : route.points) {
        const double d = field.distanceAt(p.triangle, p.x, p.y);
        EXPECT_LE(d, previous + 0.5) << "at (" << p.x << ", " << p.y << ") on floor " << p.floor;
        previous = std::min(previous, d);
    }
}

TEST(DestinationField, MarksGroundThatCannotReachTheDestination) {
    const auto m = test::routingMapOfBuilding(test::twoStoreys(false));
    const rt::Router router(m->map());
    const rt::DestinationField stepFree = rt::DestinationField::compute(router, towards(8.5, 4.5, 1, rt::RouteProfile::StepFree));
    ASSERT_TRUE(stepFree.ok());
    const auto ground = router.locator().locate({8.5, 4.5, 0.0});
    ASSERT_TRUE(ground);
    EXPECT_EQ(stepFree.distanceAt(*ground), rt::kUnreachable);
    const rt::DestinationField walking = rt::DestinationField::compute(router, towards(8.5, 4.5, 1));
    EXPECT_TRUE(std::isfinite(walking.distanceAt(*ground)));
    EXPECT_FALSE(rt::DestinationField::compute(router, towards(8.5, 4.5, 5)).ok());
    EXPECT_EQ(rt::DestinationField::compute(router, towards(80, 4.5, 0)).status(), rt::RouteStatus::DestinationOffMesh);
    rt::RouteQuery closed = towards(8.5, 4.5, 1);
    closed.closedElements = {"missing"};
    EXPECT_EQ(rt::DestinationField::compute(router, closed).message(), "unknown element id 'missing' in the closures");
}

TEST(GridDistanceField, ReachesTheBuildingAndKeepsAwayFromWalls) {
    const Building office = test::loadSampleBuilding("office");
    const WalkableSurface surface = computeWalkableSurface(office);
    const NavGrid grid = buildNavGrid(office, surface);
    ASSERT_FALSE(grid.empty());
    const rt::NavGridView view = grid.view();
    const rt::NavPoint destination{22.0, 4.0, 3.2};
    const rt::GridDistanceField field = rt::computeGridDistanceField(view, destination);
    ASSERT_TRUE(field.ok) << field.message;
    EXPECT_EQ(field.distance[field.destination], 0.0f);
    std::size_t reached = 0;
    for (float d : field.distance) reached += std::isfinite(d) ? 1 : 0;
    EXPECT_GT(static_cast<double>(reached), 0.95 * static_cast<double>(view.vertices.size()));

    const std::uint32_t start = view.findVertex(4.0, 4.0, 0.0);
    ASSERT_NE(start, rt::kNoVertex);
    const std::vector<std::uint32_t> path = rt::gridRouteFrom(field, start);
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.back(), field.destination);
    for (std::size_t i = 1; i < path.size(); ++i) EXPECT_LT(field.distance[path[i]], field.distance[path[i - 1]]);

    // Plain lengths (3.29) hug walls; the importance weight (3.31) keeps the path off them.
    rt::GridFieldOptions plain;
    plain.useImportance = false;
    const std::vector<std::uint32_t> hugging = rt::gridRouteFrom(rt::computeGridDistanceField(view, destination, plain), start);
    ASSERT_GE(hugging.size(), 2u);
    auto meanImportance = [&](const std::vector<std::uint32_t>& p) {
        double sum = 0.0;
        for (std::uint32_t v : p) sum += view.importance(v);
        return sum / static_cast<double>(p.size());
    };
    EXPECT_GT(meanImportance(path), meanImportance(hugging) + 0.05);

    // Step-free: no stair vertex is reached, the first floor still is (by the elevator).
    rt::GridFieldOptions stepFree;
    stepFree.stepFree = true;
    const rt::GridDistanceField wheel = rt::computeGridDistanceField(view, destination, stepFree);
    ASSERT_TRUE(wheel.ok);
    for (std::uint32_t v = 0; v < view.vertices.size(); ++v)
        if (view.surfaceClass(v) == rt::NavSurfaceClass::Stair) EXPECT_FALSE(std::isfinite(wheel.distance[v]));
    EXPECT_TRUE(std::isfinite(wheel.distance[start]));

    EXPECT_FALSE(rt::computeGridDistanceField(view, {500.0, 500.0, 0.0}).ok);
    EXPECT_FALSE(rt::computeGridDistanceField(rt::NavGridView{}, destination).ok);
}

}  // namespace
}  // namespace libfloor
