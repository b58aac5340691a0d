// SPDX-License-Identifier: GPL-3.0-or-later
#include "clean_building.hpp"

#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

using test_support::cleanBuilding;
using test_support::dump;
using test_support::hasDiagnostic;
using test_support::withCode;

TEST(ValidateReferences, RssiRangeAndReadingBssids) {
    Building b = cleanBuilding();
    b.references[0].scans[0].readings.push_back({"00:11:22:33:44:56", 12.0, 2412});
    b.references[0].scans[0].readings.push_back({"garbage", -50.0, 2412});
    b.walks[0].scans[0].readings[0].rssi = -130.0;
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "rssi-out-of-range", "ref-1", "/references/0/scans/0/readings/1/rssi"));
    EXPECT_NE(withCode(diagnostics, "rssi-out-of-range")[0].message.find("12 dBm"), std::string::npos);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "malformed-bssid", "ref-1", "/references/0/scans/0/readings/2/bssid"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "rssi-out-of-range", "walk-1", "/walks/0/scans/0/readings/0/rssi"));
}

TEST(ValidateReferences, ReferenceWithoutScansIsAWarning) {
    Building b = cleanBuilding();
    b.references[0].scans.clear();
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "reference-without-scans", "ref-1", "/references/0/scans"));
    EXPECT_FALSE(hasErrors(diagnostics));
}

TEST(ValidateWalks, TooFewWaypoints) {
    Building b = cleanBuilding();
    b.walks[0].waypoints.pop_back();
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b), "walk-too-few-waypoints", "walk-1", "/walks/0/waypoints"));
}

TEST(ValidateWalks, WaypointsMustAscend) {
    Building b = cleanBuilding();
    b.walks[0].waypoints.push_back({10000, {11, 5}});  // same time as the one before
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "walk-waypoints-not-ascending", "walk-1", "/walks/0/waypoints/2/timeMs"));
    EXPECT_NE(withCode(diagnostics, "walk-waypoints-not-ascending")[0].message.find("10000 ms"), std::string::npos);
}

TEST(ValidateWalks, ScanOrderAndScansOutsideTheWaypoints) {
    Building b = cleanBuilding();
    b.walks[0].scans.push_back(WifiScan{.timeMs = 4000, .readings = {}});
    b.walks[0].scans.push_back(WifiScan{.timeMs = 12000, .readings = {}});
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "walk-scans-not-ascending", "walk-1", "/walks/0/scans/1/timeMs"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "scan-outside-walk", "walk-1", "/walks/0/scans/2/timeMs"));
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
}

TEST(ValidateGeoreference, OneCorrespondenceWithoutOrigin) {
    Building b = cleanBuilding();
    b.georeference.origin.reset();
    b.georeference.correspondences.push_back(GeoCorrespondence{.latitude = 49.0, .longitude = 12.0});
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "georeference-too-few-correspondences", "bldg",
                              "/georeference/correspondences"));
}

TEST(ValidateGeoreference, TwoCorrespondencesAreEnoughUnlessTheyCoincide) {
    Building b = cleanBuilding();
    b.georeference.origin.reset();
    b.georeference.correspondences.push_back(GeoCorrespondence{.latitude = 49.0, .longitude = 12.0, .local = {0, 0, 0}});
    b.georeference.correspondences.push_back(GeoCorrespondence{.latitude = 49.001, .longitude = 12.0, .local = {0, 100, 0}});
    EXPECT_TRUE(validateBuilding(b).empty()) << dump(validateBuilding(b));
    b.georeference.correspondences[1].local = {0, 0, 0};
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b), "georeference-degenerate", "bldg", "/georeference/correspondences/1"));
}

TEST(ValidateGeoreference, LatitudeAndLongitudeRanges) {
    Building b = cleanBuilding();
    b.georeference.origin->latitude = 120.0;
    b.georeference.origin->longitude = -190.0;
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "geo-coordinate-out-of-range", "bldg", "/georeference/origin/latitude"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "geo-coordinate-out-of-range", "bldg", "/georeference/origin/longitude"));
}

TEST(ValidateGeoreference, UnplacedBuildingIsOnlyInformation) {
    Building b = cleanBuilding();
    b.georeference = {};
    const auto diagnostics = validateBuilding(b);
    ASSERT_EQ(diagnostics.size(), 1u) << dump(diagnostics);
    EXPECT_EQ(diagnostics[0].code, "not-georeferenced");
    EXPECT_EQ(diagnostics[0].severity, Severity::Info);
}

}  // namespace
}  // namespace libfloor
