// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator on real bundles, built here from the samples with libfloor's map compiler
// pipeline: the default walk visits every floor (up by stairs, down by elevator), stays on the
// navigation mesh between consecutive positions (never through a wall), is deterministic, and
// dead reckoning on it reads the true path length; a bundle without Wi-Fi gives no scans.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/sensors/dead_reckoning.hpp>
#include <libfloor_rt/sensors/pdr_evaluation.hpp>
#include <libfloor_rt/simulation/bundle_walk.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

namespace libfloor {
namespace {

struct OpenedBundle {
    std::vector<std::byte> bytes;
    rt::MapBundle bundle;
};

std::unique_ptr<OpenedBundle> buildSample(const std::string& relative, bool withWifi = true) {
    LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/" + relative);
    EXPECT_TRUE(loaded.building) << relative;
    if (!loaded.building) return nullptr;
    if (!withWifi) {
        loaded.building->accessPoints.clear();
        loaded.building->references.clear();
    }
    MapBuildOptions options;
    options.includeGrid = false;  // the simulator needs only the mesh, walls, APs and places
    MapBuildResult built = buildMapBundle(*loaded.building, options);
    EXPECT_TRUE(built.ok) << relative << ": " << (built.diagnostics.empty() ? "" : built.diagnostics.front().message);
    if (!built.ok) return nullptr;
    auto out = std::make_unique<OpenedBundle>();
    out->bytes = std::move(built.bundle);
    EXPECT_EQ(out->bundle.open(out->bytes), rt::Status::Ok) << out->bundle.detail();
    return out;
}

// Consecutive truth positions (10 Hz) joined by straight moves on the mesh: every move must stay
// on walkable ground, except elevator rides (same x, y).
void expectOnTheMesh(const rt::MapBundle& bundle, const rt::SimulatedWalk& walk, const char* name) {
    const rt::NavMeshLocator locator(bundle.navMesh());
    std::optional<rt::NavLocation> at;
    std::size_t blocked = 0;
    std::size_t moves = 0;
    for (const rt::TruthSample& t : walk.truth) {
        if (t.motion == rt::SimMotion::Elevator) {  // in the shaft
            at.reset();
            continue;
        }
        if (!at) {
            at = locator.locate({t.x, t.y, t.z}, 0.5);
            ASSERT_TRUE(at) << name << ": truth at " << t.tS << " s (" << t.x << ", " << t.y << ", " << t.z << ") is off the mesh";
            continue;
        }
        if (std::hypot(t.x - at->position.x, t.y - at->position.y) < 1e-9) continue;
        const rt::MoveResult move = locator.moveOnMesh(at->position, at->triangle, t.x, t.y);
        ++moves;
        if (move.outcome != rt::MoveOutcome::Reached || std::abs(move.location.position.z - t.z) > 0.3) {
            ++blocked;
            at = locator.locate({t.x, t.y, t.z}, 0.5);
            ASSERT_TRUE(at) << name << ": truth at " << t.tS << " s is off the mesh";
        } else {
            at = move.location;
        }
    }
    EXPECT_GT(moves, 100u);
    EXPECT_EQ(blocked, 0u) << name << ": moves between consecutive positions that leave the mesh";
}

TEST(SimulatedBundleWalk, DefaultWalkVisitsEveryFloorOnTheMesh) {
    for (const char* sample : {"samples/office/office.floorplan.json", "samples/museum/museum.floorplan.json"}) {
        const auto b = buildSample(sample);
        ASSERT_TRUE(b);
        rt::SimulationOptions options;
        options.seed = 21;
        options.truthIntervalS = 0.1;
        const rt::BundleSimulation sim = rt::simulateWalk(b->bundle, options);
        ASSERT_TRUE(sim.ok) << sample << ": " << sim.error;
        std::set<int> floors;
        for (const rt::TruthSample& t : sim.walk.truth) floors.insert(t.floor);
        EXPECT_EQ(floors.size(), b->bundle.metadata().floors.size()) << sample;
        std::size_t rides = 0;
        std::size_t stairSteps = 0;
        for (const rt::PlanItem& item : sim.walk.plan.items) rides += item.kind == rt::PlanItemKind::Elevator;
        for (const rt::TrueStep& s : sim.walk.steps) stairSteps += s.stairs;
        EXPECT_GT(stairSteps, 10u) << sample << ": up by stairs";
        if (!b->bundle.navMesh().elevatorStops.empty()) EXPECT_GE(rides, 1u) << sample << ": down by elevator";
        expectOnTheMesh(b->bundle, sim.walk, sample);
        EXPECT_GT(sim.walk.wifiScans, 10u) << sample;
        std::printf("[ bundle walk ] %s: %zu stops, %.0f s, %.1f m, %zu steps (%zu on stairs), %zu rides, %zu scans\n", sample,
                    sim.stops.size(), sim.walk.durationS, sim.walk.walkedLengthM, sim.walk.steps.size(), stairSteps, rides,
                    sim.walk.wifiScans);
        const rt::BundleSimulation again = rt::simulateWalk(b->bundle, options);
        EXPECT_EQ(rt::simulatedLogText(sim.walk), rt::simulatedLogText(again.walk)) << sample << ": not deterministic";
    }
}

TEST(SimulatedBundleWalk, DeadReckoningOnALevelBundleWalkReadsTheTruePathLength) {
    const auto b = buildSample("samples/office/office.floorplan.json");
    ASSERT_TRUE(b);
    // Two rooms of the ground floor and back, no floor change (fixed 70 cm steps overestimate
    // stairs, where a step is a 30 cm tread).
    std::vector<rt::SimWaypoint> stops = rt::defaultWalkStops(b->bundle, 4);
    std::vector<rt::SimWaypoint> level;
    for (const rt::SimWaypoint& w : stops)
        if (w.point.floor == stops.front().point.floor && level.size() < 3) level.push_back(w);
    ASSERT_GE(level.size(), 2u);
    level.push_back(level.front());
    rt::SimulationOptions options;
    options.seed = 4;
    const rt::BundleSimulation sim = rt::simulateWalk(b->bundle, options, level);
    ASSERT_TRUE(sim.ok) << sim.error;
    const rt::PdrEvaluation ev = rt::evaluatePdr(rt::runPdr(sim.walk.log), rt::groundTruthOf(sim.walk.log));
    ASSERT_TRUE(ev.valid);
    std::printf("[ bundle walk ] level office walk: truth %.1f m, pdr %.1f m (%+.2f %%), heading error median %.1f deg\n",
                ev.truthPathLengthM, ev.pdrPathLengthM, ev.pathLengthErrorPercent, ev.medianAbsHeadingErrorRad * 180.0 / 3.14159265);
    EXPECT_LT(std::abs(ev.pathLengthErrorPercent), 5.0);
}

TEST(SimulatedBundleWalk, ABundleWithoutWifiAndUnreachableStops) {
    const auto b = buildSample("samples/office/office.floorplan.json", false);
    ASSERT_TRUE(b);
    EXPECT_TRUE(b->bundle.accessPoints().empty());
    rt::SimulationOptions options;
    const rt::BundleSimulation sim = rt::simulateWalk(b->bundle, options);
    ASSERT_TRUE(sim.ok) << sim.error;
    EXPECT_EQ(sim.walk.wifiScans, 0u);
    for (const rt::SensorEvent& e : sim.walk.log.events) EXPECT_FALSE(std::holds_alternative<rt::WifiScanEvent>(e));

    std::vector<rt::SimWaypoint> stops = {sim.stops.front(), {{-500.0, -500.0, 0.0, 0}}};
    const rt::BundleSimulation bad = rt::simulateWalk(b->bundle, options, stops);
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.error.find("stop 2 (-500.00, -500.00, floor 0)"), std::string::npos) << bad.error;
}

}  // namespace
}  // namespace libfloor
