// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/logs/ilc_sensor_events.hpp>
#include <libfloor_rt/logs/ipin_log_reader.hpp>
#include <libfloor_rt/logs/native_log.hpp>
#include <libfloor_rt/logs/sensor_log_file.hpp>

#include "synthetic_motion.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace libfloor::rt {
namespace {

const std::string kLogs = FLOOR_SOURCE_DIR "/tests/data/logs/";
const std::string kIlcFixture = FLOOR_SOURCE_DIR "/tests/data/ilc/site/F1/path_data_files/walk_damaged.txt";

template <typename T>
std::vector<T> all(const SensorEventLog& log) {
    std::vector<T> out;
    for (const SensorEvent& e : log.events) {
        if (const auto* p = std::get_if<T>(&e)) out.push_back(*p);
    }
    return out;
}

TEST(LogNative, ReadsTheFixtureAndCountsEveryDamagedLine) {
    const LogReadResult r = readNativeLogFile(kLogs + "native_damaged.log");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.stats.events, 12u);
    EXPECT_EQ(r.log.events.size(), 12u);
    EXPECT_EQ(r.stats.ignoredRecords, 1u);
    EXPECT_EQ(r.stats.ignoredByType.at("LIGHT"), 1u);
    EXPECT_EQ(r.stats.outOfOrder, 1u);
    EXPECT_EQ(r.stats.skippedLines, 12u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::TooFewFields), 3u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::TooManyFields), 1u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::BadTimestamp), 1u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::NotANumber), 1u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::NotFinite), 2u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::BadValue), 4u);
    EXPECT_EQ(r.stats.blankLines, 1u);

    const auto acc = all<AccelerometerEvent>(r.log);
    ASSERT_EQ(acc.size(), 2u);
    EXPECT_EQ(acc[0].time.sensorNs, 1000000000);
    EXPECT_DOUBLE_EQ(acc[0].value[1], 4.9);
    EXPECT_EQ(acc[1].time.tMs, 1065);  // the out-of-order line, sorted into place
    EXPECT_FALSE(acc[1].time.sensorNs);
    const auto wifi = all<WifiScanEvent>(r.log);
    ASSERT_EQ(wifi.size(), 2u);
    ASSERT_EQ(wifi[0].readings.size(), 2u);
    EXPECT_EQ(wifi[0].readings[1].bssid, "aa:bb:cc:00:00:02");
    EXPECT_EQ(wifi[0].readings[0].lastSeenMs, 1000);
    EXPECT_FALSE(wifi[0].readings[1].lastSeenMs);
    EXPECT_TRUE(wifi[1].readings.empty());
    const auto ble = all<BleBeaconEvent>(r.log);
    ASSERT_EQ(ble.size(), 2u);
    EXPECT_EQ(ble[0].minor, 7);
    EXPECT_EQ(ble[0].txPower, -59);
    EXPECT_TRUE(ble[1].uuid.empty());
    EXPECT_FALSE(ble[1].txPower);
    const auto gps = all<GpsFixEvent>(r.log);
    ASSERT_EQ(gps.size(), 1u);
    EXPECT_DOUBLE_EQ(*gps[0].altitudeM, 310.5);
    const auto truth = groundTruthOf(r.log);
    ASSERT_EQ(truth.size(), 2u);
    EXPECT_EQ(truth[0].floor, 1);
    EXPECT_EQ(truth[1].frame, GroundTruthFrame::Wgs84);
    EXPECT_DOUBLE_EQ(truth[1].y, 49.4521);
    EXPECT_FALSE(truth[1].floor);
}

TEST(LogNative, RefusesOtherFormatsAndNewerVersions) {
    EXPECT_EQ(readNativeLogFile(kLogs + "native_version2.log").status, LogReadStatus::VersionTooNew);
    EXPECT_EQ(readNativeLogFile(kLogs + "native_no_header.log").status, LogReadStatus::NotThisFormat);
    EXPECT_EQ(readNativeLogFile(kLogs + "does_not_exist.log").status, LogReadStatus::CannotOpen);
    EXPECT_EQ(parseNativeLog("\n\n").status, LogReadStatus::Empty);
}

TEST(LogNative, WriteReadRoundTripIsExact) {
    test::Noise noise(99);
    SensorEventLog log;
    for (std::int64_t t = 0; t < 2000; t += 7) {
        const std::array<double, 3> v{noise.normal() * 3.0, noise.normal() * 1e-7, 9.81 + noise.normal()};
        log.events.emplace_back(AccelerometerEvent{{t, t * 1000003}, v});
        log.events.emplace_back(GyroscopeEvent{{t, std::nullopt}, v});
        if (t % 70 == 0) log.events.emplace_back(BarometerEvent{{t, std::nullopt}, 1000.0 + noise.normal()});
        if (t % 700 == 0) {
            log.events.emplace_back(WifiScanEvent{{t, std::nullopt}, {{"aa:bb:cc:dd:ee:ff", -40, 2412, t - 5}, {"aa:bb:cc:dd:ee:fe", -90, 5745, std::nullopt}}});
            log.events.emplace_back(GroundTruthEvent{{t, std::nullopt}, GroundTruthFrame::LocalMetres, noise.normal(), noise.normal(), -1});
            log.events.emplace_back(GpsFixEvent{{t, std::nullopt}, 49.0 + noise.normal() * 1e-3, 11.0, std::nullopt, 12.5});
        }
    }
    const std::string text = toNativeLogText(log);
    const LogReadResult r = parseNativeLog(text);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.stats.skippedLines, 0u);
    ASSERT_EQ(r.log.events.size(), log.events.size());
    EXPECT_EQ(toNativeLogText(r.log), text);
    const auto a = all<AccelerometerEvent>(log);
    const auto b = all<AccelerometerEvent>(r.log);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].value, b[i].value);  // bit-exact doubles
        EXPECT_EQ(a[i].time.sensorNs, b[i].time.sensorNs);
    }
    std::ostringstream streamed;
    EXPECT_TRUE(writeNativeLog(streamed, log));
    EXPECT_EQ(streamed.str(), text);
}

TEST(LogIpin, ReadsTheFixtureAndCountsEveryDamagedLine) {
    const LogReadResult r = readIpinLogFile(kLogs + "ipin_damaged.txt");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.stats.commentLines, 3u);
    EXPECT_EQ(r.stats.events, 13u);  // the AHRS line is a rotation vector
    EXPECT_EQ(r.stats.ignoredRecords, 1u);
    EXPECT_EQ(r.stats.ignoredByType.count("AHRS"), 0u);
    std::size_t rotations = 0;
    for (const SensorEvent& e : r.log.events) {
        if (const auto* rot = std::get_if<RotationVectorEvent>(&e)) {
            ++rotations;
            EXPECT_LE(rot->value[0] * rot->value[0] + rot->value[1] * rot->value[1] + rot->value[2] * rot->value[2], 1.0);
        }
    }
    EXPECT_EQ(rotations, 1u);
    EXPECT_EQ(r.stats.outOfOrder, 2u);  // the second POSI block starts at 0 s, the late ACCE
    EXPECT_EQ(r.stats.skippedLines, 9u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::TooFewFields), 2u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::BadTimestamp), 1u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::NotFinite), 1u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::NotANumber), 2u);
    EXPECT_EQ(r.stats.skipped(LogSkipReason::BadValue), 3u);

    const auto acc = all<AccelerometerEvent>(r.log);
    ASSERT_EQ(acc.size(), 2u);
    EXPECT_EQ(acc[0].time.tMs, 8);
    EXPECT_EQ(acc[0].time.sensorNs, 12345678000000);
    EXPECT_EQ(acc[1].time.tMs, 25);
    const auto pres = all<BarometerEvent>(r.log);
    ASSERT_EQ(pres.size(), 1u);
    EXPECT_DOUBLE_EQ(pres[0].pressureHpa, 1001.25);
    const auto wifi = all<WifiScanEvent>(r.log);
    ASSERT_EQ(wifi.size(), 2u);
    ASSERT_EQ(wifi[0].readings.size(), 3u);
    EXPECT_EQ(wifi[0].time.tMs, 1500);
    EXPECT_EQ(wifi[0].readings[0].bssid, "00:0b:86:27:36:c1");
    EXPECT_EQ(wifi[0].readings[0].rssi, -61);
    EXPECT_EQ(wifi[0].readings[2].frequencyMhz, 5180);  // SSID "a;b;c"
    EXPECT_EQ(wifi[1].readings.size(), 1u);
    const auto ble = all<BleBeaconEvent>(r.log);
    ASSERT_EQ(ble.size(), 2u);
    EXPECT_EQ(ble[0].uuid, "9195b3ad-a9d0-4500-85ff-9fb0f65a5201");
    EXPECT_EQ(ble[0].major, 10);
    EXPECT_EQ(ble[0].txPower, -59);
    EXPECT_EQ(ble[1].mac, "e0:78:a3:3d:b5:d7");
    const auto gnss = all<GpsFixEvent>(r.log);
    ASSERT_EQ(gnss.size(), 1u);
    EXPECT_DOUBLE_EQ(gnss[0].accuracyM, 5.0);
    const auto truth = groundTruthOf(r.log);
    ASSERT_EQ(truth.size(), 2u);
    EXPECT_EQ(truth[0].frame, GroundTruthFrame::Wgs84);
    EXPECT_DOUBLE_EQ(truth[0].y, 40.5134);
    EXPECT_DOUBLE_EQ(truth[0].x, -3.3486);
    EXPECT_EQ(truth[1].floor, 1);
}

TEST(LogIlc, WaypointsBecomeGroundTruthWithTheHeaderFloor) {
    const IlcWalkReadResult walk = readIlcWalkFile(kIlcFixture);
    ASSERT_TRUE(walk.ok()) << walk.error;
    const SensorEventLog log = toSensorEvents(walk.walk);
    EXPECT_EQ(all<AccelerometerEvent>(log).size(), walk.walk.accelerometer.size());
    EXPECT_EQ(all<GyroscopeEvent>(log).size(), walk.walk.gyroscope.size());
    EXPECT_EQ(all<MagnetometerEvent>(log).size(), walk.walk.magneticField.size());
    EXPECT_EQ(all<WifiScanEvent>(log).size(), walk.walk.wifiScans.size());
    EXPECT_EQ(all<BleBeaconEvent>(log).size(), walk.walk.beacons.size());
    const auto truth = groundTruthOf(log);
    ASSERT_EQ(truth.size(), walk.walk.waypoints.size());
    EXPECT_EQ(truth[0].floor, 0);  // "F1" is the ground floor
    EXPECT_DOUBLE_EQ(truth[1].x, 50.0);
    for (std::size_t i = 1; i < log.events.size(); ++i) EXPECT_LE(timeOf(log.events[i - 1]).tMs, timeOf(log.events[i]).tMs);

    const LogReadResult viaFile = readSensorLogFile(kIlcFixture);
    ASSERT_TRUE(viaFile.ok());
    EXPECT_EQ(viaFile.log.events.size(), log.events.size());
    EXPECT_EQ(viaFile.stats.skippedLines, walk.stats.skippedLines);
}

TEST(LogFormats, DetectionAndFloorNames) {
    EXPECT_EQ(detectLogFormat("\nfloor-sensor-log 1\n"), LogFormat::Native);
    EXPECT_EQ(detectLogFormat("#\tstartTime:1\n"), LogFormat::Ilc);
    EXPECT_EQ(detectLogFormat("1574559495401\tTYPE_ACCELEROMETER\t1\t2\t3\t3\n"), LogFormat::Ilc);
    EXPECT_EQ(detectLogFormat("% header\n"), LogFormat::Ipin);
    EXPECT_EQ(detectLogFormat("ACCE;0.1;0.1;1;2;3;3\n"), LogFormat::Ipin);
    EXPECT_FALSE(detectLogFormat("hello\n"));
    EXPECT_EQ(readSensorLogFile(kLogs + "ipin_damaged.txt").stats.events, 13u);
    EXPECT_EQ(floorFromName("F1"), 0);
    EXPECT_EQ(floorFromName("F4"), 3);
    EXPECT_EQ(floorFromName("B1"), -1);
    EXPECT_EQ(floorFromName("2F"), 1);
    EXPECT_EQ(floorFromName("GF"), 0);
    EXPECT_FALSE(floorFromName("Roof"));
    EXPECT_FALSE(floorFromName("F"));
}

}  // namespace
}  // namespace libfloor::rt
