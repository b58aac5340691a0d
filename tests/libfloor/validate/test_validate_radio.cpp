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

TEST(ValidateAccessPoints, MalformedBssidSuggestsTheNormalizedForm) {
    Building b = cleanBuilding();
    b.accessPoints[0].bssids[1] = "00-11-22-33-44-57";
    b.accessPoints[1].bssids[0] = "aa:bb:cc:dd:ee";
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "malformed-bssid", "ap-1", "/accessPoints/0/bssids/1"));
    ASSERT_TRUE(hasDiagnostic(diagnostics, "malformed-bssid", "ap-2", "/accessPoints/1/bssids/0"));
    const auto found = withCode(diagnostics, "malformed-bssid");
    EXPECT_NE(found[0].hint.find("'00:11:22:33:44:57'"), std::string::npos) << found[0].hint;
    EXPECT_NE(found[1].message.find("'aa:bb:cc:dd:ee'"), std::string::npos) << found[1].message;
}

TEST(ValidateAccessPoints, UpperCaseBssidIsAWarning) {
    Building b = cleanBuilding();
    b.accessPoints[1].bssids[0] = "AA:BB:CC:DD:EE:FF";
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "bssid-not-normalized", "ap-2", "/accessPoints/1/bssids/0"));
    EXPECT_NE(withCode(diagnostics, "bssid-not-normalized")[0].hint.find("'aa:bb:cc:dd:ee:ff'"), std::string::npos);
    EXPECT_FALSE(hasErrors(diagnostics)) << dump(diagnostics);
}

TEST(ValidateAccessPoints, MissingAndDuplicatedBssids) {
    Building b = cleanBuilding();
    b.accessPoints[1].bssids = {"00:11:22:33:44:55"};  // ap-1 has it already
    b.accessPoints.push_back(AccessPoint{.id = "ap-3"});
    const auto diagnostics = validateBuilding(b);
    ASSERT_TRUE(hasDiagnostic(diagnostics, "duplicate-bssid", "ap-2", "/accessPoints/1/bssids/0"));
    const Diagnostic duplicate = withCode(diagnostics, "duplicate-bssid")[0];
    EXPECT_NE(duplicate.message.find("'ap-1' at /accessPoints/0/bssids/0"), std::string::npos) << duplicate.message;
    EXPECT_TRUE(hasDiagnostic(diagnostics, "missing-bssid", "ap-3", "/accessPoints/2/bssids"));
}

TEST(ValidateAccessPoints, DuplicateIgnoresCase) {
    Building b = cleanBuilding();
    b.accessPoints[1].bssids = {"00:11:22:33:44:5A", "00:11:22:33:44:5a"};
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b), "duplicate-bssid", "ap-2", "/accessPoints/1/bssids/1"));
}

TEST(ValidateAccessPoints, FittedModels) {
    Building b = cleanBuilding();
    WifiModelParams model{.model = "ldcw", .position = Vec3{1, 1, 2}, .floor = "f5"};
    model.wallAttenuation = {{"concrete", 8.0}, {"cardboard", 1.0}};
    model.perFloorOffset = {{"f1", 2.0}, {"f/9", 1.0}};
    b.accessPoints[1].models.push_back(model);
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "ap-2", "/accessPoints/1/models/0/floor"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-wall-material", "ap-2",
                              "/accessPoints/1/models/0/wallAttenuation/cardboard"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "unknown-floor", "ap-2", "/accessPoints/1/models/0/perFloorOffset/f~19"));
}

TEST(ValidateBeacons, IdentityFormatsAndRanges) {
    Building b = cleanBuilding();
    b.beacons[0].minor.reset();  // uuid + major only, no mac
    b.beacons[1].mac = "c0:ff:ee:00:00";
    b.beacons.push_back(Beacon{.id = "beacon-3", .uuid = "f7826da6-4fa2-4e98-8024-bc5b71e0893", .major = 70000,
                               .minor = 1, .floor = "f0"});
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "beacon-without-identity", "beacon-1", "/beacons/0"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "malformed-mac", "beacon-2", "/beacons/1/mac"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "malformed-uuid", "beacon-3", "/beacons/2/uuid"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "beacon-id-out-of-range", "beacon-3", "/beacons/2/major"));
}

TEST(ValidateBeacons, DuplicateIdentities) {
    Building b = cleanBuilding();
    Beacon copy = b.beacons[0];
    copy.id = "beacon-3";
    copy.uuid = "F7826DA6-4FA2-4E98-8024-BC5B71E0893E";  // same uuid, other case
    b.beacons.push_back(copy);
    b.beacons.push_back(Beacon{.id = "beacon-4", .mac = "C0:FF:EE:00:00:01", .floor = "f0"});
    const auto diagnostics = validateBuilding(b);
    EXPECT_TRUE(hasDiagnostic(diagnostics, "duplicate-beacon-identity", "beacon-3", "/beacons/2"));
    EXPECT_TRUE(hasDiagnostic(diagnostics, "duplicate-beacon-identity", "beacon-4", "/beacons/3/mac"));
}

TEST(ValidateBeacons, TransmitPowerRange) {
    Building b = cleanBuilding();
    b.beacons[0].txPower = 4.0;
    EXPECT_TRUE(hasDiagnostic(validateBuilding(b), "rssi-out-of-range", "beacon-1", "/beacons/0/txPower"));
}

}  // namespace
}  // namespace libfloor
