// SPDX-License-Identifier: Apache-2.0
// The simulator's radio world: the shadowing field has the exponential correlation it is built
// for, every transmitter draws its own parameters from the documented priors (clamped), access
// points at estimated positions are moved and known ones are not, one transmitter's world does
// not depend on the others, and the same seed gives the same world.
#include <libfloor_rt/simulation/radio_world.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace libfloor::rt {
namespace {

// Pooled over many fields and random point pairs at 3D distance d:
// mean f(p) f(p + d u) / σ², the empirical correlation.
double empiricalCorrelation(double d, double lengthM, int fields, int pairs) {
    constexpr double kSigma = 4.0;
    double sum = 0.0;
    for (int f = 0; f < fields; ++f) {
        SimRandom random(1000 + static_cast<std::uint64_t>(f), "field");
        const ShadowingField field(kSigma, lengthM, 256, random);
        SimRandom points(77 + static_cast<std::uint64_t>(f), "points");
        for (int i = 0; i < pairs; ++i) {
            const double x = points.uniform(0.0, 100.0), y = points.uniform(0.0, 100.0), z = points.uniform(0.0, 10.0);
            // A uniform direction on the sphere.
            const double uz = points.uniform(-1.0, 1.0);
            const double azimuth = points.uniform(0.0, 2.0 * std::numbers::pi);
            const double r = std::sqrt(1.0 - uz * uz);
            sum += field.at(x, y, z) * field.at(x + d * r * std::cos(azimuth), y + d * r * std::sin(azimuth), z + d * uz);
        }
    }
    return sum / (kSigma * kSigma * fields * pairs);
}

TEST(RadioWorld, ShadowingFieldHasTheExponentialCorrelationOfItsLength) {
    constexpr double kLengthM = 3.0;
    for (const double d : {0.0, 0.5, 1.0, 3.0, 6.0, 12.0}) {
        const double measured = empiricalCorrelation(d, kLengthM, 100, 200);
        const double model = std::exp(-d / kLengthM);
        std::printf("[ radio world ] shadowing correlation at %4.1f m: %.3f (model %.3f)\n", d, measured, model);
        EXPECT_NEAR(measured, model, 0.03) << "d = " << d << " m";
    }
    // Another length scales the same way.
    EXPECT_NEAR(empiricalCorrelation(5.0, 10.0, 100, 200), std::exp(-0.5), 0.03);
}

TEST(RadioWorld, ShadowingFieldIsDeterministicAndOffWithoutSpread) {
    SimRandom a(5, "s"), b(5, "s"), c(6, "s");
    const ShadowingField fa(4.0, 3.0, 256, a), fb(4.0, 3.0, 256, b), fc(4.0, 3.0, 256, c);
    EXPECT_EQ(fa.at(1.5, -2.0, 3.0), fb.at(1.5, -2.0, 3.0));
    EXPECT_NE(fa.at(1.5, -2.0, 3.0), fc.at(1.5, -2.0, 3.0));
    SimRandom d(5, "s");
    const ShadowingField none(0.0, 3.0, 256, d);
    EXPECT_EQ(none.at(1.0, 2.0, 3.0), 0.0);
}

SimulationScene manyAccessPoints(std::size_t count) {
    SimulationScene scene = test::twoFloorScene();
    scene.accessPoints.clear();
    for (std::size_t i = 0; i < count; ++i) {
        SimAccessPoint ap;
        ap.id = "ap-" + std::to_string(i);
        ap.bssids = {"02:00:00:00:" + std::to_string(10 + i / 100) + ":" + std::to_string(10 + i % 100)};
        ap.x = static_cast<double>(i % 20);
        ap.y = static_cast<double>(i % 10);
        ap.z = 2.5;
        scene.accessPoints.push_back(ap);
    }
    return scene;
}

struct Moments {
    double mean = 0.0, sd = 0.0, min = 1e300, max = -1e300;
};

template <typename Get>
Moments momentsOf(const std::vector<RadioTransmitter>& ts, Get get) {
    Moments m;
    for (const RadioTransmitter& t : ts) {
        m.mean += get(t);
        m.min = std::min(m.min, get(t));
        m.max = std::max(m.max, get(t));
    }
    m.mean /= static_cast<double>(ts.size());
    for (const RadioTransmitter& t : ts) m.sd += (get(t) - m.mean) * (get(t) - m.mean);
    m.sd = std::sqrt(m.sd / static_cast<double>(ts.size() - 1));
    return m;
}

TEST(RadioWorld, EveryAccessPointDrawsItsOwnParametersFromThePriors) {
    const RadioWorldOptions options;
    ASSERT_EQ(checkRadioWorldOptions(options), "");
    const RadioWorld world = drawRadioWorld(manyAccessPoints(2000), options, 11);
    ASSERT_EQ(world.accessPoints.size(), 2000u);
    // 2000 draws: the sample mean is within ±0.3 sd of the prior's, the sd within ±10 % (the
    // clamp at 2.5 sd moves 1.2 % of the draws to its bounds and shrinks the sd by 1 %).
    const auto check = [](const Moments& m, const NormalPrior& prior, double low, double high, const char* name) {
        EXPECT_NEAR(m.mean, prior.mean, 0.3 * prior.sd) << name;
        EXPECT_NEAR(m.sd, prior.sd, 0.1 * prior.sd) << name;
        EXPECT_GE(m.min, low - 1e-12) << name;
        EXPECT_LE(m.max, high + 1e-12) << name;
        std::printf("[ radio world ] %-22s mean %7.2f sd %5.2f range [%7.2f, %7.2f] (prior N(%.1f, %.1f^2))\n", name, m.mean, m.sd,
                    m.min, m.max, prior.mean, prior.sd);
    };
    check(momentsOf(world.accessPoints, [](const RadioTransmitter& t) { return t.txPowerDbm; }), options.txPowerDbm, -52.5, -27.5, "P0");
    check(momentsOf(world.accessPoints, [](const RadioTransmitter& t) { return t.exponent; }), options.exponent, 1.5, 3.5, "exponent");
    check(momentsOf(world.accessPoints, [](const RadioTransmitter& t) { return t.slabLossDb; }), options.slabLossDb, -25.0, -5.0,
          "slab loss");
    for (std::size_t m = 0; m < kSimMaterialCount; ++m) {
        const NormalPrior& prior = options.wallLossDb[m];
        const Moments moments = momentsOf(world.accessPoints, [m](const RadioTransmitter& t) { return t.wallLossDb[m]; });
        const std::string name = "wall loss, material " + std::to_string(m);
        // Where mean + 2.5 sd is above 0 dB (drywall, glass, unknown) the cut at 0 moves the
        // mean: bounds only.
        if (prior.mean + options.clampSds * prior.sd > 0.0) {
            EXPECT_LE(moments.max, 0.0) << name;
            EXPECT_GE(moments.min, prior.mean - options.clampSds * prior.sd - 1e-12) << name;
        } else {
            check(moments, prior, prior.mean - options.clampSds * prior.sd, prior.mean + options.clampSds * prior.sd, name.c_str());
        }
    }
    // Parameters of one AP are independent of each other: P0 and γ uncorrelated.
    const Moments p0 = momentsOf(world.accessPoints, [](const RadioTransmitter& t) { return t.txPowerDbm; });
    const Moments gamma = momentsOf(world.accessPoints, [](const RadioTransmitter& t) { return t.exponent; });
    double covariance = 0.0;
    for (const RadioTransmitter& t : world.accessPoints) covariance += (t.txPowerDbm - p0.mean) * (t.exponent - gamma.mean);
    EXPECT_LT(std::abs(covariance / (1999.0 * p0.sd * gamma.sd)), 0.1);
}

TEST(RadioWorld, SameSeedSameWorldAndOneTransmitterDoesNotMoveAnother) {
    const SimulationScene scene = test::twoFloorScene();
    const RadioWorldOptions options;
    const RadioWorld a = drawRadioWorld(scene, options, 3);
    const RadioWorld b = drawRadioWorld(scene, options, 3);
    const RadioWorld c = drawRadioWorld(scene, options, 4);
    ASSERT_EQ(a.accessPoints.size(), 2u);
    ASSERT_EQ(a.beacons.size(), 1u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(a.accessPoints[i].txPowerDbm, b.accessPoints[i].txPowerDbm);
        EXPECT_EQ(a.accessPoints[i].exponent, b.accessPoints[i].exponent);
        EXPECT_EQ(a.meanRssiDbm(a.accessPoints[i], 12.0, 4.0, 1.2), b.meanRssiDbm(b.accessPoints[i], 12.0, 4.0, 1.2));
        EXPECT_NE(a.accessPoints[i].txPowerDbm, c.accessPoints[i].txPowerDbm);
    }
    EXPECT_NE(a.accessPoints[0].txPowerDbm, a.accessPoints[1].txPowerDbm);
    // Adding an AP in front leaves ap-a's and ap-b's worlds as they were.
    SimulationScene more = scene;
    SimAccessPoint extra = scene.accessPoints[0];
    extra.id = "ap-extra";
    more.accessPoints.insert(more.accessPoints.begin(), extra);
    const RadioWorld d = drawRadioWorld(more, options, 3);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(d.accessPoints[i + 1].txPowerDbm, a.accessPoints[i].txPowerDbm);
        EXPECT_EQ(d.meanRssiDbm(d.accessPoints[i + 1], 12.0, 4.0, 1.2), a.meanRssiDbm(a.accessPoints[i], 12.0, 4.0, 1.2));
    }
    // The beacon's P0 centres on its advertised tx power.
    EXPECT_NE(a.beacons[0].txPowerDbm, scene.beacons[0].txPower);
    EXPECT_NEAR(a.beacons[0].txPowerDbm, scene.beacons[0].txPower, options.clampSds * options.beaconTxPowerSdDb);
}

TEST(RadioWorld, OnlyAccessPointsAtEstimatedPositionsAreMoved) {
    SimulationScene scene = manyAccessPoints(400);
    for (std::size_t i = 0; i < scene.accessPoints.size(); i += 2) scene.accessPoints[i].positionEstimated = true;
    const RadioWorld world = drawRadioWorld(scene, RadioWorldOptions{}, 8);
    EXPECT_EQ(world.movedAccessPoints, 200u);
    double sumSq = 0.0, sumSqZ = 0.0;
    for (std::size_t i = 0; i < scene.accessPoints.size(); ++i) {
        const SimAccessPoint& ap = scene.accessPoints[i];
        const RadioTransmitter& t = world.accessPoints[i];
        if (!ap.positionEstimated) {
            EXPECT_EQ(t.x, ap.x);
            EXPECT_EQ(t.y, ap.y);
            EXPECT_EQ(t.z, ap.z);
            continue;
        }
        sumSq += (t.x - ap.x) * (t.x - ap.x) + (t.y - ap.y) * (t.y - ap.y);
        sumSqZ += (t.z - ap.z) * (t.z - ap.z);
    }
    EXPECT_NEAR(std::sqrt(sumSq / 400.0), 2.0, 0.2);  // per horizontal axis
    EXPECT_NEAR(std::sqrt(sumSqZ / 200.0), 0.5, 0.05);
}

TEST(RadioWorld, BadOptionsAreNamed) {
    RadioWorldOptions o;
    o.shadowingCorrelationM = 0.0;
    EXPECT_EQ(checkRadioWorldOptions(o), "radio world: the shadowing correlation length must be a finite number > 0 m");
    o = {};
    o.txPowerDbm.sd = -1.0;
    EXPECT_EQ(checkRadioWorldOptions(o), "radio world: P0 sd must be a finite number >= 0");
    o = {};
    o.exponent.mean = std::nan("");
    EXPECT_EQ(checkRadioWorldOptions(o), "radio world: exponent mean is not a finite number");
    o = {};
    o.wallLossDb[2].sd = std::numeric_limits<double>::infinity();
    EXPECT_EQ(checkRadioWorldOptions(o), "radio world: wall loss of material 2 sd must be a finite number >= 0");
}

TEST(RadioWorld, TheWorldHasItsOwnSeedApartFromTheWalk) {
    const SimulationScene scene = test::twoFloorScene();
    const auto plan = straightWalkPlan(test::loopStops(1));
    SimulationOptions options;
    options.seed = 5;
    const SimulatedWalk base = simulateWalk(scene, plan, options);
    options.radioWorld.seed = 5;
    EXPECT_EQ(simulatedLogText(simulateWalk(scene, plan, options)), simulatedLogText(base));  // default: the walk's seed
    options.radioWorld.seed = 6;
    const SimulatedWalk otherWorld = simulateWalk(scene, plan, options);
    EXPECT_EQ(otherWorld.radioWorld.seed, 6u);
    // Same walk (truth, steps, scan times), other RSSIs.
    ASSERT_EQ(otherWorld.truth.size(), base.truth.size());
    EXPECT_EQ(otherWorld.truth.back().x, base.truth.back().x);
    std::vector<std::int64_t> scanTimesA, scanTimesB;
    std::vector<int> rssiA, rssiB;
    for (const SensorEvent& e : base.log.events)
        if (const auto* s = std::get_if<WifiScanEvent>(&e)) {
            scanTimesA.push_back(s->time.tMs);
            for (const WifiReading& r : s->readings) rssiA.push_back(r.rssi);
        }
    for (const SensorEvent& e : otherWorld.log.events)
        if (const auto* s = std::get_if<WifiScanEvent>(&e)) {
            scanTimesB.push_back(s->time.tMs);
            for (const WifiReading& r : s->readings) rssiB.push_back(r.rssi);
        }
    EXPECT_EQ(scanTimesA, scanTimesB);
    EXPECT_NE(rssiA, rssiB);
}

}  // namespace
}  // namespace libfloor::rt
