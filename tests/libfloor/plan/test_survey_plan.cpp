// SPDX-License-Identifier: GPL-3.0-or-later
// The survey plan on synthetic buildings whose answer is known: a corridor walked only at one
// end gets its survey places along the rest of it (either end); the route visits every chosen
// place in corridor order and its length is the sum of the router's legs; the same input gives
// the same plan and picture. On the two-floor office sample one route covers both floors,
// joined up the stairs, and the pictures mark where it changes floor.
#include "plan_test_support.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/plan/accuracy_map.hpp>
#include <libfloor/plan/survey_plan.hpp>
#include <libfloor/plan/survey_svg.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace libfloor {
namespace {

// The corridor of the placement tests, one access point in its middle heard all along it
// (given parameters: P0 −40 dBm, exponent 3, −83.4 dBm at the ends), and one walk along its
// stretch [from, to] with a scan per metre, readings as the model says.
constexpr Vec3 kApPosition{30.0, 1.5, 2.5};
Building walkedCorridor(double from, double to) {
    Building b = test::wallsAround("survey-corridor", test::kCorridorLengthM, 3.0, {{kApPosition.x, kApPosition.y}});
    WifiModelParams params;
    params.model = "ldcw";
    params.position = kApPosition;
    params.floor = "f0";
    params.txPower = -40.0;
    params.exponent = 3.0;
    b.accessPoints[0].models.push_back(params);
    ReferenceWalk walk;
    walk.id = "walk-1";
    walk.floor = "f0";
    const double step = to > from ? 1.0 : -1.0;
    const int scans = static_cast<int>(std::lround(std::abs(to - from))) + 1;
    walk.waypoints = {{0, {from, 1.5}}, {static_cast<std::int64_t>(scans - 1) * 1000, {to, 1.5}}};
    for (int i = 0; i < scans; ++i) {
        const double x = from + step * i;
        const double d = std::sqrt((x - kApPosition.x) * (x - kApPosition.x) + (1.2 - kApPosition.z) * (1.2 - kApPosition.z));
        WifiScan scan;
        scan.timeMs = static_cast<std::int64_t>(i) * 1000;
        scan.readings.push_back({b.accessPoints[0].bssids[0], std::round(-40.0 - 30.0 * std::log10(d)), 2437});
        walk.scans.push_back(scan);
    }
    b.walks.push_back(walk);
    return b;
}

struct Surveyed {
    std::vector<std::byte> bytes;
    rt::MapBundle bundle;
    AccuracyModel model;
    SurveyPrior prior;
};

void build(const Building& building, Surveyed& out) {
    const MapBuildResult built = buildMapBundle(building);
    ASSERT_TRUE(built.ok) << (built.diagnostics.empty() ? "" : built.diagnostics.front().message);
    out.bytes = built.bundle;
    ASSERT_EQ(out.bundle.open(out.bytes), rt::Status::Ok) << out.bundle.detail();
    out.model = prepareAccuracyModel(out.bundle, AccuracyMapOptions{});
    for (const MapBuildSurvey::Place& p : built.survey.places) out.prior.places.push_back({p.floor, {p.x, p.y}});
    out.prior.fitted = built.survey.corrected;
    out.prior.lengthScale = built.survey.lengthScale;
    out.prior.signalVariance = built.survey.signalVariance;
    out.prior.noiseVariance = built.survey.noiseVariance;
}

void printPlan(const char* title, const SurveyPlan& plan) {
    std::printf("%s: %zu places so far, variance %.3f -> %.3f dB2\n", title, plan.prior.places.size(),
                plan.floors[0].varianceBeforeDb2, plan.floors[0].varianceAfterDb2);
    for (const SurveyPlace& p : plan.places) std::printf("  (%.2f, %.2f) -%.3f dB2\n", p.position.x, p.position.y, p.reductionDb2);
    std::printf("  route %.2f m over %zu legs\n", plan.route.lengthM, plan.route.legs.size());
}

TEST(SurveyPlan, CorridorWalkedAtOneEndGetsItsPlacesAlongTheRest) {
    // West end walked: x ∈ [1, 12]; then the mirror image, the east end x ∈ [48, 59].
    for (const bool west : {true, false}) {
        Surveyed s;
        ASSERT_NO_FATAL_FAILURE(build(west ? walkedCorridor(1.0, 12.0) : walkedCorridor(59.0, 48.0), s));
        ASSERT_EQ(s.prior.places.size(), 12u);  // one walk: no correction, the places are still the survey
        EXPECT_FALSE(s.prior.fitted);
        SurveyPlanOptions options;
        options.places = 5;
        const SurveyPlan plan = planSurvey(s.bundle, s.model, s.prior, options);
        printPlan(west ? "corridor walked at its west end" : "corridor walked at its east end", plan);
        ASSERT_EQ(plan.places.size(), 5u);
        const auto fromWalk = [&](const SurveyPlace& p) { return west ? p.position.x - 12.0 : 48.0 - p.position.x; };
        // The first place at least two length scales (10 m) from the walk (the middle of the
        // unwalked stretch, where a reference's reach is not cut by the walk or the end wall),
        // all of them off the walked stretch by more than a length scale (5 m) and at least the
        // spacing apart, on average in the far half.
        EXPECT_GT(fromWalk(plan.places[0]), 10.0);
        double meanFromWalk = 0.0;
        for (std::size_t i = 0; i < plan.places.size(); ++i) {
            meanFromWalk += fromWalk(plan.places[i]) / static_cast<double>(plan.places.size());
            EXPECT_GT(fromWalk(plan.places[i]), 5.0) << "place " << i + 1;
            for (std::size_t j = 0; j < i; ++j)
                EXPECT_GE(std::hypot(plan.places[i].position.x - plan.places[j].position.x,
                                     plan.places[i].position.y - plan.places[j].position.y),
                          SurveyPlanOptions{}.spacingM);
            if (i > 0) EXPECT_LE(plan.places[i].reductionDb2, plan.places[i - 1].reductionDb2 + 1e-12);
        }
        EXPECT_GT(meanFromWalk, 0.5 * test::kCorridorLengthM - 12.0);
        // The map agrees: the sample of largest value is off the walk, the walked samples have the least.
        const auto best = std::max_element(plan.sampleValue.begin(), plan.sampleValue.end()) - plan.sampleValue.begin();
        const Vec2 top = s.model.centroid[s.model.sampleTriangle[static_cast<std::size_t>(best)]];
        EXPECT_GT(west ? top.x - 12.0 : 48.0 - top.x, 5.0);
        EXPECT_LT(plan.floors[0].varianceAfterDb2, plan.floors[0].varianceBeforeDb2);
    }
}

TEST(SurveyPlan, RouteVisitsEveryPlaceAndItsLengthIsTheSumOfRouterLegs) {
    Surveyed s;
    ASSERT_NO_FATAL_FAILURE(build(walkedCorridor(1.0, 12.0), s));
    const SurveyPlan plan = planSurvey(s.bundle, s.model, s.prior, SurveyPlanOptions{});
    const SurveyRoute& route = plan.route;
    EXPECT_EQ(route.floors, std::vector<std::uint16_t>{0});
    EXPECT_TRUE(route.floorChanges.empty());
    ASSERT_EQ(route.floorLengthM.size(), 1u);
    EXPECT_EQ(route.floorLengthM[0], route.lengthM);
    std::vector<std::size_t> visited = route.order;
    std::sort(visited.begin(), visited.end());
    std::vector<std::size_t> all(plan.places.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    EXPECT_EQ(visited, all);
    ASSERT_EQ(route.legs.size(), route.order.size() - 1);
    EXPECT_TRUE(route.complete);
    const rt::Router router = rt::Router::fromBundle(s.bundle);
    double sum = 0.0;
    for (std::size_t k = 0; k < route.legs.size(); ++k) {
        const SurveyLeg& leg = route.legs[k];
        EXPECT_EQ(leg.from, route.order[k]);
        EXPECT_EQ(leg.to, route.order[k + 1]);
        rt::RouteQuery q;
        q.from = {plan.places[leg.from].position.x, plan.places[leg.from].position.y, 0, std::nullopt};
        q.to = {plan.places[leg.to].position.x, plan.places[leg.to].position.y, 0, std::nullopt};
        q.allowRestricted = true;
        const rt::RouteResult r = router.route(q);
        ASSERT_TRUE(r.ok()) << r.message;
        EXPECT_EQ(leg.lengthM, r.length);
        ASSERT_GE(leg.points.size(), 2u);
        EXPECT_NEAR(leg.points.front().x, plan.places[leg.from].position.x, 1e-3);
        EXPECT_NEAR(leg.points.back().x, plan.places[leg.to].position.x, 1e-3);
        sum += r.length;
    }
    EXPECT_DOUBLE_EQ(route.lengthM, sum);
    // Along a corridor the shortest open path walks the places in x order: its length is the
    // span between the outermost two (plus the router's small detours around nothing).
    double lo = 1e9, hi = -1e9;
    for (const SurveyPlace& p : plan.places) {
        lo = std::min(lo, p.position.x);
        hi = std::max(hi, p.position.x);
    }
    std::printf("route %.2f m through %zu places spanning %.2f m\n", route.lengthM, plan.places.size(), hi - lo);
    EXPECT_LT(route.lengthM, (hi - lo) + 0.05 * (hi - lo));
    for (std::size_t k = 0; k + 2 < route.order.size(); ++k) {
        const double a = plan.places[route.order[k]].position.x, b = plan.places[route.order[k + 1]].position.x,
                     c = plan.places[route.order[k + 2]].position.x;
        EXPECT_TRUE((a < b && b < c) || (a > b && b > c)) << "leg " << k;
    }
}

TEST(SurveyPlan, SameInputGivesTheSamePlanAndPicture) {
    Surveyed a, b;
    ASSERT_NO_FATAL_FAILURE(build(walkedCorridor(1.0, 12.0), a));
    ASSERT_NO_FATAL_FAILURE(build(walkedCorridor(1.0, 12.0), b));
    EXPECT_EQ(a.bytes, b.bytes);
    const SurveyPlan pa = planSurvey(a.bundle, a.model, a.prior), pb = planSurvey(b.bundle, b.model, b.prior);
    ASSERT_EQ(pa.places.size(), pb.places.size());
    for (std::size_t i = 0; i < pa.places.size(); ++i) {
        EXPECT_EQ(pa.places[i].position.x, pb.places[i].position.x);
        EXPECT_EQ(pa.places[i].position.y, pb.places[i].position.y);
        EXPECT_EQ(pa.places[i].reductionDb2, pb.places[i].reductionDb2);
    }
    EXPECT_EQ(pa.sampleValue, pb.sampleValue);
    const std::string svg = surveySvg(a.bundle, a.model, pa, 0);
    EXPECT_EQ(svg, surveySvg(b.bundle, b.model, pb, 0));
    // What the picture draws: a numbered marker per chosen place, a dot per survey place so far,
    // a polyline per routed leg, all on the one floor.
    const auto count = [&](const std::string& needle) {
        std::size_t n = 0;
        for (std::size_t at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
        return n;
    };
    std::size_t legs = 0;
    for (const SurveyLeg& leg : pa.route.legs) legs += leg.points.size() >= 2 ? 1 : 0;
    ASSERT_FALSE(pa.places.empty());
    EXPECT_EQ(count("r=\"5\""), pa.places.size());
    EXPECT_EQ(count("r=\"1.5\""), pa.prior.places.size());
    EXPECT_EQ(count("<polyline"), legs);
    EXPECT_GT(legs, 0u);
    for (std::size_t i = 0; i < pa.places.size(); ++i)
        EXPECT_NE(svg.find(">" + std::to_string(i + 1) + "</text>"), std::string::npos) << "place " << i + 1;
    EXPECT_EQ(count("class=\"floor-change\""), 0u);  // one floor
    EXPECT_EQ(surveySvg(a.bundle, a.model, pa, 1), "");    // no such floor
}

// The office sample without its references (office-base: two floors joined by stairs and an elevator, no
// survey yet, so the assumed prior spreads the places over both floors): one route through
// every place, the ground floor's first, then the first floor's, joined by the router up the
// stairs; the floor change is named and drawn on both floors' pictures.
TEST(SurveyPlan, OneRouteJoinsTheTwoFloorsOfTheOfficeUpTheStairs) {
    const LoadResult loaded = loadFloorplan(FLOOR_SOURCE_DIR "/samples/office/office-base.floorplan.json");
    ASSERT_TRUE(loaded.building) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics.front().message);
    Surveyed s;
    ASSERT_NO_FATAL_FAILURE(build(*loaded.building, s));
    ASSERT_EQ(s.model.floorIds, (std::vector<std::string>{"F0", "F1"}));
    const SurveyPlan plan = planSurvey(s.bundle, s.model, s.prior, SurveyPlanOptions{});
    const SurveyRoute& route = plan.route;
    std::size_t onFloor[2] = {0, 0};
    for (const SurveyPlace& p : plan.places) ++onFloor[p.floor];
    std::printf("office-base: %zu places (%zu on F0, %zu on F1), route %.2f m (F0 %.2f m, F1 %.2f m)\n", plan.places.size(),
                onFloor[0], onFloor[1], route.lengthM, route.floorLengthM[0], route.floorLengthM[1]);
    ASSERT_GT(onFloor[0], 0u);
    ASSERT_GT(onFloor[1], 0u);
    EXPECT_EQ(route.floors, (std::vector<std::uint16_t>{0, 1}));
    ASSERT_EQ(route.order.size(), plan.places.size());
    std::vector<std::size_t> visited = route.order;
    std::sort(visited.begin(), visited.end());
    for (std::size_t i = 0; i < visited.size(); ++i) EXPECT_EQ(visited[i], i);
    // Floor by floor: F0's places first.
    for (std::size_t k = 0; k < route.order.size(); ++k)
        EXPECT_EQ(plan.places[route.order[k]].floor, k < onFloor[0] ? 0 : 1) << "stop " << k;
    ASSERT_EQ(route.legs.size(), route.order.size() - 1);
    EXPECT_TRUE(route.complete);
    double sum = 0.0, within = 0.0;
    for (const SurveyLeg& leg : route.legs) {
        ASSERT_TRUE(leg.routed);
        sum += leg.lengthM;
        if (plan.places[leg.from].floor == plan.places[leg.to].floor) within += leg.lengthM;
    }
    EXPECT_DOUBLE_EQ(route.lengthM, sum);
    EXPECT_DOUBLE_EQ(route.floorLengthM[0] + route.floorLengthM[1], within);

    // The one floor change: on the leg from F0's last place to F1's first, through the elevator.
    ASSERT_EQ(route.floorChanges.size(), 1u);
    const SurveyFloorChange& change = route.floorChanges[0];
    const std::size_t connector = onFloor[0] - 1;
    EXPECT_EQ(change.leg, connector);
    EXPECT_EQ(change.fromFloor, 0);
    EXPECT_EQ(change.toFloor, 1);
    // The router's default profile takes the main stairs (stair-1: its foot at (16.40, 12.00) on
    // F0, 1.2 m wide, its head at (22.64, 12.00) on F1), not the elevator.
    EXPECT_EQ(change.move, rt::RouteMove::Stairs);
    EXPECT_EQ(change.via, "stair-1");
    EXPECT_NEAR(change.from.x, 16.40, 0.05);
    EXPECT_NEAR(change.from.y, 12.00, 0.6);
    EXPECT_NEAR(change.to.x, 22.64, 0.05);
    EXPECT_NEAR(change.to.y, 12.00, 0.6);
    const SurveyLeg& leg = route.legs[connector];
    EXPECT_EQ(leg.points[change.point].floor, 0);
    EXPECT_EQ(leg.points[change.endPoint].floor, 1);
    std::printf("floor change on leg %zu (place %zu -> %zu, %.2f m): %s '%s' at (%.2f, %.2f)\n", change.leg, leg.from + 1,
                leg.to + 1, leg.lengthM, std::string(rt::toString(change.move)).c_str(), change.via.c_str(), change.from.x,
                change.from.y);

    // Each floor's path walked the way that makes the connection shortest: no other pair of ends
    // of the two floors' paths is nearer by the router.
    const rt::Router router = rt::Router::fromBundle(s.bundle);
    const auto between = [&](std::size_t a, std::size_t b) {
        rt::RouteQuery q;
        q.from = {plan.places[a].position.x, plan.places[a].position.y, plan.places[a].floor, std::nullopt};
        q.to = {plan.places[b].position.x, plan.places[b].position.y, plan.places[b].floor, std::nullopt};
        q.allowRestricted = true;
        const rt::RouteResult r = router.route(q);
        EXPECT_TRUE(r.ok()) << r.message;
        return r.length;
    };
    EXPECT_EQ(leg.lengthM, between(leg.from, leg.to));
    const std::size_t ends0[2] = {route.order.front(), route.order[connector]};
    const std::size_t ends1[2] = {route.order[connector + 1], route.order.back()};
    for (std::size_t a : ends0)
        for (std::size_t b : ends1) EXPECT_LE(leg.lengthM, between(a, b) + 1e-9) << a << " -> " << b;

    // The pictures: F0's marks where the route leaves for F1, F1's where it arrives; the route's
    // stretches drawn on each floor.
    const std::string f0 = surveySvg(s.bundle, s.model, plan, 0), f1 = surveySvg(s.bundle, s.model, plan, 1);
    const auto count = [](const std::string& svg, const std::string& needle) {
        std::size_t n = 0;
        for (std::size_t at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count(f0, "class=\"floor-change\""), 1u);
    EXPECT_EQ(count(f1, "class=\"floor-change\""), 1u);
    EXPECT_NE(f0.find("↑ F1 (stairs stair-1)"), std::string::npos);
    EXPECT_NE(f1.find("from F0 (stairs stair-1)"), std::string::npos);
    EXPECT_NE(f0.find("m through floors F0 → F1; orange: where it changes floor"), std::string::npos);
    EXPECT_GT(count(f0, "<polyline"), 0u);
    EXPECT_GT(count(f1, "<polyline"), 0u);
    EXPECT_EQ(f0, surveySvg(s.bundle, s.model, planSurvey(s.bundle, s.model, s.prior, SurveyPlanOptions{}), 0));
}

TEST(SurveyPlan, OptionsOutOfRangeAreNamed) {
    SurveyPlanOptions o;
    EXPECT_EQ(checkSurveyPlanOptions(o), "");
    o.places = 1000;
    EXPECT_NE(checkSurveyPlanOptions(o).find("places"), std::string::npos);
    o = {};
    o.spacingM = -1.0;
    EXPECT_NE(checkSurveyPlanOptions(o).find("spacing"), std::string::npos);
    o = {};
    o.lengthScaleM = 0.0;
    EXPECT_NE(checkSurveyPlanOptions(o).find("length scale"), std::string::npos);
    o = {};
    o.minShareOfFirst = 2.0;
    EXPECT_NE(checkSurveyPlanOptions(o).find("share"), std::string::npos);
}

}  // namespace
}  // namespace libfloor
