// SPDX-License-Identifier: GPL-3.0-or-later
// The router on a map bundle as the phone opens it: places by name, instructions with
// landmarks, floor names in messages.
#include "routing_test_maps.hpp"

#include <libfloor/bundle/map_build.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/routing/route_instructions.hpp>
#include <libfloor_rt/routing/route_places.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>

namespace libfloor {
namespace {

struct OpenedBundle {
    std::vector<std::uint64_t> storage;  // 8-byte aligned bytes
    rt::MapBundle bundle;
};

std::unique_ptr<OpenedBundle> bundleOf(const Building& building) {
    MapBuildOptions options;
    options.includeGrid = false;
    const MapBuildResult built = buildMapBundle(building, options);
    if (!built.ok) return nullptr;
    auto out = std::make_unique<OpenedBundle>();
    out->storage.resize((built.bundle.size() + 7) / 8);
    std::memcpy(out->storage.data(), built.bundle.data(), built.bundle.size());
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(out->storage.data()), built.bundle.size());
    if (out->bundle.open(bytes) != rt::Status::Ok) return nullptr;
    return out;
}

std::unique_ptr<OpenedBundle> officeBundle() { return bundleOf(test::loadSampleBuilding("office")); }

std::string joined(const std::vector<rt::RouteInstruction>& instructions) {
    std::string text;
    for (const rt::RouteInstruction& i : instructions) text += i.text + "; ";
    return text;
}

TEST(RouteBundle, RoutesBetweenPlacesByNameWithInstructions) {
    const auto opened = officeBundle();
    ASSERT_NE(opened, nullptr);
    const rt::MapBundle& bundle = opened->bundle;
    const rt::Router router = rt::Router::fromBundle(bundle);
    const rt::ResolvedEndpoint from = rt::resolveRouteEndpoint("0.02 office", bundle.places(), bundle.metadata().floors);
    const rt::ResolvedEndpoint to = rt::resolveRouteEndpoint("F1-poi-1", bundle.places(), bundle.metadata().floors);
    ASSERT_TRUE(from.ok) << from.message;
    ASSERT_TRUE(to.ok) << to.message;
    rt::RouteQuery q;
    q.from = from.endpoint;
    q.to = to.endpoint;
    const rt::RouteResult route = router.route(q);
    ASSERT_TRUE(route.ok()) << route.message;
    const std::vector<rt::RouteInstruction> steps = rt::describeRoute(router, route, bundle.places(), to.label);
    const std::string text = joined(steps);
    EXPECT_NE(text.find("take the stairs 'stair-1' up to floor 'First floor'"), std::string::npos) << text;
    EXPECT_EQ(steps.front().kind, rt::InstructionKind::Walk) << text;
    EXPECT_EQ(steps.back().text, "arrive at Kitchen") << text;
    bool landmark = false;
    for (const rt::RouteInstruction& s : steps) landmark = landmark || (s.kind == rt::InstructionKind::Turn && !s.landmark.empty());
    EXPECT_TRUE(landmark) << text;
    double walked = 0.0;
    for (const rt::RouteInstruction& s : steps) walked += s.distance;
    EXPECT_NEAR(walked, route.length, 0.1 * route.length) << text;

    // Step-free: the elevator instead of the stairs; with the elevator closed, the message
    // names the floor and what is in the way.
    q.profile = rt::RouteProfile::StepFree;
    const rt::RouteResult wheel = router.route(q);
    ASSERT_TRUE(wheel.ok()) << wheel.message;
    EXPECT_NE(joined(rt::describeRoute(router, wheel, bundle.places())).find("take the elevator 'elevator-1' up to floor 'First floor'"),
              std::string::npos);
    q.closedElements = {"elevator-1"};
    const rt::RouteResult none = router.route(q);
    EXPECT_EQ(none.message,
              "no step-free route: floor 'First floor' is reachable only through elevator 'elevator-1' (closed) or stairs 'stair-1' "
              "(stairs are not step-free)");
}

TEST(RouteBundle, EndpointTextsAreCheckedAndExplained) {
    const auto opened = officeBundle();
    ASSERT_NE(opened, nullptr);
    const auto& places = opened->bundle.places();
    const auto& floors = opened->bundle.metadata().floors;
    const rt::ResolvedEndpoint xy = rt::resolveRouteEndpoint("12.5, 7.5, F1", places, floors);
    ASSERT_TRUE(xy.ok) << xy.message;
    EXPECT_EQ(xy.endpoint.floor, 1);
    EXPECT_EQ(rt::resolveRouteEndpoint("12.5,7.5,1", places, floors).endpoint.floor, 1);
    EXPECT_EQ(rt::resolveRouteEndpoint("12.5,7.5,first floor", places, floors).endpoint.floor, 1);
    EXPECT_EQ(rt::resolveRouteEndpoint("12.5,7.5,F9", places, floors).message,
              "unknown floor 'F9' in '12.5,7.5,F9' (floors: 0 'F0', 1 'F1')");
    EXPECT_EQ(rt::resolveRouteEndpoint("12.5,x,F1", places, floors).message,
              "'12.5,x,F1' is not X,Y,FLOOR (three fields, numbers for X and Y) nor a place name");
    EXPECT_FALSE(rt::resolveRouteEndpoint("12.5,7.5", places, floors).ok);
    EXPECT_EQ(rt::resolveRouteEndpoint("Kitchen", places, floors).message,
              "'Kitchen' is ambiguous: Kitchen (F0-poi-1, floor 'Ground floor'), Kitchen (F1-poi-1, floor 'First floor'); give the id");
    EXPECT_EQ(rt::resolveRouteEndpoint("Sauna", places, floors).message, "no room or point of interest is called 'Sauna'");
    EXPECT_FALSE(rt::resolveRouteEndpoint("", places, floors).ok);
    const rt::ResolvedEndpoint partial = rt::resolveRouteEndpoint("storage", places, floors);
    EXPECT_FALSE(partial.ok);  // 0.12 and 1.12 Storage
    EXPECT_TRUE(rt::resolveRouteEndpoint("1.12 storage", places, floors).ok);
}

// The escalator's direction travels in the bundle's element table, so a router made from a
// bundle (as on the phone) refuses to ride it the wrong way.
TEST(RouteBundle, OneWayEscalatorKeepsItsDirectionInTheBundle) {
    Building building = test::twoStoreys(false);
    building.stairs[0].kind = StairKind::Escalator;
    building.stairs[0].direction = EscalatorDirection::Up;
    const auto opened = bundleOf(building);
    ASSERT_NE(opened, nullptr);
    const auto& elements = opened->bundle.navElements();
    const auto escalator = std::find_if(elements.begin(), elements.end(), [](const rt::NavElement& e) { return e.id == "stair"; });
    ASSERT_NE(escalator, elements.end());
    EXPECT_EQ(escalator->kind, rt::NavElementKind::Escalator);
    EXPECT_EQ(escalator->oneWay, 1);

    const rt::Router router = rt::Router::fromBundle(opened->bundle);
    rt::RouteQuery up;
    up.from = {8.5, 4.5, 0, std::nullopt};
    up.to = {8.5, 4.5, 1, std::nullopt};
    const rt::RouteResult ridden = router.route(up);
    EXPECT_TRUE(ridden.ok()) << ridden.message;
    rt::RouteQuery down;
    down.from = {8.5, 4.5, 1, std::nullopt};
    down.to = {8.5, 4.5, 0, std::nullopt};
    const rt::RouteResult refused = router.route(down);
    EXPECT_EQ(refused.status, rt::RouteStatus::NoRoute);
    EXPECT_NE(refused.message.find("runs the other way"), std::string::npos) << refused.message;
}

}  // namespace
}  // namespace libfloor
