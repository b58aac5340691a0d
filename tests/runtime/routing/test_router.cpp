// SPDX-License-Identifier: GPL-3.0-or-later
// Routes on navigation meshes built with libfloor: they stay on the mesh, pass doors, respect
// profiles, closures and restrictions, say why when there is no route, and are as short as the
// exact shortest path on geometry where that is known.
#include "routing_test_maps.hpp"

#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace libfloor {
namespace {

using rt::RouteMove;
using rt::RouteProfile;
using rt::RouteQuery;
using rt::RouteResult;
using rt::RouteStatus;
using test::box;
using test::twoStoreys;

RouteQuery query(double x0, double y0, int f0, double x1, double y1, int f1, RouteProfile profile = RouteProfile::Default) {
    RouteQuery q;
    q.from = {x0, y0, f0, std::nullopt};
    q.to = {x1, y1, f1, std::nullopt};
    q.profile = profile;
    return q;
}

bool uses(const RouteResult& r, RouteMove move) {
    for (std::size_t i = 0; i + 1 < r.points.size(); ++i)
        if (r.points[i].move == move) return true;
    return false;
}

// Every stretch on foot is a straight line on the mesh; rides keep x, y and change floor.
void expectOnMesh(const rt::Router& router, const RouteResult& r) {
    ASSERT_GE(r.points.size(), 2u);
    for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
        const rt::RoutePoint &a = r.points[i], &b = r.points[i + 1];
        if (a.move == RouteMove::Elevator) {
            EXPECT_NEAR(a.x, b.x, 1e-9);
            EXPECT_NEAR(a.y, b.y, 1e-9);
            EXPECT_NE(a.floor, b.floor);
            continue;
        }
        const rt::MoveResult move = router.locator().moveOnMesh({a.x, a.y, a.z}, a.triangle, b.x, b.y);
        EXPECT_EQ(move.outcome, rt::MoveOutcome::Reached) << "stretch " << i << " (" << a.x << ", " << a.y << ") -> (" << b.x << ", "
                                                          << b.y << ") leaves the mesh";
        EXPECT_NEAR(move.location.position.z, b.z, 0.05) << "stretch " << i << " ends on another level";
    }
}

double pathLength2d(const RouteResult& r) {
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < r.points.size(); ++i) length += std::hypot(r.points[i + 1].x - r.points[i].x, r.points[i + 1].y - r.points[i].y);
    return length;
}

TEST(Router, RoomWithAPillarMatchesTheExactShortestPath) {
    // 10 m x 10 m with a 2 m square pillar in the middle: from (1, 5) to (9, 5) the shortest way
    // bends around two corners of the pillar: 2 * sqrt(3² + 1²) + 2.
    const auto m = test::routingMapOfPolygon(box(0, 0, 10, 10), {box(4, 4, 6, 6)});
    rt::RouterSettings exact;
    exact.clearance = 0.0;
    const rt::Router router(m->map(), exact);
    const RouteResult r = router.route(query(1, 5, 0, 9, 5, 0));
    ASSERT_TRUE(r.ok()) << r.message;
    const double shortest = 2 * std::sqrt(10.0) + 2;
    EXPECT_NEAR(r.length, shortest, 0.01 * shortest);
    EXPECT_NEAR(r.time, r.length / exact.walkingSpeed, 1e-9);
    expectOnMesh(router, r);

    // With a clearance the path keeps off the pillar's corners and gets a little longer.
    rt::RouterSettings margin;
    margin.clearance = 0.3;
    const rt::Router kept(m->map(), margin);
    const RouteResult k = kept.route(query(1, 5, 0, 9, 5, 0));
    ASSERT_TRUE(k.ok()) << k.message;
    EXPECT_GT(k.length, r.length);
    EXPECT_LT(k.length, shortest + 1.0);
    for (const rt::RoutePoint& p : k.points)
        for (Vec2 corner : box(4, 4, 6, 6)) EXPECT_GE(std::hypot(p.x - corner.x, p.y - corner.y), 0.3 - 1e-6);
    expectOnMesh(kept, k);
}

TEST(Router, LShapedCorridorBendsAtTheInnerCorner) {
    const auto m = test::routingMapOfPolygon({{0, 0}, {10, 0}, {10, 10}, {8, 10}, {8, 2}, {0, 2}}, {});
    rt::RouterSettings exact;
    exact.clearance = 0.0;
    const rt::Router router(m->map(), exact);
    const RouteResult r = router.route(query(1, 1, 0, 9, 9, 0));
    ASSERT_TRUE(r.ok()) << r.message;
    const double shortest = 2 * std::sqrt(50.0);  // via the corner (8, 2)
    EXPECT_NEAR(r.length, shortest, 0.01 * shortest);
    ASSERT_EQ(r.points.size(), 3u);  // no bend but at the corner
    EXPECT_NEAR(r.points[1].x, 8.0, 1e-6);
    EXPECT_NEAR(r.points[1].y, 2.0, 1e-6);
    expectOnMesh(router, r);
}

// Random pairs on both samples (the museum has a spiral stair and a ramp): every stretch of
// every route is a straight line on the mesh.
void expectRandomRoutesOnMesh(const std::string& sample, int pairs) {
    const auto m = test::routingMapOfBuilding(test::loadSampleBuilding(sample));
    ASSERT_FALSE(m->mesh.triangles.empty());
    const rt::Router router(m->map());
    const rt::NavMeshSampler sampler(m->mesh.view());
    std::mt19937_64 random(7);
    auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
    for (int i = 0; i < pairs; ++i) {
        const rt::NavLocation a = sampler.sample(uniform(), uniform(), uniform());
        const rt::NavLocation b = sampler.sample(uniform(), uniform(), uniform());
        RouteQuery q;
        q.from = {a.position.x, a.position.y, m->mesh.triangles[a.triangle].floor, a.position.z};
        q.to = {b.position.x, b.position.y, m->mesh.triangles[b.triangle].floor, b.position.z};
        q.allowRestricted = true;
        const RouteResult r = router.route(q);
        ASSERT_TRUE(r.ok()) << sample << " pair " << i << ": " << r.message;
        expectOnMesh(router, r);
        EXPECT_GE(r.length, std::hypot(b.position.x - a.position.x, b.position.y - a.position.y) - 1e-6);
        EXPECT_NEAR(r.points.front().x, a.position.x, 1e-9);
        EXPECT_NEAR(r.points.back().y, b.position.y, 1e-9);
    }
}

TEST(Router, RandomRoutesStayOnTheMesh) {
    expectRandomRoutesOnMesh("office", 80);
    expectRandomRoutesOnMesh("museum", 80);
}

TEST(Router, RoutesPassThroughDoors) {
    const auto m = test::routingMapOfBuilding(test::loadSampleBuilding("office"));
    const rt::Router router(m->map());
    // From an office south of the corridor to the kitchen: out through the office's door,
    // along the corridor, in through the kitchen's door.
    const Floor& f0 = m->building.floors[0];
    auto centreOf = [&](const std::string& roomId) {
        for (const Room& room : f0.rooms)
            if (room.id == roomId) {
                Vec2 c{0, 0};
                for (Vec2 p : room.points) c = c + p;
                return c * (1.0 / static_cast<double>(room.points.size()));
            }
        return Vec2{0, 0};
    };
    const Vec2 office = centreOf("F0-room-2"), kitchen = centreOf("F0-room-5");
    const RouteResult r = router.route(query(office.x, office.y, 0, kitchen.x, kitchen.y, 0));
    ASSERT_TRUE(r.ok()) << r.message;
    int doors = 0;
    for (std::size_t i = 0; i + 1 < r.points.size(); ++i)
        if (r.points[i].move == RouteMove::Door && (i == 0 || r.points[i - 1].move != RouteMove::Door)) ++doors;
    EXPECT_GE(doors, 2);
    expectOnMesh(router, r);
}

TEST(Router, TakesTheStairsOrTheElevatorAndStepFreeNeverUsesStairs) {
    const auto m = test::routingMapOfBuilding(twoStoreys(true));
    const rt::Router router(m->map());
    const RouteResult walk = router.route(query(8.5, 4.5, 0, 8.5, 4.5, 1));
    ASSERT_TRUE(walk.ok()) << walk.message;
    EXPECT_TRUE(uses(walk, RouteMove::Stairs));
    EXPECT_FALSE(uses(walk, RouteMove::Elevator));
    EXPECT_NEAR(walk.points.back().z, 3.0, 1e-3);
    expectOnMesh(router, walk);

    const RouteResult wheel = router.route(query(8.5, 4.5, 0, 8.5, 4.5, 1, RouteProfile::StepFree));
    ASSERT_TRUE(wheel.ok()) << wheel.message;
    EXPECT_FALSE(uses(wheel, RouteMove::Stairs));
    EXPECT_TRUE(uses(wheel, RouteMove::Elevator));
    EXPECT_GT(wheel.time, router.settings().elevatorWaitTime);
    expectOnMesh(router, wheel);

    // The elevator out of service: the default route still has the stairs, the step-free one fails
    // and names the stairs.
    RouteQuery closed = query(8.5, 4.5, 0, 8.5, 4.5, 1, RouteProfile::StepFree);
    closed.closedElements = {"lift"};
    const RouteResult none = router.route(closed);
    EXPECT_EQ(none.status, RouteStatus::NoRoute);
    EXPECT_NE(none.message.find("no step-free route"), std::string::npos) << none.message;
    EXPECT_NE(none.message.find("floor 'U' is reachable only through"), std::string::npos) << none.message;
    EXPECT_NE(none.message.find("stairs 'stair'"), std::string::npos) << none.message;
    EXPECT_NE(none.message.find("elevator 'lift' (closed)"), std::string::npos) << none.message;
    closed.profile = RouteProfile::Default;
    EXPECT_TRUE(router.route(closed).ok());

    // Closed stairs: the default route takes the elevator.
    RouteQuery noStairs = query(8.5, 4.5, 0, 8.5, 4.5, 1);
    noStairs.closedElements = {"stair"};
    const RouteResult lift = router.route(noStairs);
    ASSERT_TRUE(lift.ok()) << lift.message;
    EXPECT_TRUE(uses(lift, RouteMove::Elevator));
    EXPECT_FALSE(uses(lift, RouteMove::Stairs));
}

TEST(Router, StepFreeFailsClearlyWithoutAnElevator) {
    const auto m = test::routingMapOfBuilding(twoStoreys(false));
    const rt::Router router(m->map());
    EXPECT_TRUE(router.route(query(8.5, 4.5, 0, 8.5, 4.5, 1)).ok());
    const RouteResult r = router.route(query(8.5, 4.5, 0, 8.5, 4.5, 1, RouteProfile::StepFree));
    EXPECT_EQ(r.status, RouteStatus::NoRoute);
    EXPECT_EQ(r.message, "no step-free route: floor 'U' is reachable only through stairs 'stair' (stairs are not step-free)");
}

TEST(Router, StepFreeNeedsWideEnoughDoors) {
    // The upper floor's door is 0.7 m: a walker passes, a step-free route cannot.
    const auto m = test::routingMapOfBuilding(twoStoreys(true, 0.75));
    const rt::Router router(m->map());
    EXPECT_TRUE(router.route(query(2, 1, 1, 8.5, 4.5, 1)).ok());
    const RouteResult r = router.route(query(2, 1, 1, 8.5, 4.5, 1, RouteProfile::StepFree));
    EXPECT_EQ(r.status, RouteStatus::NoRoute);
    EXPECT_NE(r.message.find("door 'U-door' (0.75 m wide, step-free needs 0.80 m)"), std::string::npos) << r.message;
}

TEST(Router, ClosuresAndRestrictedAreasAreRespected) {
    const auto m = test::routingMapOfBuilding(test::loadSampleBuilding("office"));
    const rt::Router router(m->map());
    // Into the server room (restricted) only with allowRestricted.
    const Floor& f0 = m->building.floors[0];
    const Room* server = nullptr;
    for (const Room& room : f0.rooms)
        if (room.id == "F0-room-1") server = &room;
    ASSERT_NE(server, nullptr);
    Vec2 c{0, 0};
    for (Vec2 p : server->points) c = c + p;
    c = c * (1.0 / static_cast<double>(server->points.size()));
    RouteQuery q = query(15, 7.5, 0, c.x, c.y, 0);
    const RouteResult denied = router.route(q);
    EXPECT_EQ(denied.status, RouteStatus::NoRoute) << denied.message;
    EXPECT_EQ(denied.message, "no route: the destination is reachable only through door 'F0-door-2' (restricted)");
    q.allowRestricted = true;
    EXPECT_TRUE(router.route(q).ok());
    // Out of it is always allowed.
    EXPECT_TRUE(router.route(query(c.x, c.y, 0, 15, 7.5, 0)).ok());

    // A closed door that is the only way between two rooms.
    const auto two = test::routingMapOfBuilding(twoStoreys(false));
    const rt::Router small(two->map());
    RouteQuery across = query(2, 1, 0, 8.5, 1, 0);
    ASSERT_TRUE(small.route(across).ok());
    across.closedElements = {"G-door"};
    const RouteResult blocked = small.route(across);
    EXPECT_EQ(blocked.status, RouteStatus::NoRoute);
    EXPECT_EQ(blocked.message, "no route: the destination is reachable only through door 'G-door' (closed)");
    across.closedElements = {"no-such-element"};
    const RouteResult bad = small.route(across);
    EXPECT_EQ(bad.status, RouteStatus::BadQuery);
    EXPECT_EQ(bad.message, "unknown element id 'no-such-element' in the closures");
}

TEST(Router, BadEndpointsAreReportedNotCrashed) {
    const auto m = test::routingMapOfBuilding(twoStoreys(true));
    const rt::Router router(m->map());
    EXPECT_EQ(router.route(query(2, 1, 0, 2, 1, 7)).status, RouteStatus::BadQuery);
    EXPECT_EQ(router.route(query(2, 1, -1, 2, 1, 0)).status, RouteStatus::BadQuery);
    const RouteResult off = router.route(query(50, 50, 0, 2, 1, 0));
    EXPECT_EQ(off.status, RouteStatus::StartOffMesh);
    EXPECT_NE(off.message.find("(50.00, 50.00) on floor 'G'"), std::string::npos) << off.message;
    EXPECT_EQ(router.route(query(2, 1, 0, std::nan(""), 1, 0)).status, RouteStatus::DestinationOffMesh);
    // A point just inside the eroded margin along a wall snaps onto the mesh.
    const RouteResult snapped = router.route(query(0.05, 1, 0, 2, 1, 0));
    EXPECT_TRUE(snapped.ok()) << snapped.message;
    // Same point: a route of zero length.
    const RouteResult here = router.route(query(2, 1, 0, 2, 1, 0));
    ASSERT_TRUE(here.ok());
    EXPECT_NEAR(here.length, 0.0, 1e-9);
    // An empty map, and one whose indices point outside their arrays.
    const rt::Router empty(rt::RoutingMap{});
    EXPECT_EQ(empty.route(query(0, 0, 0, 1, 1, 0)).status, RouteStatus::BadQuery);
    std::vector<rt::NavTriangle> broken(m->mesh.triangles.begin(), m->mesh.triangles.end());
    broken[3].neighbour[1] = static_cast<std::int32_t>(broken.size() + 5);
    rt::RoutingMap bad = m->map();
    bad.mesh.triangles = broken;
    const rt::Router damaged(bad);
    const RouteResult refused = damaged.route(query(2, 1, 0, 8.5, 1, 0));
    EXPECT_EQ(refused.status, RouteStatus::BadQuery);
    EXPECT_NE(refused.message.find("triangle 3 names neighbour"), std::string::npos) << refused.message;
}

TEST(Router, OneWayEscalatorsAreOnlyRiddenTheirWay) {
    Building b = twoStoreys(false);
    b.stairs[0].kind = StairKind::Escalator;
    b.stairs[0].direction = EscalatorDirection::Up;
    const auto m = test::routingMapOfBuilding(b);
    const rt::Router router(m->map());
    const RouteResult up = router.route(query(8.5, 4.5, 0, 8.5, 4.5, 1));
    ASSERT_TRUE(up.ok()) << up.message;
    EXPECT_TRUE(uses(up, RouteMove::Escalator));
    const RouteResult down = router.route(query(8.5, 4.5, 1, 8.5, 4.5, 0));
    EXPECT_EQ(down.status, RouteStatus::NoRoute);
    EXPECT_NE(down.message.find("escalator 'stair' (runs the other way)"), std::string::npos) << down.message;
    const RouteResult avoid = router.route(query(8.5, 4.5, 0, 8.5, 4.5, 1, RouteProfile::AvoidEscalators));
    EXPECT_EQ(avoid.status, RouteStatus::NoRoute);
    EXPECT_NE(avoid.message.find("no route without escalators"), std::string::npos) << avoid.message;
}

}  // namespace
}  // namespace libfloor
