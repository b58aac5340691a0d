// SPDX-License-Identifier: GPL-3.0-or-later
// The C ABI (libfloor_rt/c_api/floor_localizer.h) as an app would call it: create from bundle
// bytes, push events, read the estimate and the particles; bad input gives status codes and a
// message, never a crash.
#include "sample_bundles.hpp"

#include <libfloor_rt/c_api/floor_localizer.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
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
