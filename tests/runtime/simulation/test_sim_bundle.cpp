// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator on real bundles, built here from the samples with libfloor's map compiler
// pipeline: the default walk visits every floor (up by stairs, down by elevator), stays on the
// navigation mesh between consecutive positions (never through a wall), is deterministic, and
// dead reckoning on it reads the true path length; a bundle without Wi-Fi gives no scans.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <libfloor_rt/evaluation/pdr_evaluation.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/sensors/dead_reckoning.hpp>
#include <libfloor_rt/simulation/bundle_walk.hpp>
#include <libfloor_rt/simulation/radio_world.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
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

// The radio world of a bundle walk is the simulator's own: positions as built stay, positions
// the fit estimated are moved, and nothing the fit produced is the truth.
TEST(SimulatedBundleWalk, TheRadioWorldIsNotTheBundlesFit) {
    const auto office = buildSample("samples/office/office.floorplan.json");
    const auto museum = buildSample("samples/museum/museum.floorplan.json");
    ASSERT_TRUE(office && museum);
    // The office's APs have known positions, the museum's were fitted to its survey walks.
    const rt::SimulationScene officeScene = rt::sceneFromBundle(office->bundle);
    const rt::SimulationScene museumScene = rt::sceneFromBundle(museum->bundle);
    ASSERT_EQ(officeScene.accessPoints.size(), 8u);
    ASSERT_EQ(museumScene.accessPoints.size(), 7u);
    for (const rt::SimAccessPoint& ap : officeScene.accessPoints) EXPECT_FALSE(ap.positionEstimated) << ap.id;
    for (const rt::SimAccessPoint& ap : museumScene.accessPoints) EXPECT_TRUE(ap.positionEstimated) << ap.id;

    const rt::RadioWorldOptions options;
    double sumSqP0 = 0.0;
    std::size_t draws = 0;
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const rt::RadioWorld officeWorld = rt::drawRadioWorld(officeScene, options, seed);
        const rt::RadioWorld museumWorld = rt::drawRadioWorld(museumScene, options, seed);
        EXPECT_EQ(officeWorld.movedAccessPoints, 0u);
        EXPECT_EQ(museumWorld.movedAccessPoints, 7u);
        std::size_t a = 0;
        for (const rt::BundleAccessPoint& fitted : office->bundle.accessPoints()) {
            const rt::RadioTransmitter& t = officeWorld.accessPoints[a++];
            EXPECT_EQ(t.x, fitted.x);  // as built
            EXPECT_NE(t.txPowerDbm, fitted.txPower) << fitted.id;
            EXPECT_NE(t.exponent, fitted.exponent) << fitted.id;
            EXPECT_NE(t.slabLossDb, fitted.floorAttenuation) << fitted.id;
            sumSqP0 += (t.txPowerDbm - fitted.txPower) * (t.txPowerDbm - fitted.txPower);
            ++draws;
        }
        for (std::size_t i = 0; i < museumScene.accessPoints.size(); ++i) {
            const rt::SimAccessPoint& at = museumScene.accessPoints[i];
            const rt::RadioTransmitter& t = museumWorld.accessPoints[i];
            EXPECT_GT(std::hypot(t.x - at.x, t.y - at.y), 0.0) << at.id << ": the fit's estimate taken as the truth";
        }
    }
    // Not the fit plus a little noise: the prior's spread (5 dB) around −40 dBm.
    const double rmsP0 = std::sqrt(sumSqP0 / static_cast<double>(draws));
    std::printf("[ radio world ] office: drawn P0 - fitted P0 RMS %.2f dB over %zu APs and world seeds 1-3\n", rmsP0, draws);
    EXPECT_GT(rmsP0, 3.0);
}

// The scans of a simulated walk against the bundle's predictions at the true position
// (barycentric on the mesh, BSSIDs of an AP averaged, as the localizer reads them): what a
// localizer has to cope with. Figures: docs/floor-localize.md "What is simulated".
TEST(SimulatedBundleWalk, ScansDifferFromTheBundlesPredictionsByTheWorldsScales) {
    // docs/floor-localize.md, to 0.1 dB: all readings' RMS, and the RMS of the per-AP means.
    const struct {
        const char* sample;
        double rmsDb, perApRmsDb;
    } documented[] = {{"samples/office/office.floorplan.json", 9.2, 4.8}, {"samples/museum/museum.floorplan.json", 10.3, 5.1}};
    // P0 (5 dB), shadowing (4 dB) and fast fading (2 dB) alone; γ, walls, slabs, the body and
    // moved positions add to it.
    const double configured = std::sqrt(5.0 * 5.0 + 4.0 * 4.0 + 2.0 * 2.0);
    for (const auto& [sample, documentedRms, documentedPerApRms] : documented) {
        const auto b = buildSample(sample);
        ASSERT_TRUE(b);
        const rt::NavMeshLocator locator(b->bundle.navMesh());
        const rt::WifiPredictionView& predictions = b->bundle.meshPredictions();
        std::map<std::string, std::uint32_t> apOfBssid;
        for (std::uint32_t i = 0; i < b->bundle.accessPoints().size(); ++i)
            for (const std::string& bssid : b->bundle.accessPoints()[i].bssids) apOfBssid[bssid] = i;
        double sumSq = 0.0, sum = 0.0;
        std::size_t count = 0;
        std::map<std::uint32_t, std::pair<double, std::size_t>> perAp;  // residual sum, count
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
            rt::SimulationOptions options;
            options.seed = seed;
            options.truthIntervalS = 0.1;
            const rt::BundleSimulation sim = rt::simulateWalk(b->bundle, options);
            ASSERT_TRUE(sim.ok) << sim.error;
            std::size_t truth = 0;
            for (const rt::SensorEvent& e : sim.walk.log.events) {
                const auto* scan = std::get_if<rt::WifiScanEvent>(&e);
                if (!scan) continue;
                while (truth + 1 < sim.walk.truth.size() && sim.walk.truth[truth + 1].tS * 1000.0 <= static_cast<double>(scan->time.tMs))
                    ++truth;
                const rt::TruthSample& t = sim.walk.truth[truth];
                if (t.motion == rt::SimMotion::Elevator) continue;
                const std::optional<rt::NavLocation> at = locator.locate({t.x, t.y, t.z}, 0.5);
                if (!at) continue;
                std::map<std::uint32_t, std::pair<double, int>> measured;
                for (const rt::WifiReading& r : scan->readings) {
                    const auto ap = apOfBssid.find(r.bssid);
                    ASSERT_NE(ap, apOfBssid.end()) << r.bssid;
                    measured[ap->second].first += r.rssi;
                    ++measured[ap->second].second;
                }
                const rt::NavTriangle& tri = b->bundle.navMesh().triangles[at->triangle];
                for (const auto& [ap, m] : measured) {
                    double predicted = 0.0;
                    bool stored = true;
                    for (int k = 0; k < 3; ++k) {
                        const double v = predictions.at(tri.v[k], ap);
                        stored = stored && v > predictions.threshold;
                        predicted += at->barycentric[k] * v;
                    }
                    if (!stored) continue;
                    const double residual = m.first / m.second - predicted;
                    sumSq += residual * residual;
                    sum += residual;
                    ++count;
                    perAp[ap].first += residual;
                    ++perAp[ap].second;
                }
            }
        }
        ASSERT_GT(count, 500u) << sample;
        const double rms = std::sqrt(sumSq / static_cast<double>(count));
        double spreadSq = 0.0;
        for (const auto& [ap, r] : perAp) spreadSq += (r.first / r.second) * (r.first / r.second);
        const double perApRms = std::sqrt(spreadSq / static_cast<double>(perAp.size()));
        std::printf("[ radio world ] %s: %zu AP readings, measured - predicted: mean %+.2f dB, RMS %.2f dB; per-AP mean offsets RMS %.2f dB "
                    "over %zu APs (seeds 1-3)\n",
                    sample, count, sum / static_cast<double>(count), rms, perApRms, perAp.size());
        EXPECT_GT(rms, configured) << sample;
        EXPECT_NEAR(std::round(rms * 10.0) / 10.0, documentedRms, 1e-9) << sample;
        EXPECT_NEAR(std::round(perApRms * 10.0) / 10.0, documentedPerApRms, 1e-9) << sample;
    }
}

}  // namespace
}  // namespace libfloor
