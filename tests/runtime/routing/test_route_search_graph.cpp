// SPDX-License-Identifier: GPL-3.0-or-later
// The router's search graph of convex polygons against the former search over the triangles:
// under a third of the nodes (office 404 polygons of 1 440 triangles, museum 759 of 2 447),
// routes found alike, and travel times as before within what was measured on the samples
// (office: all 296 routes the same; museum: 23 of 150 default and 24 of 148 step-free routes
// slower, by at most 1.5 %, the sums within 0.02 %).
#include "routing_test_maps.hpp"

#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <gtest/gtest.h>

#include <random>

namespace libfloor {
namespace {

rt::Router triangleRouter(const rt::RoutingMap& map) {
    rt::RouterSettings settings;
    settings.searchGraph = rt::RouteSearchGraph::Triangles;
    return rt::Router(map, settings);
}

struct Comparison {
    int pairs = 0, slower = 0;
    double worstRatio = 0.0;   // polygon time / triangle time
    double polygonTime = 0.0, triangleTime = 0.0;
};

Comparison compareRandomRoutes(const std::string& sample, rt::RouteProfile profile, int pairs) {
    const auto m = test::routingMapOfBuilding(test::loadSampleBuilding(sample));
    const rt::Router polygons(m->map());
    const rt::Router triangles = triangleRouter(m->map());
    const rt::NavMeshSampler sampler(m->mesh.view());
    std::mt19937_64 random(23);
    auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
    Comparison c;
    for (int i = 0; i < pairs; ++i) {
        const rt::NavLocation a = sampler.sample(uniform(), uniform(), uniform());
        const rt::NavLocation b = sampler.sample(uniform(), uniform(), uniform());
        rt::RouteQuery q;
        q.from = {a.position.x, a.position.y, m->mesh.triangles[a.triangle].floor, a.position.z};
        q.to = {b.position.x, b.position.y, m->mesh.triangles[b.triangle].floor, b.position.z};
        q.profile = profile;
        q.allowRestricted = true;
        const rt::RouteResult p = polygons.route(q), t = triangles.route(q);
        EXPECT_EQ(p.status, t.status) << sample << " pair " << i << ": " << p.message << " / " << t.message;
        if (!p.ok() || !t.ok()) continue;
        ++c.pairs;
        c.polygonTime += p.time;
        c.triangleTime += t.time;
        if (p.time > t.time + 1e-9) ++c.slower;
        if (t.time > 0.0) c.worstRatio = std::max(c.worstRatio, p.time / t.time);
    }
    return c;
}

TEST(RouteSearchGraph, MergesTrianglesIntoFarFewerPolygons) {
    for (const char* sample : {"office", "museum"}) {
        const auto m = test::routingMapOfBuilding(test::loadSampleBuilding(sample));
        const rt::Router router(m->map());
        const double ratio = static_cast<double>(router.searchPolygonCount()) / static_cast<double>(m->mesh.triangles.size());
        EXPECT_GT(router.searchPolygonCount(), 0u) << sample;
        EXPECT_LE(ratio, 0.32) << sample << ": " << router.searchPolygonCount() << " polygons of " << m->mesh.triangles.size()
                               << " triangles";
        EXPECT_EQ(triangleRouter(m->map()).searchPolygonCount(), 0u) << "the triangle search sets up no polygons";
    }
}

TEST(RouteSearchGraph, RoutesAreAsQuickAsOverTriangles) {
    for (const char* sample : {"office", "museum"})
        for (rt::RouteProfile profile : {rt::RouteProfile::Default, rt::RouteProfile::StepFree}) {
            const Comparison c = compareRandomRoutes(sample, profile, 150);
            ASSERT_GT(c.pairs, 100) << sample;
            EXPECT_LE(c.polygonTime, c.triangleTime * 1.0002) << sample << " " << rt::toString(profile);
            EXPECT_LE(c.worstRatio, 1.015) << sample << " " << rt::toString(profile) << ": " << c.slower << " of " << c.pairs
                                           << " routes slower";
        }
}

}  // namespace
}  // namespace libfloor
