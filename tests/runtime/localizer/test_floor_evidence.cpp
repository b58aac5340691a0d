// SPDX-License-Identifier: GPL-3.0-or-later
// The floor evidence (floor_evidence.hpp) on a hand-made two-floor map, the unheard-AP cost, and
// the filter moving a cloud that stands on the wrong floor of the office sample.
#include "sample_bundles.hpp"

#include <libfloor_rt/localizer/floor_evidence.hpp>
#include <libfloor_rt/localizer/particle_filter.hpp>
#include <libfloor_rt/localizer/wifi_residuals.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace libfloor::rt {
namespace {

// Two 1 m squares, floor 0 at z = 0 and floor 1 at z = 4. AP 0 is strong on floor 0 and weak on
// floor 1, AP 1 the other way round.
struct TwoFloorMap {
    std::vector<NavVertex> vertices{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 4}, {1, 0, 4}, {1, 1, 4}, {0, 1, 4}};
    std::vector<NavTriangle> triangles;
    std::vector<std::uint32_t> pointStart{0, 2, 4, 6, 8, 10, 12, 14, 16};
    std::vector<std::uint16_t> accessPoint{0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
    std::vector<std::int8_t> rssi{-50, -85, -50, -85, -50, -85, -50, -85, -85, -50, -85, -50, -85, -50, -85, -50};
    LocalizerMap map;
    TwoFloorMap() {
        const auto tri = [](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint16_t floor) {
            NavTriangle t;
            t.v[0] = a;
            t.v[1] = b;
            t.v[2] = c;
            t.floor = floor;
            t.area = 0.5f;
            return t;
        };
        triangles = {tri(0, 1, 2, 0), tri(0, 2, 3, 0), tri(4, 5, 6, 1), tri(4, 6, 7, 1)};
        map.mesh = {2, vertices, triangles, {}, {}};
        map.floorElevations = {0.0, 4.0};
        map.meshPredictions.threshold = -100;
        map.meshPredictions.pointCount = 8;
        map.meshPredictions.accessPointCount = 2;
        map.meshPredictions.pointStart = pointStart;
        map.meshPredictions.accessPoint = accessPoint;
        map.meshPredictions.rssi = rssi;
    }
};

WifiObservation scan(double ap0, double ap1) {
    WifiObservation o;
    o.readings = {{0, ap0, 1}, {1, ap1, 1}};
    return o;
}

TEST(FloorEvidence, ScansThatMatchOneFloorMakeItTheMostLikely) {
    TwoFloorMap m;
    FloorEvidence evidence(m.map);
    ParallelRunner runner(1);
    EXPECT_EQ(evidence.mostLikelyFloor(), -1);
    EXPECT_DOUBLE_EQ(evidence.probabilities()[0], 0.5);
    // A scan a little nearer floor 1's predictions: floor 1, but not yet certain.
    evidence.update(m.map.meshPredictions, scan(-70, -62), {}, {}, std::nullopt, runner);
    EXPECT_EQ(evidence.mostLikelyFloor(), 1);
    const double afterOne = evidence.probabilities()[1];
    EXPECT_GT(afterOne, 0.5);
    EXPECT_LT(afterOne, 0.99);
    evidence.update(m.map.meshPredictions, scan(-70, -62), {}, {}, std::nullopt, runner);
    EXPECT_GT(evidence.probabilities()[1], afterOne);
    EXPECT_NEAR(evidence.probabilities()[0] + evidence.probabilities()[1], 1.0, 1e-12);
    EXPECT_EQ(evidence.scans(), 2u);
    evidence.reset();
    EXPECT_EQ(evidence.mostLikelyFloor(), -1);
    EXPECT_DOUBLE_EQ(evidence.probabilities()[1], 0.5);
}

TEST(FloorEvidence, AClimbOnTheBarometerLetsTheScansChangeTheFloorSooner) {
    // Ten scans on floor 0, then one that points at floor 1 (by 13.8 : 1 at σ = 10 dB and the
    // default temperature): with the barometer flat the history holds floor 0; after a 4 m climb
    // the same scan wins.
    TwoFloorMap m;
    ParallelRunner runner(1);
    const auto afterClimbOf = [&](double climbM) {
        FloorEvidence evidence(m.map);
        for (int i = 0; i < 10; ++i) evidence.update(m.map.meshPredictions, scan(-50, -85), {}, {}, 0.0, runner);
        evidence.update(m.map.meshPredictions, scan(-80, -55), {}, {}, climbM, runner);
        return evidence.probabilities()[1];
    };
    const double flat = afterClimbOf(0.0), climbed = afterClimbOf(4.0);
    EXPECT_LT(flat, 0.5);
    EXPECT_GT(climbed, 0.5);
}

TEST(WifiResiduals, AnUnheardApCostsLikeAReadingAtTheUnheardLevel) {
    // Point 0 predicts AP 0 at -50 and AP 1 at -60; the scan hears only AP 0, at -50.
    const std::vector<std::uint32_t> start{0, 2};
    const std::vector<std::uint16_t> ap{0, 1};
    const std::vector<std::int8_t> rssi{-50, -60};
    WifiPredictionView view;
    view.threshold = -100;
    view.pointCount = 1;
    view.accessPointCount = 2;
    view.pointStart = start;
    view.accessPoint = ap;
    view.rssi = rssi;
    WifiObservation o;
    o.readings = {{0, -50.0, 1}};
    const auto logLikelihoodWith = [&](double unheardDbm) {
        WifiLikelihoodModel model;
        model.sigmaDb = 5.0;
        model.outlierCap = 0.0;
        model.unheardDbm = unheardDbm;
        WifiResiduals residuals;
        residuals.begin(view, o, model);
        residuals.markPoint(0);
        residuals.fillRow(0);
        double squared = 0.0;
        return residuals.logLikelihood(0, model, squared);
    };
    EXPECT_DOUBLE_EQ(logLikelihoodWith(-200.0), 0.0);     // off
    EXPECT_DOUBLE_EQ(logLikelihoodWith(-50.0), 0.0);      // predicted below the level: no cost
    EXPECT_NEAR(logLikelihoodWith(-70.0), -0.5 * 100.0 / 25.0, 1e-9);  // 10 dB above -70
}

TEST(FloorEvidenceFilter, ACloudOnTheWrongFloorIsDrawnAgainOnTheFloorTheScansName) {
    const test::SampleBundle& office = test::sampleBundle("office");
    ASSERT_TRUE(office.error.empty()) << office.error;
    const LocalizerMap& map = office.map;
    ASSERT_GE(map.floorElevations.size(), 2u);
    // A place on floor 1 and the scan the map predicts there.
    std::uint32_t vertex = 0;
    while (vertex < map.mesh.vertices.size() && floorOfHeight(map, map.mesh.vertices[vertex].z) != 1) ++vertex;
    ASSERT_LT(vertex, map.mesh.vertices.size());
    const WifiPredictionView& view = map.meshPredictions;
    WifiObservation there;
    for (std::uint32_t k = view.pointStart[vertex]; k < view.pointStart[vertex + 1]; ++k)
        there.readings.push_back({view.accessPoint[k], static_cast<double>(view.rssi[k]), 1});
    ASSERT_GE(there.readings.size(), 3u);

    const auto run = [&](bool useFloorEvidence) {
        LocalizerConfig config;
        config.particleCount = 1000;
        config.useFloorEvidence = useFloorEvidence;
        config.wifiInitialization = false;
        ParticleFilter filter(map, config);
        // The cloud starts on floor 0, under the place the scans come from.
        const NavVertex& v = map.mesh.vertices[vertex];
        EXPECT_TRUE(filter.initializeAt(v.x, v.y, 0, std::nullopt, 3.0));
        bool moved = false;
        int firstOnFloor1 = -1;
        for (int i = 0; i < 6; ++i) {
            FilterObservations obs;
            obs.tMs = 1000 * (i + 1);
            obs.wifi = &there;
            filter.update(obs);
            moved = moved || filter.lastReport().movedToEvidenceFloor;
            if (firstOnFloor1 < 0 && filter.estimate().floor == 1) firstOnFloor1 = i;
            if (useFloorEvidence) EXPECT_EQ(filter.lastReport().evidenceFloor, 1);
        }
        return std::pair{moved, firstOnFloor1};
    };
    // The second scan moves the cloud (after the first, floor 1 is not yet at the 0.95 needed to
    // move). Without the floor evidence the cloud only gets there through the lost-track
    // recovery, which needs its two bad scans and then re-draws a quarter of the particles: the
    // estimate reaches floor 1 at the fifth scan.
    const auto [moved, firstOnFloor1] = run(true);
    EXPECT_TRUE(moved);
    EXPECT_EQ(firstOnFloor1, 1);
    const auto [movedWithout, firstOnFloor1Without] = run(false);
    EXPECT_FALSE(movedWithout);
    EXPECT_EQ(firstOnFloor1Without, 4);
}

}  // namespace
}  // namespace libfloor::rt
