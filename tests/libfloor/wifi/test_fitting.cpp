// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic_survey.hpp"

#include <libfloor/model/references.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/model_fitting.hpp>
#include <libfloor/wifi/observations.hpp>
#include <libfloor/wifi/reference_split.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace libfloor {
namespace {

using testing::TruthAp;

PropagationParams ldTruth(Vec3 position, double txPower, double exponent) {
    PropagationParams p;
    p.position = position;
    p.txPower = txPower;
    p.exponent = exponent;
    return p;
}

WifiModelFit fitAll(const Building& b, WifiModelKind kind, const WifiFitOptions& options = {}) {
    const WifiEnvironment env(b);
    std::vector<Diagnostic> diagnostics;
    const ObservationSet set = collectObservations(env, b, collectReferenceSamples(b), diagnostics);
    EXPECT_TRUE(diagnostics.empty());
    return fitWifiModel(env, b, set, kind, options);
}

// 60 references (three scans each, as the thesis's protocol records several per place) with
// 4 dB noise per reading. Horizontal position within 1.5 m and γ within 0.3. All references
// are at phone height, and few lie closer to an AP than its height above them, so that height
// is weakly identifiable and trades off against P0 (P0 is the RSSI at 1 m): the test allows
// 1.8 m on the height and 3 dB on P0, and checks what matters, the predicted field, within
// 1.5 dB RMS of the true one over the floor.
TEST(WifiFitting, RecoversLogDistanceParametersAndPositions) {
    Building b = testing::makeLayout({.floors = 1, .width = 40, .depth = 30});
    std::vector<TruthAp> truth;
    const std::vector<PropagationParams> params{ldTruth({12, 9, 2.6}, -38, 2.2), ldTruth({30, 20, 2.4}, -45, 2.8),
                                                ldTruth({20, 25, 2.8}, -42, 2.5)};
    for (std::size_t i = 0; i < params.size(); ++i) {
        truth.push_back({testing::addAccessPoint(b, "ap-" + std::to_string(i)), params[i], traitsOf(WifiModelKind::Ld)});
    }
    testing::addReferences(b, truth, 60, 3, 4.0, 42);
    const WifiModelFit fit = fitAll(b, WifiModelKind::Ld);
    const WifiEnvironment env(b);
    ASSERT_EQ(fit.accessPoints.size(), 3u);
    for (std::size_t i = 0; i < params.size(); ++i) {
        const AccessPointFit& ap = fit.accessPoints[i];
        ASSERT_EQ(ap.status, ApFitStatus::Fitted);
        const PropagationParams& got = *ap.model.everywhere;
        SCOPED_TRACE(ap.accessPointId);
        EXPECT_LT(distance(xy(got.position), xy(params[i].position)), 1.5);
        EXPECT_LT(std::abs(std::abs(got.position.z - 1.2) - std::abs(params[i].position.z - 1.2)), 1.8);
        EXPECT_NEAR(got.txPower, params[i].txPower, 3.0);
        EXPECT_NEAR(got.exponent, params[i].exponent, 0.3);
        EXPECT_NEAR(ap.rmse, 4.0, 0.6);  // the noise level: neither over- nor under-fitted
        double squared = 0.0;
        int count = 0;
        for (double x = 0.5; x < 40; x += 1.0) {
            for (double y = 0.5; y < 30; y += 1.0) {
                const Vec3 p{x, y, 1.2};
                const double e = predictRssi(env, got, {}, p) - predictRssi(env, params[i], {}, p);
                squared += e * e;
                ++count;
            }
        }
        EXPECT_LT(std::sqrt(squared / count), 1.5);
    }
}

TEST(WifiFitting, KnownPositionGivesTheClosedFormFit) {
    Building b = testing::makeLayout({.floors = 1, .width = 30, .depth = 30});
    const std::size_t ap = testing::addAccessPoint(b, "ap-0");
    b.accessPoints[ap].floor = "F0";
    b.accessPoints[ap].position = Vec3{10, 10, 2.5};
    testing::addReferences(b, {{ap, ldTruth({10, 10, 2.5}, -41, 2.4), traitsOf(WifiModelKind::Ld)}}, 40, 2, 0.0, 3);
    const WifiModelFit fit = fitAll(b, WifiModelKind::Ld);
    const PropagationParams& got = *fit.accessPoints[0].model.everywhere;
    EXPECT_EQ(got.position, (Vec3{10, 10, 2.5}));  // kept
    EXPECT_NEAR(got.txPower, -41.0, 1e-4);          // noise-free: exact but for the tiny ridge
    EXPECT_NEAR(got.exponent, 2.4, 1e-4);
    EXPECT_LT(fit.accessPoints[0].rmse, 1e-4);
}

TEST(WifiFitting, KeepsParametersWithinTheirBounds) {
    Building b = testing::makeLayout({.floors = 1, .width = 30, .depth = 30});
    const std::size_t ap = testing::addAccessPoint(b, "ap-0");
    b.accessPoints[ap].floor = "F0";
    b.accessPoints[ap].position = Vec3{10, 10, 2.5};
    // A transmitter far stronger and flatter than any real one: P0 = 0 dBm, γ = 0.5.
    testing::addReferences(b, {{ap, ldTruth({10, 10, 2.5}, 0.0, 0.5), traitsOf(WifiModelKind::Ld)}}, 30, 1, 0.0, 5);
    const PropagationParams& got = *fitAll(b, WifiModelKind::Ld).accessPoints[0].model.everywhere;
    EXPECT_GE(got.txPower, -90.0);
    EXPECT_LE(got.txPower, -10.0);
    EXPECT_GE(got.exponent, 1.0);
    EXPECT_LE(got.exponent, 6.0);
    EXPECT_NEAR(got.txPower, -10.0, 1e-9);  // the bound is active
}

// A layout with many walls; the AP positions are known, so the attenuations are well posed.
TEST(WifiFitting, RecoversWallAndSlabAttenuations) {
    Building b = testing::makeLayout({.floors = 2, .width = 40, .depth = 30, .wallsAcross = 5, .wallsAlong = 3,
                                      .acrossMaterial = WallMaterial::Concrete, .alongMaterial = WallMaterial::Drywall});
    PropagationParams p = ldTruth({13, 11, 2.5}, -40, 2.2);
    p.slabAttenuation = -12;
    p.wallAttenuation[obstacleClassOf(WallMaterial::Concrete)] = -7;
    p.wallAttenuation[obstacleClassOf(WallMaterial::Drywall)] = -2;
    const std::size_t ap = testing::addAccessPoint(b, "ap-0");
    b.accessPoints[ap].floor = "F0";
    b.accessPoints[ap].position = p.position;
    testing::addReferences(b, {{ap, p, traitsOf(WifiModelKind::Ldcw)}}, 120, 2, 2.0, 11);
    const PropagationParams got = *fitAll(b, WifiModelKind::Ldcw).accessPoints[0].model.everywhere;
    EXPECT_NEAR(got.wallAttenuation[obstacleClassOf(WallMaterial::Concrete)], -7.0, 1.0);
    EXPECT_NEAR(got.wallAttenuation[obstacleClassOf(WallMaterial::Drywall)], -2.0, 1.0);
    EXPECT_NEAR(got.slabAttenuation, -12.0, 1.5);
    EXPECT_NEAR(got.txPower, -40.0, 2.0);
    EXPECT_NEAR(got.exponent, 2.2, 0.3);
    // A material no line crossed keeps its empiric attenuation.
    EXPECT_EQ(got.wallAttenuation[obstacleClassOf(WallMaterial::Metal)],
              empiricParams({}).wallAttenuation[obstacleClassOf(WallMaterial::Metal)]);
}

// Unknown positions with walls: the full two-stage search still explains the data to noise level.
TEST(WifiFitting, WallModelWithUnknownPositionReachesTheNoiseLevel) {
    Building b = testing::makeLayout({.floors = 2, .width = 40, .depth = 30, .wallsAcross = 5, .wallsAlong = 3});
    PropagationParams p = ldTruth({22, 14, 2.5}, -40, 2.2);
    p.slabAttenuation = -12;
    p.wallAttenuation[obstacleClassOf(WallMaterial::Concrete)] = -7;
    p.wallAttenuation[obstacleClassOf(WallMaterial::Drywall)] = -2;
    const std::size_t ap = testing::addAccessPoint(b, "ap-0");
    testing::addReferences(b, {{ap, p, traitsOf(WifiModelKind::Ldcw)}}, 100, 1, 2.0, 12);
    const AccessPointFit fit = fitAll(b, WifiModelKind::Ldcw).accessPoints[0];
    ASSERT_EQ(fit.status, ApFitStatus::Fitted);
    EXPECT_LT(fit.rmse, 2.6);
    EXPECT_LT(distance(xy(fit.model.everywhere->position), xy(p.position)), 2.0);
}

TEST(WifiFitting, FlagsAccessPointsWithTooFewObservations) {
    Building b = testing::makeLayout({.floors = 1, .width = 30, .depth = 30});
    const std::size_t few = testing::addAccessPoint(b, "ap-few");
    const std::size_t one = testing::addAccessPoint(b, "ap-one");
    const std::size_t unseen = testing::addAccessPoint(b, "ap-unseen");
    testing::addReferences(b, {{few, ldTruth({5, 5, 2.5}, -40, 2), {}}}, 7, 1, 1.0, 1);
    // Twenty scans, all at one place.
    testing::addReferences(b, {{one, ldTruth({5, 5, 2.5}, -40, 2), {}}}, 1, 20, 1.0, 2);
    const WifiModelFit fit = fitAll(b, WifiModelKind::Ld);
    EXPECT_EQ(fit.accessPoints[few].status, ApFitStatus::TooFewObservations);
    EXPECT_EQ(fit.accessPoints[few].observations, 7);
    EXPECT_EQ(fit.accessPoints[one].status, ApFitStatus::SinglePlace);
    EXPECT_EQ(fit.accessPoints[one].observations, 20);
    EXPECT_EQ(fit.accessPoints[unseen].status, ApFitStatus::TooFewObservations);
    EXPECT_EQ(fit.accessPoints[unseen].observations, 0);
    EXPECT_FALSE(fit.accessPoints[few].hasModel());
}

TEST(WifiFitting, MergesVirtualAccessPointsAndIgnoresCase) {
    Building b = testing::makeLayout({.floors = 1, .width = 30, .depth = 30});
    const std::size_t ap = testing::addAccessPoint(b, "ap-0", 3);
    testing::addReferences(b, {{ap, ldTruth({5, 5, 2.5}, -40, 2), {}}}, 10, 2, 1.0, 1);
    for (auto& ref : b.references) {
        for (auto& scan : ref.scans) {
            for (auto& r : scan.readings) {
                for (char& c : r.bssid) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            }
        }
    }
    const WifiEnvironment env(b);
    std::vector<Diagnostic> diagnostics;
    const ObservationSet set = collectObservations(env, b, collectReferenceSamples(b), diagnostics);
    EXPECT_EQ(set.readings[ap].size(), 20u);  // one reading per scan, not three
    const auto& scan = b.references[0].scans[0];
    const double mean = (scan.readings[0].rssi + scan.readings[1].rssi + scan.readings[2].rssi) / 3;
    EXPECT_NEAR(set.readings[ap][0].rssi, mean, 1e-12);
}

TEST(WifiFitting, PerFloorModelFitsOneSetPerFloor) {
    Building b = testing::makeLayout({.floors = 3, .width = 30, .depth = 20});
    PropagationParams p = ldTruth({10, 10, 2.5}, -40, 2.5);
    p.slabAttenuation = -15;
    const std::size_t ap = testing::addAccessPoint(b, "ap-0");
    testing::addReferences(b, {{ap, p, traitsOf(WifiModelKind::Ldc)}}, 90, 1, 1.0, 4);
    const AccessPointFit fit = fitAll(b, WifiModelKind::LdcPerFloor).accessPoints[0];
    ASSERT_EQ(fit.status, ApFitStatus::Fitted);
    ASSERT_TRUE(fit.model.everywhere.has_value());
    for (std::size_t f = 0; f < 3; ++f) EXPECT_TRUE(fit.model.perFloor[f].has_value()) << f;
    EXPECT_LT(fit.rmse, 1.3);
    const AccessPointFit inside = fitAll(b, WifiModelKind::LdcPerFloorInside).accessPoints[0];
    const WifiEnvironment env(b);
    for (std::size_t f = 0; f < 3; ++f) {
        ASSERT_TRUE(inside.model.perFloor[f].has_value());
        EXPECT_LT(env.distanceOutside(inside.model.perFloor[f]->position), 1e-3) << f;
    }
}

// Held-out references pick the right model.
TEST(WifiFitting, HeldOutErrorPrefersTheModelTheDataCameFrom) {
    auto report = [](bool walls) {
        Building b = testing::makeLayout({.floors = 1, .width = 40, .depth = 30, .wallsAcross = 4, .wallsAlong = 2});
        std::vector<TruthAp> truth;
        const std::vector<Vec3> positions{{8, 8, 2.5}, {30, 22, 2.5}, {20, 5, 2.2}};
        for (std::size_t i = 0; i < positions.size(); ++i) {
            PropagationParams p = ldTruth(positions[i], -40, 2.2);
            p.slabAttenuation = -12;
            p.wallAttenuation[obstacleClassOf(WallMaterial::Concrete)] = walls ? -8 : 0;
            p.wallAttenuation[obstacleClassOf(WallMaterial::Drywall)] = walls ? -3 : 0;
            truth.push_back({testing::addAccessPoint(b, "ap-" + std::to_string(i)), p, traitsOf(WifiModelKind::Ldcw)});
        }
        testing::addReferences(b, truth, 120, 1, 3.0, walls ? 21 : 22);
        WifiFitRequest request;
        request.kinds = {WifiModelKind::Ld, WifiModelKind::Ldcw};
        request.testFraction = 0.3;
        request.seed = 5;
        return fitWifiModels(b, request);
    };
    const WifiFitReport withWalls = report(true);
    ASSERT_EQ(withWalls.models.size(), 2u);
    EXPECT_LT(*withWalls.models[1].testRmse, *withWalls.models[0].testRmse - 1.0);
    EXPECT_LT(*withWalls.models[1].testRmse, 3.8);
    const WifiFitReport withoutWalls = report(false);
    // The simpler model is not worse on held-out data when there are no walls in the data.
    EXPECT_LE(*withoutWalls.models[0].testRmse, *withoutWalls.models[1].testRmse + 0.3);
}

}  // namespace
}  // namespace libfloor
