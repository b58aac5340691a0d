// SPDX-License-Identifier: GPL-3.0-or-later
// Placement suggestions on synthetic buildings whose answer is known: a long corridor heard from
// one end gets its device at the other end; a building symmetric about its middle, heard only
// from the middle, gets a device off the axis (the side it is on is then told from its mirror);
// the written copy tags the devices "proposed", reads back and validates.
#include "plan_test_support.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/plan/accuracy_map.hpp>
#include <libfloor/plan/device_placement.hpp>
#include <libfloor/validate/validate.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stop_token>

namespace libfloor {
namespace {

struct Planned {
    std::vector<std::byte> bytes;
    rt::MapBundle bundle;
    AccuracyModel model;
};

void plan(const Building& building, Planned& out) {
    const MapBuildResult built = buildMapBundle(building);
    ASSERT_TRUE(built.ok) << (built.diagnostics.empty() ? "" : built.diagnostics.front().message);
    out.bytes = built.bundle;
    ASSERT_EQ(out.bundle.open(out.bytes), rt::Status::Ok) << out.bundle.detail();
    out.model = prepareAccuracyModel(out.bundle, AccuracyMapOptions{});
}

TEST(DevicePlacement, CorridorHeardFromOneEndGetsItsDeviceAtTheOtherEnd) {
    const Building building = test::corridorBuilding();
    Planned p;
    ASSERT_NO_FATAL_FAILURE(plan(building, p));
    for (const bool beacon : {true, false}) {
        PlacementOptions options;
        (beacon ? options.beacons : options.accessPoints) = 1;
        const PlacementResult result = proposeDevices(building, p.model, options);
        ASSERT_EQ(result.devices.size(), 1u);
        const ProposedDevice& d = result.devices[0];
        std::printf("corridor, one %s: at (%.2f, %.2f), p90 %.2f -> %.2f m\n", beacon ? "beacon" : "access point", d.position.x,
                    d.position.y, d.p90BeforeM, d.p90AfterM);
        EXPECT_EQ(d.beacon, beacon);
        EXPECT_GT(d.position.x, 0.75 * test::kCorridorLengthM);  // the last quarter, away from the APs at x = 2
        EXPECT_LT(d.p90AfterM, d.p90BeforeM);
        EXPECT_EQ(result.after.floors[0].p90M, d.p90AfterM);
    }
}

TEST(DevicePlacement, SymmetricBuildingGetsADeviceThatBreaksTheSymmetry) {
    const Building building = test::symmetricBuilding();
    Planned p;
    ASSERT_NO_FATAL_FAILURE(plan(building, p));
    const AccuracyMap before = evaluateAccuracy(p.model);
    PlacementOptions options;
    options.beacons = 1;
    const PlacementResult result = proposeDevices(building, p.model, options);
    ASSERT_EQ(result.devices.size(), 1u);
    const ProposedDevice& d = result.devices[0];
    std::printf("symmetric: beacon at (%.2f, %.2f), p90 %.2f -> %.2f m (ambiguity median before %.2f m)\n", d.position.x,
                d.position.y, d.p90BeforeM, d.p90AfterM, areaQuantile(p.model, before.ambiguityM, 0, 0.5));
    // Off the mirror axis x = 20: a device on it would be heard alike from both halves.
    EXPECT_GT(std::abs(d.position.x - 0.5 * test::kSymmetricWidthM), 4.0);
    EXPECT_LT(d.p90AfterM, 0.5 * d.p90BeforeM);
}

TEST(DevicePlacement, ProposedDevicesAreTaggedAndReadBack) {
    const Building building = test::corridorBuilding();
    Planned p;
    ASSERT_NO_FATAL_FAILURE(plan(building, p));
    PlacementOptions options;
    options.beacons = 1;
    options.accessPoints = 1;
    const PlacementResult result = proposeDevices(building, p.model, options);
    ASSERT_EQ(result.devices.size(), 2u);
    EXPECT_EQ(result.devices[0].id, "proposed-beacon-1");
    EXPECT_EQ(result.devices[1].id, "proposed-ap-1");
    const Building proposed = withProposedDevices(building, result.devices, options);
    const LoadResult loaded = parseFloorplan(serializeFloorplan(proposed));
    ASSERT_TRUE(loaded.building);
    EXPECT_EQ(*loaded.building, proposed);
    ASSERT_EQ(loaded.building->beacons.size(), building.beacons.size() + 1);
    ASSERT_EQ(loaded.building->accessPoints.size(), building.accessPoints.size() + 1);
    EXPECT_TRUE(loaded.building->beacons.back().proposed);
    EXPECT_TRUE(loaded.building->accessPoints.back().proposed);
    EXPECT_FALSE(loaded.building->accessPoints.front().proposed);
    // No BSSID, no beacon identity: fine while proposed, an error once the tag is gone.
    for (const Diagnostic& d : validateBuilding(*loaded.building)) EXPECT_NE(d.severity, Severity::Error) << d.code << d.message;
    Building installed = *loaded.building;
    installed.accessPoints.back().proposed = false;
    installed.beacons.back().proposed = false;
    std::vector<std::string> codes;
    for (const Diagnostic& d : validateBuilding(installed))
        if (d.severity == Severity::Error) codes.push_back(d.code);
    EXPECT_EQ(codes, (std::vector<std::string>{"missing-bssid", "beacon-without-identity"}));
    // The building with them compiles; the plan of it hears the proposed access point.
    Planned after;
    ASSERT_NO_FATAL_FAILURE(plan(proposed, after));
    EXPECT_EQ(after.model.accessPointsHeard, p.model.accessPointsHeard + 1);
}

// A stop request (the editor's Cancel) ends the search and the map's preparation early: the
// search says so and proposes nothing, the model hears nothing yet; without one the same calls
// run to the end.
TEST(DevicePlacement, AStopRequestEndsTheSearchMarkedCancelled) {
    const Building building = test::corridorBuilding();
    Planned p;
    ASSERT_NO_FATAL_FAILURE(plan(building, p));
    PlacementOptions options;
    options.beacons = 2;
    std::stop_source stop;
    const PlacementResult running = proposeDevices(building, p.model, options, stop.get_token());
    EXPECT_FALSE(running.cancelled);
    EXPECT_EQ(running.devices.size(), 2u);
    stop.request_stop();
    const PlacementResult stopped = proposeDevices(building, p.model, options, stop.get_token());
    EXPECT_TRUE(stopped.cancelled);
    EXPECT_TRUE(stopped.devices.empty());
    EXPECT_EQ(p.model.accessPointsHeard, 2u);
    const AccuracyModel unfinished = prepareAccuracyModel(p.bundle, AccuracyMapOptions{}, stop.get_token());
    EXPECT_EQ(unfinished.accessPointsHeard, 0u);
    const AccuracyMap map = evaluateAccuracy(p.model, {}, stop.get_token());
    EXPECT_TRUE(std::isnan(map.ambiguityM[0]));  // stopped before the floor's ambiguity
}

TEST(DevicePlacement, OptionsOutOfRangeAreNamed) {
    PlacementOptions o;
    EXPECT_EQ(checkPlacementOptions(o), "");
    o.beacons = -1;
    EXPECT_NE(checkPlacementOptions(o).find("beacons"), std::string::npos);
    o = {};
    o.candidateSpacingM = 0.0;
    EXPECT_NE(checkPlacementOptions(o).find("spacing"), std::string::npos);
}

}  // namespace
}  // namespace libfloor
