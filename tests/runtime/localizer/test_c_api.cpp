// SPDX-License-Identifier: GPL-3.0-or-later
// The C ABI (libfloor_rt/c_api/floor_localizer.h) as an app would call it: create from bundle
// bytes, push events, read the estimate and the particles, smooth the track; bad input gives
// status codes and a message, never a crash.
#include "sample_bundles.hpp"

#include <libfloor_rt/c_api/floor_localizer.h>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace libfloor::rt {
namespace {

TEST(CApi, LocalizesFromBundleBytes) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    floor_localizer_options options;
    floor_localizer_default_options(&options);
    EXPECT_EQ(options.particle_count, 5000u);
    options.particle_count = 500;
    options.seed = 3;
    floor_localizer* h = nullptr;
    ASSERT_EQ(floor_localizer_create(reinterpret_cast<const uint8_t*>(sample.bytes.data()), sample.bytes.size(), &options, &h),
              FLOOR_OK);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(floor_localizer_start_at(h, 15.0, 7.5, 0, 1, 0.0, 0.5), FLOOR_OK);
    EXPECT_EQ(floor_localizer_start_at(h, -99.0, -99.0, 0, 0, 0.0, 0.5), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(floor_localizer_last_error(h)).find("not on walkable ground"), std::string::npos);
    ASSERT_EQ(floor_localizer_start_at(h, 15.0, 7.5, 0, 1, 0.0, 0.5), FLOOR_OK);

    int updates = 0;
    for (int k = 0; k <= 250; ++k) {  // 2.5 s of a phone lying still, a scan in between
        const int64_t t = 10 * k;
        updates += floor_localizer_push_accelerometer(h, t, -1, 0.0, 0.0, 9.80665);
        EXPECT_GE(floor_localizer_push_gyroscope(h, t, -1, 0.0, 0.0, 0.0), 0);
        if (k == 120) {
            const char* bssids[] = {"0a:4f:b1:10:02:30", "not a mac", "0a:4f:b1:10:01:30"};
            const int32_t rssi[] = {-47, -50, -66};
            EXPECT_GE(floor_localizer_push_wifi_scan(h, t, bssids, rssi, 3), 0);
        }
    }
    EXPECT_EQ(updates, 2);
    floor_estimate e;
    ASSERT_EQ(floor_localizer_get_estimate(h, &e), FLOOR_OK);
    EXPECT_EQ(e.valid, 1);
    EXPECT_EQ(e.fixed, 1);  // a known start is a fix
    EXPECT_EQ(e.t_ms, 2000);
    EXPECT_EQ(e.floor, 0);
    EXPECT_LT(std::abs(e.x - 15.0) + std::abs(e.y - 7.5), 1.5);
    ASSERT_EQ(floor_localizer_particle_count(h), 500u);
    std::vector<floor_particle> particles(600);
    EXPECT_EQ(floor_localizer_get_particles(h, particles.data(), particles.size()), 500u);
    double total = 0.0;
    for (std::size_t i = 0; i < 500; ++i) total += particles[i].weight;
    EXPECT_NEAR(total, 1.0, 1e-9);

    // Destination field: the size must match the mesh.
    std::vector<float> field(sample.map.mesh.vertices.size(), 1.0f);
    EXPECT_EQ(floor_localizer_set_destination_field(h, field.data(), field.size() - 1), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(floor_localizer_set_destination_field(h, field.data(), field.size()), FLOOR_OK);
    EXPECT_EQ(floor_localizer_set_destination_field(h, nullptr, 0), FLOOR_OK);
    EXPECT_EQ(floor_localizer_set_destination(h, 30.0, 7.5, 0), FLOOR_OK);
    EXPECT_EQ(floor_localizer_set_destination(h, 500.0, 7.5, 0), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_FALSE(std::string(floor_localizer_last_error(h)).empty());
    EXPECT_EQ(floor_localizer_clear_destination(h), FLOOR_OK);
    EXPECT_LT(floor_localizer_push_wifi_scan(h, 3000, nullptr, nullptr, 2), 0);
    floor_localizer_destroy(h);
}

TEST(CApi, AnUnknownStartHasNoFixUntilItsFirstScan) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    floor_localizer_options options;
    floor_localizer_default_options(&options);
    options.particle_count = 500;
    floor_localizer* h = nullptr;
    ASSERT_EQ(floor_localizer_create(reinterpret_cast<const uint8_t*>(sample.bytes.data()), sample.bytes.size(), &options, &h),
              FLOOR_OK);
    floor_estimate e;
    int updates = 0;
    for (int k = 0; k <= 250; ++k) {  // 2.5 s lying still, a scan at 1.2 s
        const int64_t t = 10 * k;
        updates += floor_localizer_push_accelerometer(h, t, -1, 0.0, 0.0, 9.80665);
        floor_localizer_push_gyroscope(h, t, -1, 0.0, 0.0, 0.0);
        if (k == 100) {
            ASSERT_EQ(floor_localizer_get_estimate(h, &e), FLOOR_OK);
            EXPECT_EQ(e.valid, 1);
            EXPECT_EQ(e.fixed, 0) << "no scan yet: the estimate is a guess over the building";
        }
        if (k == 120) {
            const char* bssids[] = {"0a:4f:b1:10:02:30", "0a:4f:b1:10:01:30", "0a:4f:b1:10:03:30", "0a:4f:b1:10:04:30"};
            const int32_t rssi[] = {-47, -66, -70, -72};
            floor_localizer_push_wifi_scan(h, t, bssids, rssi, 4);
        }
    }
    EXPECT_EQ(updates, 2);
    ASSERT_EQ(floor_localizer_get_estimate(h, &e), FLOOR_OK);
    EXPECT_EQ(e.fixed, 1);
    floor_localizer_destroy(h);
}

int pushThroughCApi(floor_localizer* h, const SensorEvent& event) {
    return std::visit(
        [&](const auto& e) -> int {
            using E = std::decay_t<decltype(e)>;
            const int64_t ns = e.time.sensorNs.value_or(-1);
            if constexpr (std::is_same_v<E, AccelerometerEvent>) {
                return floor_localizer_push_accelerometer(h, e.time.tMs, ns, e.value[0], e.value[1], e.value[2]);
            } else if constexpr (std::is_same_v<E, GyroscopeEvent>) {
                return floor_localizer_push_gyroscope(h, e.time.tMs, ns, e.value[0], e.value[1], e.value[2]);
            } else if constexpr (std::is_same_v<E, MagnetometerEvent>) {
                return floor_localizer_push_magnetometer(h, e.time.tMs, ns, e.value[0], e.value[1], e.value[2]);
            } else if constexpr (std::is_same_v<E, BarometerEvent>) {
                return floor_localizer_push_pressure(h, e.time.tMs, ns, e.pressureHpa);
            } else if constexpr (std::is_same_v<E, WifiScanEvent>) {
                std::vector<const char*> bssids;
                std::vector<int32_t> rssi;
                for (const WifiReading& r : e.readings) {
                    bssids.push_back(r.bssid.c_str());
                    rssi.push_back(r.rssi);
                }
                return floor_localizer_push_wifi_scan(h, e.time.tMs, bssids.data(), rssi.data(), bssids.size());
            } else if constexpr (std::is_same_v<E, BleBeaconEvent>) {
                return floor_localizer_push_ble(h, e.time.tMs, e.uuid.c_str(), e.major, e.minor, e.mac.c_str(), e.rssi);
            } else if constexpr (std::is_same_v<E, GpsFixEvent>) {
                return floor_localizer_push_gps(h, e.time.tMs, e.latitudeDeg, e.longitudeDeg, e.accuracyM);
            } else {
                return 0;  // ground truth is not a sensor
            }
        },
        event);
}

// What the C calls above hand the localizer: no channel, last-seen time, advertised power or
// altitude (ground truth is not pushed at all).
SensorEvent asTheCApiPassesIt(SensorEvent event) {
    if (auto* scan = std::get_if<WifiScanEvent>(&event)) {
        for (WifiReading& r : scan->readings) r = WifiReading{r.bssid, r.rssi, 0, std::nullopt};
    } else if (auto* ble = std::get_if<BleBeaconEvent>(&event)) {
        ble->txPower.reset();
    } else if (auto* gps = std::get_if<GpsFixEvent>(&event)) {
        gps->altitudeM.reset();
    }
    return event;
}

TEST(CApi, SmoothsTheWholeTrackAsTheLocalizerDoes) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    SimulationOptions simulation;
    simulation.seed = 2;
    simulation.durationLimitS = 45.0;
    const BundleSimulation sim = simulateWalk(sample.bundle, simulation);
    ASSERT_TRUE(sim.ok) << sim.error;

    floor_localizer_options options;
    floor_localizer_default_options(&options);
    EXPECT_EQ(options.record_for_smoothing, 0);
    EXPECT_EQ(options.smoothing_particles, 1000u);
    options.particle_count = 1500;
    options.seed = 2;
    const auto* bytes = reinterpret_cast<const uint8_t*>(sample.bytes.data());
    floor_localizer* plain = nullptr;
    ASSERT_EQ(floor_localizer_create(bytes, sample.bytes.size(), &options, &plain), FLOOR_OK);
    size_t count = 7;
    EXPECT_EQ(floor_localizer_smooth_track(plain, nullptr, 0, &count), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(count, 0u);
    EXPECT_NE(std::string(floor_localizer_last_error(plain)).find("record_for_smoothing"), std::string::npos);
    floor_localizer_destroy(plain);

    options.record_for_smoothing = 1;
    options.smoothing_particles = 300;
    options.transition = 1;
    floor_localizer* grid = reinterpret_cast<floor_localizer*>(0x1);
    EXPECT_EQ(floor_localizer_create(bytes, sample.bytes.size(), &options, &grid), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(grid, nullptr);
    options.transition = 0;
    floor_localizer* h = nullptr;
    ASSERT_EQ(floor_localizer_create(bytes, sample.bytes.size(), &options, &h), FLOOR_OK);
    EXPECT_EQ(floor_localizer_smooth_track(h, nullptr, 0, &count), FLOOR_OK);  // nothing recorded yet
    EXPECT_EQ(count, 0u);
    size_t updates = 0;
    for (const SensorEvent& e : sim.walk.log.events) {
        const int r = pushThroughCApi(h, e);
        ASSERT_GE(r, 0) << floor_localizer_last_error(h);
        updates += static_cast<size_t>(r);
    }
    ASSERT_GT(updates, 20u);

    // The count first, then the track; the same figures as Localizer::smoothTrack on the same options.
    ASSERT_EQ(floor_localizer_smooth_track(h, nullptr, 0, &count), FLOOR_OK);
    EXPECT_EQ(count, updates);
    std::vector<floor_estimate> track(count + 3);
    size_t filled = 0;
    ASSERT_EQ(floor_localizer_smooth_track(h, track.data(), track.size(), &filled), FLOOR_OK);
    EXPECT_EQ(filled, count);
    std::vector<floor_estimate> head(5);
    ASSERT_EQ(floor_localizer_smooth_track(h, head.data(), head.size(), &filled), FLOOR_OK);
    EXPECT_EQ(filled, count);
    EXPECT_EQ(std::memcmp(head.data(), track.data(), 5 * sizeof(floor_estimate)), 0);

    LocalizerConfig config;
    config.particleCount = 1500;
    config.seed = 2;
    config.recordForSmoothing = true;
    config.smoothingParticles = 300;
    Localizer reference(sample.map, config);
    for (const SensorEvent& e : sim.walk.log.events)
        if (!std::holds_alternative<GroundTruthEvent>(e)) reference.push(asTheCApiPassesIt(e));
    const SmoothedTrack expected = reference.smoothTrack();
    ASSERT_EQ(expected.estimates.size(), count);
    for (size_t k = 0; k < count; ++k) {
        const PositionEstimate& e = expected.estimates[k].estimate;
        EXPECT_EQ(track[k].valid, 1);
        EXPECT_EQ(track[k].t_ms, e.tMs);
        EXPECT_EQ(track[k].x, e.x);
        EXPECT_EQ(track[k].y, e.y);
        EXPECT_EQ(track[k].floor, e.floor);
        EXPECT_EQ(track[k].floor_probability, e.floorProbability);
    }

    EXPECT_EQ(floor_localizer_smooth_track(h, nullptr, 2, &count), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(floor_localizer_smooth_track(h, track.data(), track.size(), nullptr), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(floor_localizer_smooth_track(nullptr, track.data(), track.size(), &count), FLOOR_ERROR_INVALID_ARGUMENT);
    floor_localizer_destroy(h);
}

// Found by fuzz_c_api (tests/data/regressions/fuzz/c_api/): an event at INT64_MIN after one at
// INT64_MAX overflowed the localizer's time difference.
TEST(CApi, EventTimesBeyondAnyClockAreRefused) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    floor_localizer_options options;
    floor_localizer_default_options(&options);
    options.particle_count = 100;
    floor_localizer* h = nullptr;
    ASSERT_EQ(floor_localizer_create(reinterpret_cast<const uint8_t*>(sample.bytes.data()), sample.bytes.size(), &options, &h),
              FLOOR_OK);
    EXPECT_EQ(floor_localizer_push_accelerometer(h, INT64_MAX, -1, 0, 0, 9.8), -FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(floor_localizer_last_error(h)).find("t_ms 9223372036854775807"), std::string::npos)
        << floor_localizer_last_error(h);
    EXPECT_EQ(floor_localizer_push_pressure(h, INT64_MIN, -1, 1000.0), -FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(floor_localizer_push_gps(h, kMaxEventTimeMs + 1, 48.26, 11.67, 5.0), -FLOOR_ERROR_INVALID_ARGUMENT);
    // At the bound, and back in range: accepted.
    EXPECT_GE(floor_localizer_push_accelerometer(h, kMaxEventTimeMs, -1, 0, 0, 9.8), 0);
    EXPECT_GE(floor_localizer_push_accelerometer(h, -kMaxEventTimeMs, -1, 0, 0, 9.8), 0);
    EXPECT_GE(floor_localizer_push_accelerometer(h, 1000, -1, 0, 0, 9.8), 0);
    floor_localizer_destroy(h);
}

TEST(CApi, BadInputGivesStatusCodes) {
    floor_localizer* h = reinterpret_cast<floor_localizer*>(0x1);
    const uint8_t junk[64] = {1, 2, 3};
    EXPECT_EQ(floor_localizer_create(junk, sizeof junk, nullptr, &h), FLOOR_ERROR_BAD_BUNDLE);
    EXPECT_EQ(h, nullptr);
    EXPECT_EQ(floor_localizer_create(nullptr, 10, nullptr, &h), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(floor_localizer_create(junk, sizeof junk, nullptr, nullptr), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_LT(floor_localizer_push_accelerometer(nullptr, 0, -1, 0, 0, 9.8), 0);
    floor_estimate e;
    EXPECT_EQ(floor_localizer_get_estimate(nullptr, &e), FLOOR_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(floor_localizer_particle_count(nullptr), 0u);
    EXPECT_STREQ(floor_localizer_last_error(nullptr), "");
    floor_localizer_destroy(nullptr);
}

}  // namespace
}  // namespace libfloor::rt
