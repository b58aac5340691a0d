// SPDX-License-Identifier: GPL-3.0-or-later
// The filter's pieces on hand-made data (evaluation terms, resampling, Wi-Fi interpolation,
// moves against walls, estimators, smoothing, grid walks) and the whole filter on the office
// sample (determinism over threads, uniform start, elevator rides, lost-track recovery).
#include "sample_bundles.hpp"

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/localizer/estimators.hpp>
#include <libfloor_rt/localizer/fixed_lag_smoother.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/localizer/motion_models.hpp>
#include <libfloor_rt/localizer/observation_likelihoods.hpp>
#include <libfloor_rt/localizer/particle_filter.hpp>
#include <libfloor_rt/localizer/resampling.hpp>
#include <libfloor_rt/localizer/wifi_residuals.hpp>
#include <libfloor_rt/routing/destination_field.hpp>
#include <libfloor_rt/routing/router.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

namespace libfloor::rt {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ObservationLikelihoods, RegionDistributionIsFlatInsideAndContinuousAtTheBorder) {
    const double r = 30.0 * kDegToRad;
    EXPECT_DOUBLE_EQ(regionLogDensity(0.0, r), regionLogDensity(0.9 * r, r));
    EXPECT_NEAR(regionLogDensity(r - 1e-9, r), regionLogDensity(r + 1e-9, r), 1e-6);
    EXPECT_LT(regionLogDensity(2.0 * r, r), regionLogDensity(r, r));
    // The compass term wraps: 350° and 10° are 20° apart.
    EXPECT_DOUBLE_EQ(compassLogLikelihood(350.0 * kDegToRad, 10.0 * kDegToRad, 2 * r), regionLogDensity(0.0, r));
}

TEST(ObservationLikelihoods, ActivityMatchesGroundType) {
    EXPECT_DOUBLE_EQ(activityLikelihood(Activity::Walking, NavSurfaceClass::Floor, 0.0, 0.6), 0.6);
    EXPECT_DOUBLE_EQ(activityLikelihood(Activity::Walking, NavSurfaceClass::Stair, 0.2, 0.6), 0.4);
    EXPECT_DOUBLE_EQ(activityLikelihood(Activity::StairsUp, NavSurfaceClass::Stair, 0.2, 0.6), 0.6);
    EXPECT_DOUBLE_EQ(activityLikelihood(Activity::StairsUp, NavSurfaceClass::Stair, -0.2, 0.6), 0.4);
    EXPECT_DOUBLE_EQ(activityLikelihood(Activity::StairsDown, NavSurfaceClass::Floor, 0.0, 0.6), 0.4);
}

TEST(ObservationLikelihoods, WifiQualityMapsTheMeanRssi) {
    WifiObservation o;
    o.readings = {{0, -70.0, 1}, {1, -90.0, 1}};
    EXPECT_DOUBLE_EQ(wifiQuality(o, -95.0, -65.0), 0.5);
    o.readings = {{0, -99.0, 1}};
    EXPECT_DOUBLE_EQ(wifiQuality(o, -95.0, -65.0), 0.0);
}

std::vector<Particle> weighted(std::initializer_list<double> weights) {
    std::vector<Particle> out;
    double x = 0.0;
    for (const double w : weights) {
        Particle p;
        p.weight = w;
        p.x = x++;
        out.push_back(p);
    }
    return out;
}

TEST(Resampling, SystematicCombTakesEachParticleInProportionToItsWeight) {
    const std::vector<Particle> set = weighted({0.5, 0.25, 0.25, 0.0});
    EXPECT_DOUBLE_EQ(effectiveSampleSize(set), 1.0 / (0.25 + 0.0625 + 0.0625));
    std::vector<std::uint32_t> ancestors;
    systematicAncestors(set, 0.5, ancestors);
    EXPECT_EQ(ancestors, (std::vector<std::uint32_t>{0, 0, 1, 2}));
    std::vector<Particle> particles = set, scratch;
    applyAncestors(particles, ancestors, scratch);
    for (const Particle& p : particles) EXPECT_DOUBLE_EQ(p.weight, 0.25);
    EXPECT_DOUBLE_EQ(particles[1].x, 0.0);
    EXPECT_DOUBLE_EQ(particles[3].x, 2.0);
}

TEST(WifiResiduals, InterpolatesTheCornerPredictionsBarycentrically) {
    // Three points, two APs; AP 1 is not stored at point 2 and reads as the threshold.
    const std::vector<std::uint32_t> start{0, 2, 4, 5};
    const std::vector<std::uint16_t> ap{0, 1, 0, 1, 0};
    const std::vector<std::int8_t> rssi{-50, -60, -70, -80, -90};
    WifiPredictionView view;
    view.threshold = -100;
    view.pointCount = 3;
    view.accessPointCount = 2;
    view.pointStart = start;
    view.accessPoint = ap;
    view.rssi = rssi;
    WifiObservation o;
    o.readings = {{0, -60.0, 1}, {1, -75.0, 1}};
    WifiResiduals residuals;
    residuals.begin(view, o);
    for (std::uint32_t p = 0; p < 3; ++p) residuals.markPoint(p);
    for (std::size_t i = 0; i < residuals.markedCount(); ++i) residuals.fillRow(i);
    const std::uint32_t points[3] = {0, 1, 2};
    const float b[3] = {0.5f, 0.25f, 0.25f};
    const double p0 = 0.5 * -50 + 0.25 * -70 + 0.25 * -90, p1 = 0.5 * -60 + 0.25 * -80 + 0.25 * -100;
    const double expected = (-60 - p0) * (-60 - p0) + (-75 - p1) * (-75 - p1);
    EXPECT_NEAR(residuals.squaredResidual(points, b), expected, 1e-3);
    EXPECT_NEAR(residuals.squaredResidual(2), 30.0 * 30.0 + 25.0 * 25.0, 1e-3);
}

// Two 2 m x 1 m strips, joined only at x in [0, 1] (as in test_nav_mesh_locator.cpp).
struct HandMesh {
    std::vector<NavVertex> vertices{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                    {2, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}};
    std::vector<NavTriangle> triangles;
    LocalizerMap map;
    HandMesh() {
        const auto tri = [](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::int32_t n0, std::int32_t n1, std::int32_t n2) {
            NavTriangle t;
            t.v[0] = a;
            t.v[1] = b;
            t.v[2] = c;
            t.neighbour[0] = n0;
            t.neighbour[1] = n1;
            t.neighbour[2] = n2;
            t.area = 0.5f;
            return t;
        };
        triangles = {tri(0, 1, 4, -1, 3, 1), tri(0, 4, 3, 0, 4, -1), tri(1, 2, 5, -1, -1, 3), tri(1, 5, 4, 2, -1, 0),
                     tri(3, 4, 8, 1, 7, 5),  tri(3, 8, 7, 4, -1, -1), tri(4, 6, 9, -1, -1, 7), tri(4, 9, 8, 6, -1, 4)};
        map.mesh = {1, vertices, triangles, {}, {}};
        map.floorElevations = {0.0};
    }
};

TEST(MeshTransition, AMoveThroughAWallKeepsTheParticleInPlace) {
    HandMesh m;
    NavMeshLocator locator(m.map.mesh);
    LocalizerConfig config;
    config.turnSigmaRad = 0.0;
    config.stepSigmaM = 0.0;
    config.stepScaleWalk = 0.0;  // the particle's gait stays at its scale of 1
    Particle p;
    p.x = 1.6;
    p.y = 0.5;
    p.cell = 2;
    p.heading = kPi / 2;  // up, into the wall at y = 1
    RandomStream random(1, 1, 0);
    const MotionInput step{true, 1.0, 0.0};
    EXPECT_FALSE(predictOnMesh(p, step, config, locator, m.map, random));
    EXPECT_DOUBLE_EQ(p.x, 1.6);
    EXPECT_DOUBLE_EQ(p.y, 0.5);
    // Through the opening at x < 1 the same step arrives in the upper strip.
    p.x = 0.4;
    p.cell = 1;
    EXPECT_TRUE(predictOnMesh(p, step, config, locator, m.map, random));
    EXPECT_NEAR(p.y, 1.2, 1e-9);
    EXPECT_TRUE(p.cell == 4u || p.cell == 5u);
    // The gyroscope turn is applied before the move (L9022): a quarter turn left from +x.
    Particle q;
    q.x = 0.2;
    q.y = 0.5;
    q.cell = 1;
    EXPECT_TRUE(predictOnMesh(q, {true, 1.0, kPi / 2}, config, locator, m.map, random));
    EXPECT_NEAR(q.x, 0.2, 1e-9);
    EXPECT_NEAR(q.y, 1.2, 1e-9);
}

TEST(LocalizerMapFloors, AHeightBelongsToTheNearestFloorAndAHalfWayLandingToTheLowerOne) {
    // Split levels as in the museum sample: L1 1.2 m beside L0, L2 at 4.5 m; listed out of order.
    LocalizerMap map;
    map.floorElevations = {1.2, 0.0, 4.5};
    EXPECT_EQ(floorOfHeight(map, 0.0), 1);
    EXPECT_EQ(floorOfHeight(map, 0.5), 1);   // on the ramp, still nearer L0
    EXPECT_EQ(floorOfHeight(map, 0.6), 1);   // half-way: the lower floor
    EXPECT_EQ(floorOfHeight(map, 0.7), 0);
    EXPECT_EQ(floorOfHeight(map, 2.8), 0);
    EXPECT_EQ(floorOfHeight(map, 2.9), 2);
    EXPECT_EQ(floorOfHeight(map, -3.0), 1);  // below everything: the lowest floor
    EXPECT_EQ(floorOfHeight(map, 9.0), 2);
    map.floorElevations.clear();
    EXPECT_EQ(floorOfHeight(map, 2.0), 0);
}

TEST(Estimators, TheClusterEstimateStaysInTheHeavierModeWhileTheMeanFallsBetween) {
    HandMesh m;
    NavMeshLocator locator(m.map.mesh);
    std::vector<Particle> set;
    for (int i = 0; i < 60; ++i) {
        Particle p;
        p.x = 1.8;
        p.y = 0.5;
        p.weight = 0.6 / 60;
        set.push_back(p);
    }
    for (int i = 0; i < 40; ++i) {
        Particle p;
        p.x = 1.8;
        p.y = 1.5;
        p.weight = 0.4 / 40;
        set.push_back(p);
    }
    const PositionEstimate mean = weightedMean(set, 1);
    EXPECT_NEAR(mean.y, 0.9, 1e-9);  // on the wall between the strips
    ClusterEstimator cluster(m.map, 0.5, 0.4);
    const PositionEstimate best = cluster.estimate(set, &locator);
    ASSERT_TRUE(best.valid);
    EXPECT_NEAR(best.y, 0.5, 1e-9);
    EXPECT_NEAR(best.sigmaM, mean.sigmaM, 1e-12);
    EXPECT_DOUBLE_EQ(best.floorProbability, 1.0);
}

TEST(FixedLagSmoother, GivesTheEstimateOfLagUpdatesBackWithTheCurrentWeights) {
    FixedLagSmoother smoother(2);
    std::vector<Particle> set = weighted({0.5, 0.5});
    for (std::uint64_t u = 1; u <= 2; ++u) {
        for (Particle& p : set) p.y = static_cast<double>(u);
        smoother.record(static_cast<std::int64_t>(u) * 1000, u, set);
        EXPECT_FALSE(smoother.smoothed(set, 1));
    }
    for (Particle& p : set) p.y = 3.0;
    smoother.record(3000, 3, set);
    // Particle 1 turned out right: all weight on it, and its past is what counts.
    set[0].weight = 0.0;
    set[1].weight = 1.0;
    const auto s = smoother.smoothed(set, 1);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->update, 1u);
    EXPECT_DOUBLE_EQ(s->estimate.x, 1.0);
    EXPECT_DOUBLE_EQ(s->estimate.y, 1.0);
    // After a resampling that keeps only particle 1's line, the history follows it.
    smoother.reorder({1, 1});
    EXPECT_DOUBLE_EQ(smoother.smoothed(set, 1)->estimate.x, 1.0);
    EXPECT_EQ(smoother.flush(set, 1).size(), 2u);
}

TEST(TrackEvaluation, ScoresTheEstimateInForceAtEveryTruthTime) {
    const std::vector<TrackPoint> track{{1000, 0.0, 0.0, 0, false}, {2000, 3.0, 0.0, 1, true}};
    const std::vector<TruthPoint> truth{{500, 0.0, 0.0, 0}, {1500, 0.0, 4.0, 0}, {2500, 3.0, 1.0, 0}, {3000, 3.0, 2.0, 1}};
    const TrackEvaluation ev = evaluateTrack(track, truth);
    ASSERT_EQ(ev.points.size(), 3u);  // the first truth point is before the first estimate
    EXPECT_DOUBLE_EQ(ev.points[0].errorM, 4.0);
    EXPECT_DOUBLE_EQ(ev.medianM, 2.0);
    EXPECT_DOUBLE_EQ(ev.floorHitRate, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(ev.lostShare, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(quantile({1.0, 2.0, 3.0, 4.0, 5.0}, 0.75), 4.0);
}

class OfficeFilter : public ::testing::Test {
protected:
    void SetUp() override {
        sample = &test::sampleBundle("office");
        ASSERT_TRUE(sample->error.empty()) << sample->error;
    }
    const test::SampleBundle* sample = nullptr;
};

std::vector<FilterObservations> syntheticInputs() {
    std::vector<FilterObservations> inputs;
    for (int k = 0; k < 40; ++k) {
        FilterObservations o;
        o.tMs = 500 * (k + 1);
        o.motion.step = k % 5 != 4;
        o.motion.strength = 0.9;
        o.motion.headingChange = k % 10 == 0 ? 0.3 : 0.0;
        o.compassHeading = 0.1 * k;
        o.activity = Activity::Walking;
        o.barometricAltitudeM = 0.01 * k;
        inputs.push_back(o);
    }
    return inputs;
}

TEST_F(OfficeFilter, UniformStartCoversEveryFloorAndTheSameSeedGivesTheSameParticlesOnAnyThreadCount) {
    std::vector<std::vector<Particle>> results;
    for (const unsigned threads : {1u, 3u}) {
        LocalizerConfig config;
        config.particleCount = 2000;
        config.seed = 7;
        config.threads = threads;
        ParticleFilter filter(sample->map, config);
        filter.initializeUniform();
        std::set<int> floors;
        double total = 0.0;
        for (const Particle& p : filter.particles()) {
            floors.insert(p.floor);
            total += p.weight;
        }
        EXPECT_EQ(floors.size(), sample->map.floorElevations.size());
        EXPECT_NEAR(total, 1.0, 1e-9);
        for (const FilterObservations& o : syntheticInputs()) filter.update(o);
        results.emplace_back(filter.particles().begin(), filter.particles().end());
    }
    ASSERT_EQ(results[0].size(), results[1].size());
    for (std::size_t i = 0; i < results[0].size(); ++i) {
        EXPECT_EQ(results[0][i].x, results[1][i].x);
        EXPECT_EQ(results[0][i].y, results[1][i].y);
        EXPECT_EQ(results[0][i].weight, results[1][i].weight);
    }
    LocalizerConfig other;
    other.particleCount = 2000;
    other.seed = 8;
    ParticleFilter filter(sample->map, other);
    filter.initializeUniform();
    EXPECT_NE(filter.particles()[0].x, results[0][0].x);
}

TEST_F(OfficeFilter, AKnownStartStaysWithinItsRadius) {
    LocalizerConfig config;
    config.particleCount = 500;
    ParticleFilter filter(sample->map, config);
    ASSERT_TRUE(filter.initializeAt(15.0, 7.5, 0, 0.0, 1.0));
    for (const Particle& p : filter.particles()) {
        EXPECT_LE(std::hypot(p.x - 15.0, p.y - 7.5), 1.0 + 1e-9);
        EXPECT_EQ(p.floor, 0);
        EXPECT_DOUBLE_EQ(p.heading, 0.0);
    }
    EXPECT_FALSE(filter.initializeAt(-50.0, -50.0, 0, std::nullopt));  // off the building
    EXPECT_FALSE(filter.initializeAt(15.0, 7.5, 9, std::nullopt));     // no such floor
}

TEST_F(OfficeFilter, ParticlesInTheElevatorCabinRideWhenTheBarometerClimbs) {
    const NavMeshView& mesh = sample->map.mesh;
    ASSERT_FALSE(mesh.elevatorStops.empty());
    const ElevatorIndex elevators = buildElevatorIndex(mesh);
    // A point in the lowest stop's cabin.
    std::size_t lowest = 0;
    for (std::size_t s = 0; s < elevators.stops.size(); ++s)
        if (elevators.stops[s].z < elevators.stops[lowest].z) lowest = s;
    const NavElevatorStop& stop = mesh.elevatorStops[lowest];
    const NavTriangle& cabin = mesh.triangles[mesh.cabinTriangles[stop.firstCabin]];
    double cx = 0.0, cy = 0.0;
    for (const std::uint32_t v : cabin.v) {
        cx += mesh.vertices[v].x / 3.0;
        cy += mesh.vertices[v].y / 3.0;
    }
    LocalizerConfig config;
    config.particleCount = 300;
    config.useWifi = false;
    ParticleFilter filter(sample->map, config);
    ASSERT_TRUE(filter.initializeAt(cx, cy, stop.floor, std::nullopt, 0.0));
    const double upper = sample->map.floorElevations[1] - sample->map.floorElevations[0];
    std::size_t rides = 0;
    for (int k = 0; k <= 12; ++k) {
        FilterObservations o;
        o.tMs = 1000 * (k + 1);
        o.activity = Activity::Standing;
        o.barometricAltitudeM = std::min(1.0, k / 8.0) * upper;  // an 8 s ride up one floor
        filter.update(o);
        rides += filter.lastReport().elevatorRides;
    }
    EXPECT_GT(rides, 0u);
    EXPECT_EQ(filter.estimate().floor, 1);
    EXPECT_GT(filter.estimate().floorProbability, 0.9);
}

TEST_F(OfficeFilter, ALostCloudIsReseededWhereTheWifiScanFits) {
    LocalizerConfig config;
    config.particleCount = 2000;
    ParticleFilter filter(sample->map, config);
    // Everybody starts in the west end of the corridor; the scan says "next to ap-3" (26, 7.5, floor 0).
    ASSERT_TRUE(filter.initializeAt(3.0, 7.5, 0, 0.0, 1.0));
    WifiObservation scan;
    const NavMeshLocator& locator = filter.locator();
    const auto at = locator.locate({26.0, 7.5, 0.0});
    ASSERT_TRUE(at);
    const WifiPredictionView& view = sample->map.meshPredictions;
    for (std::uint32_t ap = 0; ap < view.accessPointCount; ++ap) {
        double v = 0.0;
        for (int i = 0; i < 3; ++i) v += at->barycentric[i] * view.at(sample->map.mesh.triangles[at->triangle].v[i], ap);
        scan.readings.push_back({ap, v, 1});
    }
    bool reseeded = false;
    for (int k = 0; k < 4; ++k) {
        scan.tMs = 1000 * (k + 1);
        FilterObservations o;
        o.tMs = scan.tMs;
        o.wifi = &scan;
        filter.update(o);
        reseeded = reseeded || filter.lastReport().reseeded > 0;
    }
    EXPECT_TRUE(reseeded);
    EXPECT_LT(std::hypot(filter.estimate().x - 26.0, filter.estimate().y - 7.5), 4.0);
}

TEST_F(OfficeFilter, TheWifiExponentTempersEachScanWhileTracking) {
    // The same cloud weighed by the same scan: with exponent 0.5 every log-weight ratio is half
    // of what the full likelihood gives.
    WifiObservation scan;
    const auto at = ParticleFilter(sample->map, LocalizerConfig{}).locator().locate({26.0, 7.5, 0.0});
    ASSERT_TRUE(at);
    const WifiPredictionView& view = sample->map.meshPredictions;
    for (std::uint32_t ap = 0; ap < view.accessPointCount; ++ap) {
        double v = 0.0;
        for (int i = 0; i < 3; ++i) v += at->barycentric[i] * view.at(sample->map.mesh.triangles[at->triangle].v[i], ap);
        scan.readings.push_back({ap, v + 3.0 * std::sin(ap), 1});
    }
    scan.tMs = 1000;
    FilterObservations o;
    o.tMs = scan.tMs;
    o.wifi = &scan;
    std::vector<std::vector<double>> logWeights;
    for (const double exponent : {1.0, 0.5}) {
        LocalizerConfig config;
        config.particleCount = 400;
        config.wifiLikelihoodExponent = exponent;
        config.resampleRatio = 0.0;  // keep the particles in place, to compare them one by one
        config.useFloorEvidence = false;
        config.estimateRssiOffset = false;
        ParticleFilter filter(sample->map, config);
        ASSERT_TRUE(filter.initializeAt(20.0, 7.5, 0, 0.0, 6.0));
        filter.update(o);
        ASSERT_EQ(filter.lastReport().reseeded, 0u);
        std::vector<double> w;
        for (const Particle& p : filter.particles()) w.push_back(std::log(p.weight));
        logWeights.push_back(w);
    }
    std::size_t compared = 0;
    for (std::size_t i = 1; i < logWeights[0].size(); ++i) {
        const double full = logWeights[0][i] - logWeights[0][0], tempered = logWeights[1][i] - logWeights[1][0];
        if (!std::isfinite(full)) continue;
        EXPECT_NEAR(tempered, 0.5 * full, 1e-6 * (1.0 + std::abs(full)));
        ++compared;
    }
    EXPECT_GT(compared, 300u);
}

TEST_F(OfficeFilter, GridRandomWalksFollowTheHeadingWithErrorCompensation) {
    ASSERT_TRUE(sample->map.hasGrid);
    LocalizerConfig config;
    config.transition = TransitionModel::GridRandomWalk;
    config.turnSigmaRad = 0.0;
    config.stepSigmaM = 0.0;
    config.gridEdgeSigmaRad = 0.1;
    const std::uint32_t start = sample->map.grid.findVertex(5.0, 7.5, 0.0);
    ASSERT_NE(start, kNoVertex);
    Particle p;
    p.cell = start;
    const NavPoint s = sample->map.grid.position(start);
    p.heading = 3.0 * kDegToRad;  // a heading no grid edge has; stays inside the 2 m wide corridor
    RandomStream random(3, 1, 0);
    for (int k = 0; k < 10; ++k) ASSERT_TRUE(predictOnGrid(p, {true, 1.0, 0.0}, config, sample->map, random));
    const double dx = p.x - s.x, dy = p.y - s.y;
    EXPECT_NEAR(std::hypot(dx, dy), 7.0, 0.5);                 // 10 walks of 0.7 m
    EXPECT_NEAR(std::atan2(dy, dx) * kRadToDeg, 3.0, 2.0);     // the compensated mean direction, not 0° or 45°
}

TEST(Localizer, AnUnusableMapIsReportedNotUsed) {
    LocalizerMap empty;
    Localizer localizer(empty);
    EXPECT_EQ(localizer.status(), Status::InvalidArgument);
    EXPECT_NE(localizer.detail().find("no triangles"), std::string::npos);
    EXPECT_FALSE(localizer.push(AccelerometerEvent{{0, std::nullopt}, {0.0, 0.0, 9.81}}));
    EXPECT_FALSE(localizer.estimate().valid);
}

TEST_F(OfficeFilter, TheLocalizerUpdatesAfterATimeoutWithoutSteps) {
    Localizer localizer(sample->map, LocalizerConfig{.particleCount = 200});
    std::size_t updates = 0;
    for (int k = 0; k <= 350; ++k) {  // 3.5 s of a phone lying still at 100 Hz
        const SensorTime t{10 * k, std::nullopt};
        updates += localizer.push(AccelerometerEvent{t, {0.0, 0.0, 9.80665}});
        localizer.push(GyroscopeEvent{t, {0.0, 0.0, 0.0}});
    }
    EXPECT_EQ(updates, 3u);
    EXPECT_TRUE(localizer.estimate().valid);
    EXPECT_EQ(localizer.estimate().tMs, 3000);
}

}  // namespace
}  // namespace libfloor::rt

namespace libfloor::rt {
namespace {

// The navigation prior (3.43) with the router's destination field: particles stepping towards
// the destination gain weight over those stepping away.
TEST_F(OfficeFilter, TheDestinationFieldFavoursParticlesWalkingTowardsIt) {
    const Router router(routingMapOf(sample->bundle));
    RouteQuery query;
    query.to = {30.0, 7.5, 0, std::nullopt};
    const DestinationField field = DestinationField::compute(router, query);
    ASSERT_TRUE(field.ok()) << field.message();
    LocalizerConfig config;
    config.particleCount = 400;
    config.turnSigmaRad = 0.0;
    config.stepSigmaM = 0.0;
    config.resampleRatio = 0.0;  // keep the weights to look at them
    config.estimator = EstimatorKind::WeightedMean;
    Localizer localizer(sample->map, config);
    ASSERT_EQ(localizer.setDestination(field), Status::Ok);
    ParticleFilter filter(sample->map, config);
    filter.setDestinationField(std::vector<float>(field.vertexDistances().begin(), field.vertexDistances().end()));
    ASSERT_TRUE(filter.initializeAt(15.0, 7.5, 0, std::nullopt, 0.2));  // uniform headings in the corridor
    FilterObservations step;
    step.tMs = 500;
    step.motion = {true, 1.0, 0.0};
    filter.update(step);
    double east = 0.0, west = 0.0;
    std::size_t eastCount = 0, westCount = 0;
    for (const Particle& p : filter.particles()) {
        if (p.weight == 0.0) continue;  // blocked by the corridor walls
        if (std::cos(p.heading) > 0.9) {
            east += p.weight;
            ++eastCount;
        } else if (std::cos(p.heading) < -0.9) {
            west += p.weight;
            ++westCount;
        }
    }
    ASSERT_GT(eastCount, 10u);
    ASSERT_GT(westCount, 10u);
    // (3.43): κ_dest / (1 − κ_dest) = 0.7 / 0.3 per particle.
    EXPECT_NEAR((east / eastCount) / (west / westCount), 0.7 / 0.3, 1e-6);
    EXPECT_GT(filter.estimate().x, 15.0);
    Localizer mismatched(sample->map, LocalizerConfig{.transition = TransitionModel::GridRandomWalk});
    EXPECT_EQ(mismatched.setDestination(field), Status::InvalidArgument);
}

}  // namespace
}  // namespace libfloor::rt
