// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/model/references.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace libfloor {
namespace {

// Two 20 x 10 m floors 3 m apart, one wall, a non-walkable room, an opening and an elevator.
Building twoFloors() {
    Building b;
    b.id = "test";
    for (int f = 0; f < 2; ++f) {
        Floor floor;
        floor.id = "F" + std::to_string(f);
        floor.elevation = 3.0 * f;
        floor.polygons.push_back({floor.id + "-outline", "", PolygonRole::Add, false, {{0, 0}, {20, 0}, {20, 10}, {0, 10}}});
        if (f == 1) floor.polygons.push_back({"F1-hole", "", PolygonRole::Remove, false, {{2, 2}, {6, 2}, {6, 6}, {2, 6}}});
        Wall wall;
        wall.id = floor.id + "-wall-1";
        wall.start = {10, 0};
        wall.end = {10, 10};
        floor.walls.push_back(wall);
        Room closet;
        closet.id = floor.id + "-closet";
        closet.points = {{15, 6}, {19, 6}, {19, 9}, {15, 9}};
        closet.walkable = false;
        floor.rooms.push_back(closet);
        b.floors.push_back(floor);
    }
    b.elevators.push_back({"lift", "", {{15, 1}, {17, 1}, {17, 3}, {15, 3}}, {"F0", "F1"}, {}});
    b.accessPoints.push_back({"ap-1", "", {"02:00:00:00:01:00", "02:00:00:00:01:01"}, "F0", Vec3{4, 5, 2.5}, {}});
    b.accessPoints.push_back({"ap-2", "", {"02:00:00:00:02:00"}, "F1", Vec3{16, 5, 2.5}, {}});
    b.accessPoints.push_back({"ap-3", "", {"02:00:00:00:03:00"}, "", std::nullopt, {}});  // unknown: skipped
    return b;
}

TEST(SurveyModel, PredictionFollowsTheDocumentedFormula) {
    const Building b = twoFloors();
    const SurveyModel model;  // P0 -40 dBm, exponent 2.5, 15 dB per floor
    EXPECT_NEAR(predictSurveyRssi(b, model, "F0", {0, 0, 1}, "F0", {10, 0, 1}), -40.0 - 25.0, 1e-12);
    EXPECT_NEAR(predictSurveyRssi(b, model, "F0", {0, 0, 1}, "F0", {0.5, 0, 1}), -40.0, 1e-12) << "clamped at 1 m";
    // 2.5 m above F0 to 1.2 m above F1 (elevation 3): 1.7 m apart, one slab between.
    EXPECT_NEAR(predictSurveyRssi(b, model, "F0", {0, 0, 2.5}, "F1", {0, 0, 1.2}), -40.0 - 25.0 * std::log10(1.7) - 15.0,
                1e-12);
    EXPECT_THROW(predictSurveyRssi(b, model, "F9", {}, "F0", {}), std::invalid_argument);
    EXPECT_EQ(surveyFrequency(0, 0), 2412);
    EXPECT_EQ(surveyFrequency(4, 0), 2437);
    EXPECT_EQ(surveyFrequency(4, 1), 5180);
    EXPECT_EQ(surveyFrequency(3, 3), 5240);
}

TEST(SurveyModel, WalkableExcludesOpeningsShaftsClosetsAndWalls) {
    const Building b = twoFloors();
    const Floor& f0 = b.floors[0];
    const Floor& f1 = b.floors[1];
    EXPECT_TRUE(isSurveyWalkable(b, f0, {4, 4}));
    EXPECT_FALSE(isSurveyWalkable(b, f1, {4, 4}));    // the opening
    EXPECT_FALSE(isSurveyWalkable(b, f0, {16, 2}));   // the elevator shaft
    EXPECT_FALSE(isSurveyWalkable(b, f0, {17, 7}));   // the non-walkable room
    EXPECT_FALSE(isSurveyWalkable(b, f0, {10.25, 5}));  // within 0.3 m of the wall
    EXPECT_TRUE(isSurveyWalkable(b, f0, {10.35, 5}));
    EXPECT_FALSE(isSurveyWalkable(b, f0, {25, 5}));   // outside
}

TEST(Survey, IsDeterministicForASeed) {
    Building a = twoFloors();
    Building b = twoFloors();
    Building c = twoFloors();
    SurveyOptions options;
    options.seed = 7;
    synthesizeReferences(a, options);
    synthesizeReferences(b, options);
    options.seed = 8;
    synthesizeReferences(c, options);
    EXPECT_EQ(a.references, b.references);
    EXPECT_NE(a.references, c.references);
}

TEST(Survey, AddsReferencesAtWalkablePlacesWithSpacedScans) {
    Building b = twoFloors();
    SurveyOptions options;
    options.count = 60;
    options.scansPerReference = 4;
    options.phoneHeight = 1.3;
    synthesizeReferences(b, options);
    ASSERT_EQ(b.references.size(), 60u);
    std::map<std::string, int> perFloor;
    std::set<std::string> bssids;
    for (std::size_t i = 0; i < b.references.size(); ++i) {
        const ReferenceMeasurement& ref = b.references[i];
        EXPECT_EQ(ref.id, "ref-" + std::to_string(i + 1));
        const Floor* floor = findFloor(b, ref.floor);
        ASSERT_NE(floor, nullptr);
        ++perFloor[ref.floor];
        EXPECT_TRUE(isSurveyWalkable(b, *floor, xy(ref.position))) << ref.id;
        EXPECT_DOUBLE_EQ(ref.position.z, 1.3);
        ASSERT_EQ(ref.scans.size(), 4u);
        EXPECT_EQ(ref.timeMs, std::optional<std::int64_t>(60000 * static_cast<std::int64_t>(i + 1)));
        for (std::size_t s = 0; s < ref.scans.size(); ++s) {
            EXPECT_EQ(ref.scans[s].timeMs, *ref.timeMs + 2000 * static_cast<std::int64_t>(s));
            for (const WifiReading& reading : ref.scans[s].readings) {
                bssids.insert(reading.bssid);
                EXPECT_GE(reading.rssi, options.model.sensitivity);
                EXPECT_EQ(reading.rssi, std::round(reading.rssi)) << "whole dBm";
            }
        }
    }
    EXPECT_GT(perFloor["F0"], 15);
    EXPECT_GT(perFloor["F1"], 15);
    EXPECT_EQ(bssids, (std::set<std::string>{"02:00:00:00:01:00", "02:00:00:00:01:01", "02:00:00:00:02:00"}));

    // A second survey continues the numbering.
    options.count = 2;
    synthesizeReferences(b, options);
    EXPECT_EQ(b.references.back().id, "ref-62");
}

TEST(Survey, ReadingsFollowTheModel) {
    Building b = twoFloors();
    SurveyOptions options;
    options.count = 1500;
    options.seed = 11;
    options.model.sensitivity = -200.0;  // nothing censored, so the residuals are the bare noise
    options.model.noiseSigma = 3.0;
    synthesizeReferences(b, options);
    double sum = 0.0;
    double sumSquares = 0.0;
    int n = 0;
    for (const ReferenceMeasurement& ref : b.references) {
        for (const WifiScan& scan : ref.scans) {
            ASSERT_EQ(scan.readings.size(), 3u);
            for (const WifiReading& reading : scan.readings) {
                const AccessPoint& ap = reading.bssid == "02:00:00:00:02:00" ? b.accessPoints[1] : b.accessPoints[0];
                const double residual =
                    reading.rssi - predictSurveyRssi(b, options.model, ap.floor, *ap.position, ref.floor, ref.position);
                sum += residual;
                sumSquares += residual * residual;
                ++n;
            }
        }
    }
    const double mean = sum / n;
    const double sigma = std::sqrt(sumSquares / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.1);
    // Rounding to whole dBm adds a variance of 1/12 dB².
    EXPECT_NEAR(sigma, std::sqrt(9.0 + 1.0 / 12.0), 0.1);
    std::cout << "[ info ] " << n << " readings: residual mean " << mean << " dB, std " << sigma << " dB\n";
}

TEST(Survey, WeakReadingsAreNotReported) {
    Building b = twoFloors();
    SurveyOptions options;
    options.count = 200;
    options.model.sensitivity = -70.0;
    synthesizeReferences(b, options);
    std::size_t readings = 0;
    for (const ReferenceMeasurement& ref : b.references) {
        for (const WifiScan& scan : ref.scans) {
            readings += scan.readings.size();
            for (const WifiReading& reading : scan.readings) EXPECT_GE(reading.rssi, -70.0);
        }
    }
    EXPECT_GT(readings, 0u);
    EXPECT_LT(readings, 200u * 3u * 3u);
}

TEST(Survey, RefusesBadOptionsAndBuildingsWithoutArea) {
    Building b = twoFloors();
    SurveyOptions options;
    options.count = -1;
    EXPECT_THROW(synthesizeReferences(b, options), std::invalid_argument);
    options.count = 3;
    options.scansPerReference = 0;
    EXPECT_THROW(synthesizeReferences(b, options), std::invalid_argument);
    options.scansPerReference = 1;
    options.model.noiseSigma = -1.0;
    EXPECT_THROW(synthesizeReferences(b, options), std::invalid_argument);
    EXPECT_TRUE(b.references.empty());

    Building empty;
    empty.id = "empty";
    empty.floors.push_back(Floor{});
    EXPECT_THROW(synthesizeReferences(empty, SurveyOptions{}), std::runtime_error);
    // A floor whose whole area is removed: no place to stand, reported instead of looping forever.
    Building holes = twoFloors();
    holes.floors.resize(1);
    holes.floors[0].polygons.push_back({"all", "", PolygonRole::Remove, false, {{-1, -1}, {21, -1}, {21, 11}, {-1, 11}}});
    EXPECT_THROW(synthesizeReferences(holes, SurveyOptions{}), std::runtime_error);
}

TEST(Survey, WalkScansUseTheGivenTransmitters) {
    Building b = twoFloors();
    ReferenceWalk walk;
    walk.id = "walk-1";
    walk.floor = "F0";
    walk.waypoints = {{1000, {1, 8}}, {9000, {9, 8}}, {12000, {9, 2}}};
    std::vector<AccessPoint> hidden = {{"ap-3", "", {"02:00:00:00:03:00"}, "F0", Vec3{5, 5, 2.5}, {}}};
    WalkSurveyOptions options;
    options.seed = 3;
    options.model.noiseSigma = 0.0;
    synthesizeWalkScans(b, walk, hidden, options);
    ASSERT_EQ(walk.scans.size(), 6u);  // 1000, 3000, ..., 11000
    for (const WifiScan& scan : walk.scans) {
        ASSERT_EQ(scan.readings.size(), 1u);
        const Vec2 at = *interpolateWalk(walk, scan.timeMs);
        const double expected = std::round(predictSurveyRssi(b, options.model, "F0", {5, 5, 2.5}, "F0", {at.x, at.y, 1.2}));
        EXPECT_EQ(scan.readings[0].rssi, expected);
        EXPECT_EQ(scan.readings[0].frequency, 2412);
    }
    EXPECT_EQ(walk.scans.back().timeMs, 11000);
    ReferenceWalk again = walk;
    synthesizeWalkScans(b, again, hidden, options);
    EXPECT_EQ(again, walk);
    walk.floor = "nowhere";
    EXPECT_THROW(synthesizeWalkScans(b, walk, hidden, options), std::invalid_argument);
}

}  // namespace
}  // namespace libfloor
