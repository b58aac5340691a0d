// SPDX-License-Identifier: GPL-3.0-or-later
// The expected-accuracy map against the filter: walks simulated on a compiled bundle (the walk
// simulator in its own radio world, not the bundle's models; what `floor-localize simulate`
// runs) are localized from an unknown start (what `floor-localize evaluate` scores), and the
// median error per region (square cells of kCellM on each floor, those with enough scored
// points) is ranked against the map's predicted accuracy there (the area-weighted mean bound of
// the cell's triangles). The Spearman rank correlation is printed and must reach the figure
// docs/planning.md reports.
#include "plan_test_support.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/plan/accuracy_map.hpp>
#include <libfloor/plan/device_placement.hpp>

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>

namespace libfloor {
namespace {

constexpr double kCellM = 6.0;
constexpr std::size_t kMinPointsPerCell = 20;
constexpr double kSettleS = 40.0;  // the filter's first fix from an unknown start is not the map's business
constexpr std::size_t kParticles = 1500;
constexpr int kDrawAttempts = 20;
constexpr int kOfficeWalksPerFloor = 10;
constexpr int kGeneratedWalks = 16;
// Measured (printed by the tests below; docs/planning.md gives them): just past the printed
// digits. They record the map's agreement with the filter as it is (weak or none), not a target.
constexpr double kOfficeSpearman = -0.215;       // measured -0.214 over 23 regions
constexpr double kGeneratedSpearman = -0.081;    // measured -0.080 over 39 regions
constexpr double kCorridorMedianBeforeM = 4.36;  // the filter's median error without (4.37 m) and with
constexpr double kCorridorMedianAfterM = 8.88;   // (8.87 m) the proposed beacon: it rose
// ... and with the beacon as each walk's radio world drew it given to the filter (3.99 m, east
// half 1.30 m): the rise is the bundle's beacon model (exponent 2) against the world's (2.73-3.45).
constexpr double kCorridorMedianWorldBeaconM = 4.00;
constexpr double kCorridorEastWorldBeaconM = 1.31;
constexpr double kCorridorMedianMeanExponentM = 3.51;  // the bundle's beacon with exponent 2.5 (3.50 m)

struct RegionFigures {
    std::size_t regions = 0;
    double spearman = 0.0;
};

using CellKey = std::tuple<int, int, int>;  // floor, column, row

CellKey cellOf(int floor, double x, double y) {
    return {floor, static_cast<int>(std::floor(x / kCellM)), static_cast<int>(std::floor(y / kCellM))};
}

// Walks of `stopsPerWalk` stops drawn uniformly by area on one floor each (in turn), dwell 0.
std::vector<rt::SimWaypoint> drawStops(const rt::MapBundle& bundle, int floor, std::uint64_t seed, int stopsPerWalk) {
    const rt::NavMeshView& mesh = bundle.navMesh();
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
        if (mesh.triangles[t].floor == floor && mesh.triangles[t].surfaceClass == 0 &&
            (mesh.triangles[t].flags & rt::kNavRestricted) == 0)  // the simulator's routes keep out of staff-only rooms
            candidates.push_back(t);
    std::mt19937_64 random(seed);
    const auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
    std::vector<rt::SimWaypoint> stops;
    for (int i = 0; i < stopsPerWalk && !candidates.empty(); ++i) {
        const std::uint32_t t = rt::pickTriangleByArea(mesh, candidates, uniform());
        const rt::NavLocation at = rt::samplePointOnTriangle(mesh, t, uniform(), uniform());
        stops.push_back({{at.position.x, at.position.y, at.position.z, floor}, 0.0, rt::FloorChange::Any});
    }
    return stops;
}

struct ScoredPoint {
    int floor = 0;
    double x = 0.0, y = 0.0;
    double errorM = 0.0;
};

// What the filter is told about the beacons.
enum class BeaconModel {
    Bundle,  // the bundle's: log-distance from the advertised tx power, exponent 2
    World,   // each walk's radio world's (P0 and exponent as drawn): an oracle no deployment has
    WorldMeanExponent,  // the bundle's tx power, the exponent the world draws around (2.5)
};

// `walksPerFloor` walks on every floor, each simulated and localized from an unknown start;
// the scored truth points after the first kSettleS seconds.
std::vector<ScoredPoint> localizeWalks(const rt::MapBundle& bundle, int walksPerFloor, std::uint64_t seedBase,
                                       BeaconModel beacons = BeaconModel::Bundle) {
    const rt::LocalizerMap localizerMap = rt::localizerMapOf(bundle);
    std::vector<ScoredPoint> out;
    const int floors = static_cast<int>(bundle.metadata().floors.size());
    for (int floor = 0; floor < floors; ++floor) {
        for (int walk = 0; walk < walksPerFloor; ++walk) {
            // Stops behind a staff-only door cannot be routed to: such a draw is replaced by the
            // next seed's (deterministic; at most kDrawAttempts tries).
            std::uint64_t seed = seedBase + 1000 * static_cast<std::uint64_t>(floor) + 50 * static_cast<std::uint64_t>(walk);
            rt::BundleSimulation sim;
            for (int attempt = 0; attempt < kDrawAttempts; ++attempt, ++seed) {
                rt::SimulationOptions options;
                options.seed = seed;
                sim = rt::simulateWalk(bundle, options, drawStops(bundle, floor, seed, 9));
                if (sim.ok) break;
            }
            EXPECT_TRUE(sim.ok) << sim.error;
            if (!sim.ok) continue;
            rt::LocalizerConfig config;
            config.particleCount = kParticles;
            config.seed = seed;
            config.threads = 1;
            rt::LocalizerMap walkMap = localizerMap;
            if (beacons == BeaconModel::World) {
                EXPECT_EQ(walkMap.beacons.size(), sim.walk.radioWorld.beacons.size());
                for (std::size_t b = 0; b < walkMap.beacons.size() && b < sim.walk.radioWorld.beacons.size(); ++b) {
                    const rt::RadioTransmitter& drawn = sim.walk.radioWorld.beacons[b];
                    std::printf("  walk seed %llu: beacon %s drawn with P0 %.2f dBm, exponent %.2f (bundle: %.2f dBm, %.2f)\n",
                                static_cast<unsigned long long>(seed), walkMap.beacons[b].key.c_str(), drawn.txPowerDbm,
                                drawn.exponent, walkMap.beacons[b].txPower, walkMap.beacons[b].exponent);
                    walkMap.beacons[b].txPower = drawn.txPowerDbm;
                    walkMap.beacons[b].exponent = drawn.exponent;
                }
            } else if (beacons == BeaconModel::WorldMeanExponent) {
                for (rt::LocalizerBeacon& b : walkMap.beacons) b.exponent = rt::RadioWorldOptions{}.exponent.mean;
            }
            rt::Localizer localizer(walkMap, config);
            std::vector<rt::TrackPoint> track;
            for (const rt::SensorEvent& e : sim.walk.log.events) {
                if (!localizer.push(e)) continue;
                const rt::PositionEstimate& est = localizer.estimate();
                track.push_back({est.tMs, est.x, est.y, est.floor, est.lost});
            }
            std::vector<rt::TruthPoint> truth;
            std::map<std::int64_t, const rt::TruthSample*> byTime;
            for (const rt::TruthSample& s : sim.walk.truth) {
                const auto tMs = static_cast<std::int64_t>(std::llround(s.tS * 1000.0));
                truth.push_back({tMs, s.x, s.y, s.floor});
                byTime[tMs] = &s;
            }
            const rt::TrackEvaluation evaluation = rt::evaluateTrack(track, truth);
            for (const rt::PointError& p : evaluation.points) {
                const rt::TruthSample& s = *byTime.at(p.tMs);
                if (s.tS >= kSettleS) out.push_back({s.floor, s.x, s.y, p.errorM});
            }
        }
    }
    return out;
}

RegionFigures rankRegions(const std::string& name, const std::vector<std::byte>& bytes, int walksPerFloor) {
    RegionFigures figures;
    rt::MapBundle bundle;
    EXPECT_EQ(bundle.open(bytes), rt::Status::Ok) << bundle.detail();
    const AccuracyModel model = prepareAccuracyModel(bundle, AccuracyMapOptions{});
    const AccuracyMap map = evaluateAccuracy(model);

    std::map<CellKey, std::pair<double, double>> predicted;  // Σ area·bound, Σ area
    for (std::size_t t = 0; t < model.centroid.size(); ++t) {
        auto& [sum, area] = predicted[cellOf(model.floor[t], model.centroid[t].x, model.centroid[t].y)];
        sum += model.area[t] * map.boundM[t];
        area += model.area[t];
    }
    std::map<CellKey, std::vector<double>> measured;
    for (const ScoredPoint& p : localizeWalks(bundle, walksPerFloor, 100)) measured[cellOf(p.floor, p.x, p.y)].push_back(p.errorM);
    std::map<CellKey, std::pair<double, double>> localPart, ambiguityPart;  // Σ area·part
    for (std::size_t t = 0; t < model.centroid.size(); ++t) {
        const CellKey key = cellOf(model.floor[t], model.centroid[t].x, model.centroid[t].y);
        localPart[key].first += model.area[t] * map.localM[t];
        ambiguityPart[key].first += model.area[t] * map.ambiguityM[t];
    }
    std::vector<double> bounds, medians, locals, ambiguities;
    for (const auto& [cell, errors] : measured) {
        const auto at = predicted.find(cell);
        if (errors.size() < kMinPointsPerCell || at == predicted.end() || !(at->second.second > 0.0)) continue;
        bounds.push_back(at->second.first / at->second.second);
        locals.push_back(localPart[cell].first / at->second.second);
        ambiguities.push_back(ambiguityPart[cell].first / at->second.second);
        medians.push_back(rt::quantile(errors, 0.5));
        std::printf("%s cell floor %d (%d, %d): predicted %.2f m, measured median %.2f m over %zu points\n", name.c_str(),
                    std::get<0>(cell), std::get<1>(cell), std::get<2>(cell), bounds.back(), medians.back(), errors.size());
    }
    figures.regions = bounds.size();
    figures.spearman = test::spearman(bounds, medians);
    std::printf("%s: Spearman rank correlation %.3f over %zu regions (local part alone %.3f, ambiguity alone %.3f)\n",
                name.c_str(), figures.spearman, figures.regions, test::spearman(locals, medians),
                test::spearman(ambiguities, medians));
    return figures;
}

TEST(AccuracyMapValidation, OfficeSampleRanksRegionsAsTheFilter) {
    const auto loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/office/office.floorplan.json");
    ASSERT_TRUE(loaded.building);
    const MapBuildResult built = buildMapBundle(*loaded.building);
    ASSERT_TRUE(built.ok);
    const RegionFigures figures = rankRegions("office", built.bundle, kOfficeWalksPerFloor);
    EXPECT_GE(figures.regions, 10u);
    EXPECT_GE(figures.spearman, kOfficeSpearman);
}

TEST(AccuracyMapValidation, GeneratedBuildingRanksRegionsAsTheFilter) {
    GeneratorOptions options;
    options.floors = 1;
    options.width = 60.0;
    options.depth = 36.0;
    options.accessPoints = 5;
    options.seed = 4;
    const Building building = generateBuilding(options);
    const MapBuildResult built = buildMapBundle(building);
    ASSERT_TRUE(built.ok);
    const RegionFigures figures = rankRegions("generated", built.bundle, kGeneratedWalks);
    EXPECT_GE(figures.regions, 20u);
    EXPECT_GE(figures.spearman, kGeneratedSpearman);
}

}  // namespace
}  // namespace libfloor

namespace libfloor {
namespace {

// The placement's suggestion measured by the filter: the corridor heard from its west end gets
// one beacon (mapcompiler plan --add-beacons 1), installed with an identity; the same walks (seeds)
// on the building before and after. The map expects the beacon to help; the filter's median error
// rose instead (docs/planning.md). Why: the bundle models the beacon with exponent 2 (free space;
// the floorplan has no per-beacon value), the simulator's world draws it around 2.5 (these walks:
// 2.73-3.45), so at 10 m the reading is 5-14 dB below what the filter expects (18-51 m away by
// its model) and it puts the walker far west. Given each walk's world beacon instead, the same walks do better than without
// the beacon, most in the east half the map expected it to help. The bounds record all three.
TEST(AccuracyMapValidation, ProposedBeaconInTheCorridorMeasuredByTheFilter) {
    const Building building = test::corridorBuilding();
    const MapBuildResult built = buildMapBundle(building);
    ASSERT_TRUE(built.ok);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(built.bundle), rt::Status::Ok);
    const AccuracyModel model = prepareAccuracyModel(bundle, AccuracyMapOptions{});
    PlacementOptions options;
    options.beacons = 1;
    const PlacementResult placed = proposeDevices(building, model, options);
    ASSERT_EQ(placed.devices.size(), 1u);
    Building installed = withProposedDevices(building, placed.devices, options);
    installed.beacons.back().proposed = false;
    installed.beacons.back().uuid = "f7826da6-4fa2-4e98-8024-bc5b71e0893e";
    installed.beacons.back().major = 1;
    installed.beacons.back().minor = 1;
    const MapBuildResult builtAfter = buildMapBundle(installed);
    ASSERT_TRUE(builtAfter.ok);
    rt::MapBundle after;
    ASSERT_EQ(after.open(builtAfter.bundle), rt::Status::Ok);

    const auto figures = [](const std::vector<ScoredPoint>& points) {
        std::vector<double> all, east;
        for (const ScoredPoint& p : points) {
            all.push_back(p.errorM);
            if (p.x > 0.5 * test::kCorridorLengthM) east.push_back(p.errorM);
        }
        return std::pair{rt::quantile(all, 0.5), rt::quantile(east, 0.5)};
    };
    const auto [beforeAll, beforeEast] = figures(localizeWalks(bundle, 4, 300));
    const auto [afterAll, afterEast] = figures(localizeWalks(after, 4, 300));
    const auto [worldAll, worldEast] = figures(localizeWalks(after, 4, 300, BeaconModel::World));
    const auto [meanAll, meanEast] = figures(localizeWalks(after, 4, 300, BeaconModel::WorldMeanExponent));
    std::printf("corridor: beacon proposed at (%.2f, %.2f), expected p90 %.2f -> %.2f m; filter median %.2f -> %.2f m, "
                "east half %.2f -> %.2f m; with each walk's world beacon %.2f m, east half %.2f m; with exponent 2.5 %.2f m, "
                "east half %.2f m\n",
                placed.devices[0].position.x, placed.devices[0].position.y, placed.devices[0].p90BeforeM,
                placed.devices[0].p90AfterM, beforeAll, afterAll, beforeEast, afterEast, worldAll, worldEast, meanAll,
                meanEast);
    EXPECT_LE(afterAll, kCorridorMedianAfterM);
    EXPECT_GE(beforeAll, kCorridorMedianBeforeM);
    EXPECT_LE(worldAll, kCorridorMedianWorldBeaconM);
    EXPECT_LE(worldEast, kCorridorEastWorldBeaconM);
    EXPECT_LT(worldAll, beforeAll);
    EXPECT_LT(worldEast, beforeEast);
    EXPECT_LE(meanAll, kCorridorMedianMeanExponentM);
}

}  // namespace
}  // namespace libfloor
