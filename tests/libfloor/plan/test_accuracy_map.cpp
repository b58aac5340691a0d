// SPDX-License-Identifier: GPL-3.0-or-later
// The expected-accuracy map's terms on inputs whose answer is known: the walkable-extent term of
// a rectangular corridor (its chords in closed form), the radio term of a linear radio map (an
// exact gradient), information only ever lowering the bound, and deterministic figures.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/plan/accuracy_map.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace libfloor {
namespace {

// One floor: a rectangle `width` × `depth` with no walls, optionally one beacon at its centre.
Building rectangleBuilding(double width, double depth, bool beacon) {
    Building b;
    b.id = "rect";
    Floor f;
    f.id = "f0";
    f.polygons.push_back({"outline", "", PolygonRole::Add, false, {{0, 0}, {width, 0}, {width, depth}, {0, depth}}});
    b.floors.push_back(f);
    if (beacon) {
        Beacon bc;
        bc.id = "b1";
        bc.uuid = "f7826da6-4fa2-4e98-8024-bc5b71e0893e";
        bc.major = 1;
        bc.minor = 1;
        bc.floor = "f0";
        bc.position = {width / 2, depth / 2, 2.5};
        b.beacons.push_back(bc);
    }
    return b;
}

struct Compiled {
    std::vector<std::byte> bytes;
    rt::MapBundle bundle;
};

void compile(const Building& building, Compiled& out) {
    const MapBuildResult built = buildMapBundle(building);
    ASSERT_TRUE(built.ok) << (built.diagnostics.empty() ? "" : built.diagnostics.front().message);
    out.bytes = built.bundle;
    ASSERT_EQ(out.bundle.open(out.bytes), rt::Status::Ok) << out.bundle.detail();
}

// The chord through p along u inside the rectangle [x0, x1] × [y0, y1], at most `limit` each way.
double rectangleChord(Vec2 p, Vec2 u, double x0, double x1, double y0, double y1, double limit) {
    auto reach = [&](double dx, double dy) {
        double t = limit;
        if (dx > 0) t = std::min(t, (x1 - p.x) / dx);
        if (dx < 0) t = std::min(t, (x0 - p.x) / dx);
        if (dy > 0) t = std::min(t, (y1 - p.y) / dy);
        if (dy < 0) t = std::min(t, (y0 - p.y) / dy);
        return t;
    };
    return reach(u.x, u.y) + reach(-u.x, -u.y);
}

TEST(AccuracyMap, CorridorGeometryTermIsTheChordsOfItsRectangle) {
    Compiled c;
    compile(rectangleBuilding(40.0, 2.0, false), c);
    const AccuracyMapOptions options;
    const AccuracyModel model = prepareAccuracyModel(c.bundle, options);
    ASSERT_FALSE(model.centroid.empty());
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Vec2& v : model.vertex) {
        x0 = std::min(x0, v.x);
        x1 = std::max(x1, v.x);
        y0 = std::min(y0, v.y);
        y1 = std::max(y1, v.y);
    }
    const AccuracyMap map = evaluateAccuracy(model);
    for (std::size_t t = 0; t < model.centroid.size(); ++t) {
        Information2 expected{0, 0, 0};
        for (int k = 0; k < 8; ++k) {
            const double a = std::numbers::pi * k / 8.0;
            const Vec2 u{std::cos(a), std::sin(a)};
            const double chord = rectangleChord(model.centroid[t], u, x0, x1, y0, y1, options.maxChordM);
            const double information = 12.0 / (chord * chord) / 4.0;
            expected[0] += information * u.x * u.x;
            expected[1] += information * u.x * u.y;
            expected[2] += information * u.y * u.y;
        }
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(model.geometry[t][i], expected[i], 1e-9 * (1.0 + std::abs(expected[i])));
        // No transmitter: the local bound is the geometry's alone, and nothing tells places apart.
        const Information2& g = model.geometry[t];
        EXPECT_DOUBLE_EQ(map.localM[t], std::sqrt((g[0] + g[2]) / (g[0] * g[2] - g[1] * g[1])));
        EXPECT_EQ(map.boundM[t], std::max(map.localM[t], map.ambiguityM[t]));
    }
    // In the middle of a long corridor of walkable width w the term is 9/w² across and 3/w² along
    // (over the 8 directions Σ sin⁴ = 3, Σ sin² cos² = 1; the chord along it, 40 m, adds ~0):
    // the across term is three times the along term.
    const std::size_t middle = static_cast<std::size_t>(
        std::min_element(model.centroid.begin(), model.centroid.end(),
                         [](Vec2 a, Vec2 b) { return std::abs(a.x - 20.0) < std::abs(b.x - 20.0); }) -
        model.centroid.begin());
    EXPECT_GT(model.geometry[middle][2], 2.9 * model.geometry[middle][0]);
    EXPECT_LT(model.geometry[middle][2], 3.0 * model.geometry[middle][0]);
    EXPECT_NEAR(model.geometry[middle][1], 0.0, 1e-3 * model.geometry[middle][2]);
    EXPECT_EQ(model.accessPointsHeard + model.beaconsHeard, 0u);
    // Without readings the posterior over the corridor is its whole length: RMS distance from
    // the middle of a 40 m line is about 40/sqrt(12) = 11.5 m.
    EXPECT_GT(map.ambiguityM[middle], 10.0);
    EXPECT_LT(map.ambiguityM[middle], 12.5);
}

TEST(AccuracyMap, LinearRadioMapGivesItsExactGradient) {
    Compiled c;
    compile(rectangleBuilding(12.0, 10.0, false), c);
    const AccuracyModel model = prepareAccuracyModel(c.bundle, AccuracyMapOptions{});
    TransmitterField field;
    field.detectionDbm = -90.0;
    constexpr double kGx = -1.5, kGy = 0.5, kVariance = 25.0;
    for (const Vec2& v : model.vertex) {
        field.rssi.push_back(-50.0 + kGx * v.x + kGy * v.y);
        field.variance.push_back(kVariance);
    }
    const std::vector<Information2> j = transmitterContribution(model, field).information;
    ASSERT_EQ(j.size(), model.centroid.size());
    for (const Information2& i : j) {
        EXPECT_NEAR(i[0], kGx * kGx / kVariance, 1e-9);
        EXPECT_NEAR(i[1], kGx * kGy / kVariance, 1e-9);
        EXPECT_NEAR(i[2], kGy * kGy / kVariance, 1e-9);
    }
    // Below the detection level nothing is heard.
    for (double& v : field.rssi) v -= 100.0;
    for (const Information2& i : transmitterContribution(model, field).information) EXPECT_EQ(i[0] + i[1] + i[2], 0.0);
}

// Information adds: the local bound never grows. (The ambiguity may: a transmitter that tells
// near places apart but not a far look-alike shifts the posterior's weight outwards.)
TEST(AccuracyMap, AddedTransmitterNeverWorsensTheLocalBound) {
    Compiled c;
    compile(rectangleBuilding(30.0, 20.0, true), c);
    const AccuracyModel model = prepareAccuracyModel(c.bundle, AccuracyMapOptions{});
    EXPECT_EQ(model.beaconsHeard, 1u);
    const AccuracyMap before = evaluateAccuracy(model);
    TransmitterField field;
    for (const Vec2& v : model.vertex) {
        field.rssi.push_back(-40.0 - 25.0 * std::log10(std::max(1.0, std::hypot(v.x - 2.0, v.y - 2.0))));
        field.variance.push_back(32.0);
    }
    const AccuracyMap after = evaluateAccuracy(model, {transmitterContribution(model, field)});
    std::size_t better = 0;
    for (std::size_t t = 0; t < before.boundM.size(); ++t) {
        EXPECT_LE(after.localM[t], before.localM[t] + 1e-12);
        better += after.localM[t] < before.localM[t] - 1e-6;
    }
    EXPECT_GT(better, before.boundM.size() / 2);
    EXPECT_LT(after.floors[0].p90M, before.floors[0].p90M);
}

TEST(AccuracyMap, SameBundleGivesTheSameFigures) {
    Compiled c;
    compile(rectangleBuilding(30.0, 20.0, true), c);
    const AccuracyMap a = evaluateAccuracy(prepareAccuracyModel(c.bundle, AccuracyMapOptions{}));
    const AccuracyMap b = evaluateAccuracy(prepareAccuracyModel(c.bundle, AccuracyMapOptions{}));
    EXPECT_EQ(a.boundM, b.boundM);
    ASSERT_EQ(a.floors.size(), 1u);
    EXPECT_EQ(a.floors[0].p90M, b.floors[0].p90M);
    EXPECT_GE(a.floors[0].p90M, a.floors[0].medianM);
}

TEST(AccuracyMap, OptionsOutOfRangeAreNamed) {
    AccuracyMapOptions o;
    EXPECT_EQ(checkAccuracyMapOptions(o), "");
    o.scanSigmaDb = 0.0;
    EXPECT_NE(checkAccuracyMapOptions(o).find("scan sigma"), std::string::npos);
    o = {};
    o.targetM = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(checkAccuracyMapOptions(o).find("target"), std::string::npos);
}

}  // namespace
}  // namespace libfloor
