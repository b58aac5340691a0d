// SPDX-License-Identifier: Apache-2.0
// Wi-Fi scans, BLE beacons and GPS fixes made ready for the filter.
#include <libfloor_rt/sensors/ble_observation.hpp>
#include <libfloor_rt/sensors/gps_observation.hpp>
#include <libfloor_rt/sensors/wifi_observation.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace libfloor::rt {
namespace {

WifiScanEvent scanAt(std::int64_t tMs) {
    WifiScanEvent scan;
    scan.time.tMs = tMs;
    scan.readings = {
        {"00:0b:86:27:36:c1", -60, 2412, tMs - 100},
        {"00:0b:86:27:36:c2", -64, 2412, tMs - 100},   // same AP as c1 (virtual AP)
        {"00:0B:86:27:36:C3", -71, 2412, tMs - 120},   // same AP, upper case
        {"11:22:33:44:55:66", -80, 5180, tMs - 5000},  // cached from long ago
        {"66:55:44:33:22:11", -75, 2437, std::nullopt},
        {"de:ad:be:ef:00:00", -50, 2412, tMs},         // not in the table
    };
    return scan;
}

const std::array<BssidToAp, 6> kTable{{{"00:0b:86:27:36:c1", 4},
                                       {"00:0b:86:27:36:c2", 4},
                                       {"00:0b:86:27:36:c3", 4},
                                       {"11:22:33:44:55:66", 1},
                                       {"66:55:44:33:22:11", 2},
                                       {"not a mac", 9}}};

TEST(SensorWifi, MergesVirtualApsAndDropsCachedAndUnknownReadings) {
    const BssidApTable table(kTable);
    EXPECT_EQ(table.size(), 5u);
    EXPECT_EQ(table.invalidEntries(), 1u);
    WifiObservation obs;
    makeWifiObservation(scanAt(10000), table, {}, obs);
    ASSERT_EQ(obs.readings.size(), 2u);
    EXPECT_EQ(obs.readings[0].apIndex, 2u);
    EXPECT_DOUBLE_EQ(obs.readings[0].rssi, -75.0);
    EXPECT_EQ(obs.readings[1].apIndex, 4u);
    EXPECT_DOUBLE_EQ(obs.readings[1].rssi, (-60.0 - 64.0 - 71.0) / 3.0);
    EXPECT_EQ(obs.readings[1].bssids, 3u);
    EXPECT_EQ(obs.staleReadings, 1u);
    EXPECT_EQ(obs.unknownBssids, 1u);

    WifiObservationConfig median;
    median.merge = VapMerge::Median;
    makeWifiObservation(scanAt(10000), table, median, obs);
    EXPECT_DOUBLE_EQ(obs.readings[1].rssi, -64.0);
}

TEST(SensorWifi, AScanIsUsedOnceAndOnlyWhileFresh) {
    const BssidApTable table(kTable);
    FreshWifiObservation fresh;
    EXPECT_EQ(fresh.take(0), nullptr);
    fresh.onScan(scanAt(10000), table);
    EXPECT_EQ(fresh.take(13001), nullptr);  // 3.001 s old: stale
    fresh.onScan(scanAt(20000), table);
    fresh.onScan(scanAt(15000), table);      // arrives late, older: ignored
    const WifiObservation* obs = fresh.take(21000);
    ASSERT_NE(obs, nullptr);
    EXPECT_EQ(obs->tMs, 20000);
    EXPECT_EQ(fresh.take(21100), nullptr);   // already used
}

TEST(SensorBle, NewestReadingPerBeaconWithinTheAgeLimit) {
    RecentBeacons beacons(2000);
    BleBeaconEvent a;
    a.time.tMs = 1000;
    a.uuid = "9195b3ad-a9d0-4500-85ff-9fb0f65a5201";
    a.major = 10;
    a.minor = 7;
    a.rssi = -77;
    a.txPower = -59;
    BleBeaconEvent b;
    b.time.tMs = 1500;
    b.mac = "e0:78:a3:3d:b5:d7";
    b.rssi = -80;
    EXPECT_TRUE(beacons.onReading(a));
    EXPECT_TRUE(beacons.onReading(b));
    a.time.tMs = 2500;
    a.rssi = -70;
    EXPECT_TRUE(beacons.onReading(a));
    BleBeaconEvent anonymous;
    anonymous.rssi = -60;
    EXPECT_FALSE(beacons.onReading(anonymous));
    std::vector<BeaconReading> out;
    beacons.collect(3000, out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].key, "9195b3ad-a9d0-4500-85ff-9fb0f65a5201:10:7");
    EXPECT_EQ(out[0].rssi, -70);
    EXPECT_EQ(out[1].key, "e0:78:a3:3d:b5:d7");
    beacons.collect(4000, out);  // the MAC-only beacon is 2.5 s old now
    ASSERT_EQ(out.size(), 1u);
}

TEST(SensorGps, AccuracyGateFreshnessAndPlanMapping) {
    FreshGpsFix gps;
    GpsFixEvent fix;
    fix.time.tMs = 1000;
    fix.latitudeDeg = 49.0;
    fix.longitudeDeg = 11.0;
    fix.accuracyM = 80.0;
    EXPECT_FALSE(gps.onFix(fix));  // indoors-wild
    fix.accuracyM = 4.0;
    EXPECT_TRUE(gps.onFix(fix));
    EXPECT_FALSE(gps.take(3500));  // stale
    fix.time.tMs = 4000;
    EXPECT_TRUE(gps.onFix(fix));
    EXPECT_TRUE(gps.take(4500));
    EXPECT_FALSE(gps.take(4600));  // once
    fix.latitudeDeg = std::nan("");
    EXPECT_FALSE(gps.onFix(fix));

    GeoReference ref{49.0, 11.0, 300.0, 10.0, 20.0, 0.0, 0.0};
    PlanPosition p = toPlan(ref, 49.0 + 1e-4, 11.0 + 1e-4, 303.0);
    EXPECT_NEAR(p.x, 10.0 + 1e-4 * std::cos(49.0 * 3.14159265358979 / 180.0) * 111132.95, 1e-6);
    EXPECT_NEAR(p.y, 20.0 + 11.113295, 1e-6);
    EXPECT_NEAR(p.z, 3.0, 1e-9);
    ref.rotationRad = 3.14159265358979 / 2.0;  // plan rotated: north becomes −x
    p = toPlan(ref, 49.0 + 1e-4, 11.0, 300.0);
    EXPECT_NEAR(p.x, 10.0 - 11.113295, 1e-6);
    EXPECT_NEAR(p.y, 20.0, 1e-6);
}

}  // namespace
}  // namespace libfloor::rt
