// SPDX-License-Identifier: GPL-3.0-or-later
// The build's empiric fallback: an access point at a known position that gets no model of the
// requested kind (no references near it, no parameters) is predicted with eld-empiric (P0 = -40
// dBm, γ = 3, thesis L11559-11563) instead of being left out; the option off leaves it out; and a
// bundle mixing fitted and empiric access points opens and carries the localizer.
#include "bundle_test_support.hpp"

#include "../wifi/synthetic_survey.hpp"

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <variant>

namespace libfloor {
namespace {

using testing::AlignedBytes;

constexpr double kEmpiricX = 22.0;
constexpr double kEmpiricY = 5.0;
constexpr double kPhoneHeight = 1.2;  // the build's prediction height: the AP at it leaves only horizontal distance

std::string errorsOf(const MapBuildResult& result) {
    std::string text;
    for (const Diagnostic& d : result.diagnostics)
        if (d.severity == Severity::Error) text += formatDiagnostic(d, "test") + "\n";
    return text;
}

const Diagnostic* findDiagnostic(const MapBuildResult& result, const std::string& code, const std::string& elementId) {
    for (const Diagnostic& d : result.diagnostics)
        if (d.code == code && d.elementId == elementId) return &d;
    return nullptr;
}

// One open floor, 30 x 10 m, without walls: "ap-01" read at 40 references (fitted), "ap-02" at
// a known position and never read, "ap-03" with neither a position nor readings.
Building surveyedAndDrawn() {
    Building b = testing::makeLayout({.floors = 1, .width = 30, .depth = 10});
    PropagationParams truth;
    truth.position = {5.0, 5.0, 2.5};
    truth.txPower = -38.0;
    truth.exponent = 2.4;
    const std::size_t fitted = testing::addAccessPoint(b, "ap-01");
    b.accessPoints[fitted].floor = "F0";
    b.accessPoints[fitted].position = Vec3{5.0, 5.0, 2.5};
    testing::addReferences(b, {{fitted, truth, traitsOf(WifiModelKind::Ldcw)}}, 40, 2, 2.0, 17);
    const std::size_t drawn = testing::addAccessPoint(b, "ap-02");
    b.accessPoints[drawn].floor = "F0";
    b.accessPoints[drawn].position = Vec3{kEmpiricX, kEmpiricY, kPhoneHeight};
    testing::addAccessPoint(b, "ap-03");
    return b;
}

MapBuildResult buildOpen(const Building& building, MapBuildOptions options, AlignedBytes& bytes, rt::MapBundle& bundle) {
    MapBuildResult result = buildMapBundle(building, options);
    EXPECT_TRUE(result.ok) << errorsOf(result);
    bytes = AlignedBytes(result.bundle);
    EXPECT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    return result;
}

TEST(MapBuildEmpiric, AnAccessPointAtAKnownPositionWithoutDataGetsTheEmpiricModel) {
    const Building building = surveyedAndDrawn();
    AlignedBytes bytes({});
    rt::MapBundle bundle;
    // Without the survey correction, which would pull ap-02 down where the references did not
    // hear it (checked below): here the stored values are the empiric model's.
    const MapBuildOptions modelOnly{.includeGrid = true, .surveyCorrection = false};
    const MapBuildResult result = buildOpen(building, modelOnly, bytes, bundle);
    ASSERT_TRUE(result.ok);
    EXPECT_TRUE(result.counts.fitted);
    EXPECT_EQ(result.counts.accessPoints, 3u);
    EXPECT_EQ(result.counts.modelledAccessPoints, 2u);
    EXPECT_EQ(result.counts.empiricAccessPoints, 1u);

    // The fallback is one info naming the AP and where it is in the file; the AP without a
    // position is still a warning, now telling that a position would do.
    const Diagnostic* note = findDiagnostic(result, "wifi-model-empiric", "ap-02");
    ASSERT_NE(note, nullptr);
    EXPECT_EQ(note->severity, Severity::Info);
    EXPECT_EQ(note->pointer, "/accessPoints/1");
    EXPECT_NE(note->message.find("'ap-02' has no 'ldcw' model"), std::string::npos) << note->message;
    EXPECT_NE(note->message.find("too few readings"), std::string::npos) << note->message;
    EXPECT_NE(note->message.find("'eld-empiric' (P0 -40 dBm, exponent 3)"), std::string::npos) << note->message;
    EXPECT_EQ(findDiagnostic(result, "wifi-model-missing", "ap-02"), nullptr);
    EXPECT_EQ(findDiagnostic(result, "wifi-model-empiric", "ap-01"), nullptr);
    const Diagnostic* missing = findDiagnostic(result, "wifi-model-missing", "ap-03");
    ASSERT_NE(missing, nullptr);
    EXPECT_EQ(missing->severity, Severity::Warning);
    EXPECT_NE(missing->hint.find("known position"), std::string::npos) << missing->hint;

    ASSERT_EQ(bundle.accessPoints().size(), 3u);
    EXPECT_EQ(bundle.accessPoints()[0].model, "ldcw");
    const rt::BundleAccessPoint& empiric = bundle.accessPoints()[1];
    EXPECT_EQ(empiric.model, "eld-empiric");
    EXPECT_TRUE(empiric.hasPosition);
    EXPECT_DOUBLE_EQ(empiric.x, kEmpiricX);
    EXPECT_DOUBLE_EQ(empiric.y, kEmpiricY);
    EXPECT_DOUBLE_EQ(empiric.z, kPhoneHeight);
    EXPECT_EQ(empiric.txPower, -40.0);
    EXPECT_EQ(empiric.exponent, 3.0);
    EXPECT_EQ(bundle.accessPoints()[2].model, "");

    // One open floor: no wall or slab between the AP and the phone, so the prediction is
    // -40 - 30 log10(d) with the distance clamped to 1 m; stored rounded to whole dBm (1 dB
    // levels: the building fits the prediction budget).
    const rt::WifiPredictionView& grid = bundle.gridPredictions();
    const rt::NavGridView view = bundle.navGrid();
    ASSERT_EQ(grid.pointCount, view.vertices.size());
    std::size_t nearOne = 0, nearTen = 0, fittedStored = 0;
    for (std::uint32_t v = 0; v < grid.pointCount; ++v) {
        const rt::NavPoint p = view.position(v);
        ASSERT_NEAR(p.z, 0.0, 1e-6);
        const double d = std::hypot(p.x - kEmpiricX, p.y - kEmpiricY);
        const double stored = grid.at(v, 1);
        EXPECT_NEAR(stored, -40.0 - 30.0 * std::log10(std::max(d, 1.0)), 0.5 + 1e-6) << "vertex " << v << " at " << d << " m";
        if (d <= 1.0) {
            EXPECT_NEAR(stored, -40.0, 1.0);
            ++nearOne;
        }
        if (std::abs(d - 10.0) <= 0.2) {
            EXPECT_NEAR(stored, -70.0, 1.0);
            ++nearTen;
        }
        fittedStored += grid.at(v, 0) > grid.threshold;
        EXPECT_EQ(grid.at(v, 2), grid.threshold);  // no model, nothing stored
    }
    EXPECT_GT(nearOne, 10u);
    EXPECT_GT(nearTen, 10u);
    EXPECT_EQ(fittedStored, grid.pointCount);
    EXPECT_GT(bundle.meshPredictions().rssi.size(), 0u);

    const MapBuildResult again = buildMapBundle(building, modelOnly);
    EXPECT_TRUE(again.bundle == result.bundle);

    // With it (the default), the 40 references that never heard ap-02 pull its map down
    // towards the detection level (-95 dBm) where the empiric model says -40 to -75 dBm. By
    // little: the hyperparameters come from ap-01's readings, which are its model plus noise,
    // so the cross-validation finds a weak spatial signal (σ_f small against σ_n).
    AlignedBytes correctedBytes({});
    rt::MapBundle corrected;
    const MapBuildResult withCorrection = buildOpen(building, {}, correctedBytes, corrected);
    ASSERT_TRUE(withCorrection.counts.surveyCorrected);
    const rt::WifiPredictionView& model = bundle.meshPredictions();
    const rt::WifiPredictionView& map = corrected.meshPredictions();
    ASSERT_EQ(map.pointCount, model.pointCount);
    double pulled = 0.0;
    for (std::uint32_t v = 0; v < map.pointCount; ++v) {
        EXPECT_LE(map.at(v, 1), model.at(v, 1) + 0.5) << "vertex " << v;
        pulled += model.at(v, 1) - map.at(v, 1);
    }
    std::printf("ap-02 pulled down by %.1f dB on average over the mesh\n", pulled / map.pointCount);
    EXPECT_GT(pulled / map.pointCount, 0.5);
}

TEST(MapBuildEmpiric, OptionOffLeavesTheAccessPointWithoutPredictions) {
    AlignedBytes bytes({});
    rt::MapBundle bundle;
    const MapBuildResult result = buildOpen(surveyedAndDrawn(), MapBuildOptions{.empiricFallback = false}, bytes, bundle);
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(result.counts.modelledAccessPoints, 1u);
    EXPECT_EQ(result.counts.empiricAccessPoints, 0u);
    EXPECT_EQ(findDiagnostic(result, "wifi-model-empiric", "ap-02"), nullptr);
    const Diagnostic* missing = findDiagnostic(result, "wifi-model-missing", "ap-02");
    ASSERT_NE(missing, nullptr);
    EXPECT_EQ(missing->severity, Severity::Warning);
    EXPECT_EQ(bundle.accessPoints()[1].model, "");
    const rt::WifiPredictionView& mesh = bundle.meshPredictions();
    for (std::uint32_t v = 0; v < mesh.pointCount; ++v) ASSERT_EQ(mesh.at(v, 1), mesh.threshold) << "vertex " << v;
}

TEST(MapBuildEmpiric, TheAccessPointsOwnEmpiricParametersAreUsed) {
    Building building = surveyedAndDrawn();
    WifiModelParams own;
    own.model = "eld-empiric";
    own.txPower = -45.0;
    own.exponent = 2.5;
    building.accessPoints[1].models.push_back(own);
    AlignedBytes bytes({});
    rt::MapBundle bundle;
    const MapBuildResult result = buildOpen(building, MapBuildOptions{.includeGrid = false}, bytes, bundle);
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(result.counts.empiricAccessPoints, 1u);
    const Diagnostic* note = findDiagnostic(result, "wifi-model-empiric", "ap-02");
    ASSERT_NE(note, nullptr);
    EXPECT_NE(note->message.find("(P0 -45 dBm, exponent 2.5, its own parameters)"), std::string::npos) << note->message;
    EXPECT_EQ(bundle.accessPoints()[1].model, "eld-empiric");
    EXPECT_EQ(bundle.accessPoints()[1].txPower, -45.0);
    EXPECT_EQ(bundle.accessPoints()[1].exponent, 2.5);
}

// The office with one more AP drawn where no reference hears it: 8 fitted ldcw + 1 eld-empiric.
// The walk simulator hears it (at its known position, in the simulator's own radio world), the
// localizer reads the mixed predictions, and the track is as good as docs/wifi-models.md says
// (this walk, seed 4, 2000 particles: median 1.92 m, 96.0 % on the right floor).
TEST(MapBuildEmpiric, MixedKindsBundleCarriesTheLocalizer) {
    Building building = testing::officeBuilding();
    AccessPoint drawn;
    drawn.id = "ap-drawn";
    drawn.bssids = {"0a:4f:b1:10:09:30"};
    drawn.floor = "F1";
    drawn.position = Vec3{20.0, 12.0, 2.8};
    building.accessPoints.push_back(drawn);
    AlignedBytes bytes({});
    rt::MapBundle bundle;
    const MapBuildResult result = buildOpen(building, MapBuildOptions{.includeGrid = false}, bytes, bundle);
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(result.counts.modelledAccessPoints, 9u);
    EXPECT_EQ(result.counts.empiricAccessPoints, 1u);
    const std::size_t last = bundle.accessPoints().size() - 1;
    EXPECT_EQ(bundle.accessPoints()[0].model, "ldcw");
    EXPECT_EQ(bundle.accessPoints()[last].model, "eld-empiric");

    const rt::LocalizerMap map = rt::localizerMapOf(bundle);
    ASSERT_EQ(rt::checkLocalizerMap(map), "");
    rt::SimulationOptions simulation;
    simulation.seed = 4;
    simulation.durationLimitS = 150.0;
    const rt::BundleSimulation sim = rt::simulateWalk(bundle, simulation);
    ASSERT_TRUE(sim.ok) << sim.error;
    std::size_t heard = 0;
    for (const rt::SensorEvent& e : sim.walk.log.events)
        if (const auto* scan = std::get_if<rt::WifiScanEvent>(&e))
            for (const rt::WifiReading& r : scan->readings) heard += r.bssid == drawn.bssids.front();
    EXPECT_GT(heard, 5u) << "the simulator did not hear the empiric AP";

    rt::LocalizerConfig config;
    config.particleCount = 2000;
    config.seed = 4;
    config.threads = 2;
    rt::Localizer localizer(map, config);
    std::vector<rt::TrackPoint> track;
    for (const rt::SensorEvent& e : sim.walk.log.events) {
        if (!localizer.push(e)) continue;
        const rt::PositionEstimate& est = localizer.estimate();
        track.push_back({est.tMs, est.x, est.y, est.floor, est.lost});
    }
    std::vector<rt::TruthPoint> truth;
    for (const rt::TruthSample& t : sim.walk.truth)
        truth.push_back({static_cast<std::int64_t>(std::llround(t.tS * 1000.0)), t.x, t.y, t.floor});
    const rt::TrackEvaluation evaluation = rt::evaluateTrack(track, truth);
    std::printf("[ mixed kinds ] %zu updates, %zu truth points, median %.2f m, p90 %.2f m, floor %.1f %%, heard %zu\n",
                track.size(), evaluation.points.size(), evaluation.medianM, evaluation.p90M, 100.0 * evaluation.floorHitRate,
                heard);
    EXPECT_GT(evaluation.points.size(), 100u);
    EXPECT_LE(std::round(evaluation.medianM * 100.0) / 100.0, 1.92);
    EXPECT_GE(std::round(evaluation.floorHitRate * 1000.0) / 1000.0, 0.960);
}

}  // namespace
}  // namespace libfloor
