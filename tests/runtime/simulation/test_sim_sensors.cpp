// SPDX-License-Identifier: Apache-2.0
// The simulator's sensors and its log: round trip through the native reader, determinism,
// stairs and elevator timing, barometer, magnetometer, Wi-Fi and BLE, waypoint files.
#include <libfloor_rt/logs/native_log.hpp>
#include <libfloor_rt/sensors/angles.hpp>
#include <libfloor_rt/sensors/barometric_altimeter.hpp>
#include <libfloor_rt/sensors/ecompass.hpp>
#include <libfloor_rt/sensors/orientation_filter.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>
#include <libfloor_rt/simulation/waypoint_file.hpp>

#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace libfloor::rt {
namespace {

SimulatedWalk floorsWalk(std::uint64_t seed) {
    SimulationOptions options;
    options.seed = seed;
    return simulateWalk(test::twoFloorScene(), straightWalkPlan(test::stairsAndElevatorStops()), options);
}

TEST(SimulatedLog, RoundTripsThroughTheNativeReaderWithTruthAndFloors) {
    const SimulatedWalk walk = floorsWalk(5);
    const std::string text = simulatedLogText(walk, std::vector<std::string>{"a comment"});
    const LogReadResult read = parseNativeLog(text, "simulated");
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_EQ(read.stats.skippedLines, 0u);
    EXPECT_EQ(read.stats.outOfOrder, 0u);
    ASSERT_EQ(read.log.events.size(), walk.log.events.size());
    EXPECT_EQ(toNativeLogText(read.log), toNativeLogText(walk.log));  // lossless
    std::map<std::size_t, std::size_t> kinds;
    for (const SensorEvent& e : read.log.events) ++kinds[e.index()];
    for (std::size_t kind : {0u, 1u, 2u, 3u, 4u, 5u, 7u}) EXPECT_GT(kinds[kind], 0u) << "event kind " << kind;  // no GPS indoors
    const auto truth = groundTruthOf(read.log);
    ASSERT_EQ(truth.size(), walk.truth.size());
    bool sawFloor1 = false;
    for (const auto& t : truth) {
        ASSERT_TRUE(t.floor);
        sawFloor1 = sawFloor1 || *t.floor == 1;
    }
    EXPECT_TRUE(sawFloor1);
    EXPECT_EQ(*truth.back().floor, 0);  // rode back down
}

TEST(SimulatedLog, SameSeedSameBytesOtherSeedOtherLog) {
    EXPECT_EQ(simulatedLogText(floorsWalk(9)), simulatedLogText(floorsWalk(9)));
    EXPECT_NE(simulatedLogText(floorsWalk(9)), simulatedLogText(floorsWalk(10)));
}

TEST(SimulatedTrajectory, StairsByTreadAndElevatorRide) {
    const SimulatedWalk walk = floorsWalk(3);
    std::size_t stairSteps = 0;
    for (const TrueStep& s : walk.steps) stairSteps += s.stairs ? 1 : 0;
    EXPECT_EQ(stairSteps, 16u);  // 4.8 m of flight at 30 cm treads
    double minZ = 1e9, maxZ = -1e9;
    bool rode = false;
    for (const TruthSample& t : walk.truth) {
        minZ = std::min(minZ, t.z);
        maxZ = std::max(maxZ, t.z);
        rode = rode || t.motion == SimMotion::Elevator;
    }
    EXPECT_NEAR(minZ, 0.0, 1e-9);
    EXPECT_NEAR(maxZ, 3.0, 1e-9);
    EXPECT_TRUE(rode);
    EXPECT_NEAR(walk.walkedLengthM, planWalkLength(walk.plan), 1e-6);
}

TEST(SimulatedBarometer, FloorChangeShowsAsThePressureOfThreeMetresAfterTheLag) {
    const SimulatedWalk walk = floorsWalk(4);
    // Mean pressure while standing at the start (after the start-up) and at the dwell upstairs.
    double startSum = 0.0, upSum = 0.0;
    int startN = 0, upN = 0;
    double upstairsFrom = 0.0, upstairsTo = 0.0;
    for (std::size_t i = 1; i < walk.truth.size(); ++i) {
        const TruthSample& t = walk.truth[i];
        if (t.z > 2.99 && t.motion == SimMotion::Standing && upstairsFrom == 0.0) upstairsFrom = t.tS;
        if (upstairsFrom > 0.0 && t.motion == SimMotion::Standing) upstairsTo = t.tS;
        if (upstairsFrom > 0.0 && t.motion != SimMotion::Standing) break;
    }
    ASSERT_GT(upstairsTo - upstairsFrom, 3.0);
    for (const SensorEvent& e : walk.log.events) {
        const auto* b = std::get_if<BarometerEvent>(&e);
        if (!b) continue;
        const double t = b->time.tMs * 1e-3;
        if (t > 1.0 && t < 5.0) startSum += b->pressureHpa, ++startN;
        if (t > upstairsTo - 0.5 && t < upstairsTo) upSum += b->pressureHpa, ++upN;
    }
    ASSERT_GT(startN, 0);
    ASSERT_GT(upN, 0);
    const double climbed = altitudeFromPressure(upSum / upN, startSum / startN);
    EXPECT_NEAR(climbed, 3.0, 0.5);
}

TEST(SimulatedMagnetometer, ECompassFindsTheWalkingDirectionInOpenSpace) {
    SimulationScene scene = test::twoFloorScene();
    scene.walls.clear();  // no disturbances
    SimulationOptions options;
    options.seed = 12;
    options.withWifi = options.withBle = false;
    const SimulatedWalk walk = simulateWalk(scene, straightWalkPlan(test::loopStops(1)), options);
    OrientationFilter orientation;
    ECompassConfig config;
    config.northAngleRad = scene.northAngleRad;
    ECompass compass(config);
    std::vector<double> errors;
    std::size_t truthIndex = 0;
    for (const SensorEvent& e : walk.log.events) {
        if (const auto* a = std::get_if<AccelerometerEvent>(&e)) orientation.pushAccelerometer(*a->time.sensorNs * 1e-9, a->value);
        if (const auto* g = std::get_if<GyroscopeEvent>(&e)) orientation.pushGyroscope(*g->time.sensorNs * 1e-9, g->value);
        if (const auto* m = std::get_if<MagnetometerEvent>(&e)) {
            const auto r = compass.pushMagnetometer(*m->time.sensorNs * 1e-9, m->value, orientation.upInDevice(), 0.0);
            while (truthIndex + 1 < walk.truth.size() && walk.truth[truthIndex + 1].tS * 1000.0 <= m->time.tMs) ++truthIndex;
            const TruthSample& t = walk.truth[truthIndex];
            if (r && t.tS > 8.0 && t.motion == SimMotion::Walking) errors.push_back(std::abs(angleDifference(t.headingRad, r->headingRad)));
        }
    }
    ASSERT_GT(errors.size(), 100u);
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2] * kRadToDeg, 6.0);  // hand wander and step pitch only
}

TEST(SimulatedMagnetometer, DisturbancesNearConcreteWalls) {
    const SimulationScene scene = test::twoFloorScene();
    MagnetometerOptions options;
    SimRandom random(3, "magnetometer");
    const MagneticFieldModel field(scene, options, random);
    EXPECT_GT(field.spotCount(), 5u);
    const double open = norm(field.fieldAt({10, 5, 0, 0}));
    EXPECT_NEAR(open, std::hypot(20.0, 40.0), 0.5);
    double maxDeviation = 0.0;
    for (double x = 0.5; x < 20.0; x += 0.25) maxDeviation = std::max(maxDeviation, std::abs(norm(field.fieldAt({x, 0.3, 0, 0})) - open));
    EXPECT_GT(maxDeviation, 3.0);
}

TEST(SimulatedRadio, WifiScansEveryOneToFourSecondsAboveTheSensitivity) {
    const SimulatedWalk walk = floorsWalk(6);
    std::vector<std::int64_t> times;
    std::size_t readings = 0;
    std::map<std::string, int> seen;
    for (const SensorEvent& e : walk.log.events) {
        const auto* s = std::get_if<WifiScanEvent>(&e);
        if (!s) continue;
        times.push_back(s->time.tMs);
        for (const WifiReading& r : s->readings) {
            EXPECT_GE(r.rssi, -90);
            EXPECT_LT(r.rssi, 0);
            EXPECT_TRUE(r.frequencyMhz == 2412 || r.frequencyMhz == 2437 || r.frequencyMhz == 2462);
            ++seen[r.bssid];
            ++readings;
        }
    }
    ASSERT_GT(times.size(), 10u);
    for (std::size_t i = 1; i < times.size(); ++i) {
        EXPECT_GE(times[i] - times[i - 1], 999);
        EXPECT_LE(times[i] - times[i - 1], 4001);
    }
    EXPECT_EQ(seen.size(), 3u);  // every BSSID heard at some time
    EXPECT_GT(readings, times.size());
    std::size_t ble = 0;
    for (const SensorEvent& e : walk.log.events) ble += std::holds_alternative<BleBeaconEvent>(e) ? 1 : 0;
    EXPECT_GT(ble, walk.durationS);  // ≈2 Hz × 0.8 while in range
}

TEST(SimulatedRadio, WallsAndFloorsAttenuateAndASceneWithoutTransmittersIsFine) {
    SimulationScene scene = test::twoFloorScene();
    scene.accessPoints.resize(1);  // ap-a on floor 0 at (3, 3)
    scene.beacons.clear();
    WalkPlan plan;
    plan.start = {5, 3, 0, 0};  // line of sight, 2 m, facing the AP
    plan.startHeadingRad = std::numbers::pi;
    plan.dwell(60.0);
    SimulationOptions options;
    options.walker.standAtStartS = options.walker.standAtEndS = 0.0;
    // This test is about walls and floors: a world without spread (P0 −40 dBm, γ 2.2, slabs
    // −15 dB, the wall materials' means) and without shadowing.
    options.radioWorld.txPowerDbm = {-40.0, 0.0};
    options.radioWorld.exponent = {2.2, 0.0};
    options.radioWorld.slabLossDb.sd = 0.0;
    for (NormalPrior& m : options.radioWorld.wallLossDb) m.sd = 0.0;
    options.radioWorld.wallOffsetSdDb = 0.0;
    options.radioWorld.shadowingSdDb = 0.0;
    const auto meanRssi = [&](const WalkPlan& p) {
        const SimulatedWalk w = simulateWalk(scene, p, options);
        double sum = 0.0;
        int n = 0;
        for (const SensorEvent& e : w.log.events)
            if (const auto* s = std::get_if<WifiScanEvent>(&e))
                for (const WifiReading& r : s->readings) sum += r.rssi, ++n;
        return n ? sum / n : -200.0;
    };
    const double near = meanRssi(plan);
    plan.start = {15, 3, 0, 0};  // 12 m, behind the drywall
    const double behindWall = meanRssi(plan);
    plan.start = {5, 3, 3, 1};  // upstairs
    const double upstairs = meanRssi(plan);
    EXPECT_GT(near, -52.0);
    EXPECT_LT(behindWall, near - 12.0);
    EXPECT_LT(upstairs, near - 10.0);

    scene.accessPoints.clear();
    const SimulatedWalk quiet = simulateWalk(scene, straightWalkPlan(test::loopStops(1)), options);
    EXPECT_EQ(quiet.wifiScans, 0u);
    EXPECT_EQ(quiet.bleAdvertisements, 0u);
    for (const SensorEvent& e : quiet.log.events) EXPECT_FALSE(std::holds_alternative<WifiScanEvent>(e));
}

TEST(SimulationWaypoints, ParsesTheFormatAndNamesTheLineOfAnError) {
    const WaypointFileResult ok = parseWaypointFile("# a walk\n1 2 0\n3.5 4 F2 10 stairs\n5 6 1 elevator # ride\n\n", "w.txt");
    ASSERT_TRUE(ok.ok) << ok.error;
    ASSERT_EQ(ok.lines.size(), 3u);
    EXPECT_EQ(ok.lines[1].floor, "F2");
    EXPECT_DOUBLE_EQ(ok.lines[1].dwellS, 10.0);
    EXPECT_EQ(ok.lines[1].via, FloorChange::Stairs);
    EXPECT_EQ(ok.lines[2].via, FloorChange::Elevator);
    EXPECT_EQ(ok.lines[2].line, 4u);
    const struct { const char* text; const char* message; } bad[] = {
        {"1 2 0\n3 4\n", "w.txt:2: expected 'x y floor"},
        {"1 2 0\nx 4 0\n", "w.txt:2: x 'x' is not a finite number"},
        {"1 2 0\n1 nan 0\n", "w.txt:2: y 'nan'"},
        {"1 2 0\n\n1 2 0 -3\n", "w.txt:3: dwell '-3'"},
        {"1 2 0 5 lift\n1 2 0\n", "w.txt:1: via 'lift'"},
        {"1 2 0 5 stairs 7\n1 2 0\n", "w.txt:1: too many fields"},
        {"1 2 0\n", "w.txt: a walk needs at least two waypoints"},
    };
    for (const auto& b : bad) {
        const WaypointFileResult r = parseWaypointFile(b.text, "w.txt");
        EXPECT_FALSE(r.ok) << b.text;
        EXPECT_EQ(r.error.rfind(b.message, 0), 0u) << r.error;
    }
}

}  // namespace
}  // namespace libfloor::rt
