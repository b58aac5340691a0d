// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/fixed_rate_resampler.hpp>

#include "synthetic_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace libfloor::rt {
namespace {

TEST(SensorResampler, InterpolatesAnIrregularStreamOntoTheGrid) {
    FixedRateResampler<double> r(ResamplerConfig{100.0, 0.25});
    test::Noise noise(7);
    std::vector<std::pair<double, double>> out;
    double t = 1.0;
    for (int i = 0; i < 500; ++i) {
        r.push(t, 3.0 * t + 1.0, [&](double ts, double v) { out.emplace_back(ts, v); });
        t += noise.uniform(0.002, 0.03);  // aperiodic 33-500 Hz
    }
    ASSERT_GT(out.size(), 100u);
    for (std::size_t i = 0; i < out.size(); ++i) {
        EXPECT_NEAR(out[i].first, 1.0 + 0.01 * static_cast<double>(i), 1e-9);
        EXPECT_NEAR(out[i].second, 3.0 * out[i].first + 1.0, 1e-9);  // linear in, linear out
    }
    EXPECT_EQ(r.counts().gapResets, 0u);
}

TEST(SensorResampler, RestartsAfterAGapAndDropsBadSamples) {
    FixedRateResampler<Vector3> r(ResamplerConfig{100.0, 0.25});
    std::vector<double> times;
    const auto emit = [&](double ts, const Vector3&) { times.push_back(ts); };
    r.push(0.0, {0, 0, 1}, emit);
    r.push(0.1, {0, 0, 1}, emit);
    EXPECT_FALSE(r.push(0.05, {0, 0, 1}, emit));  // backwards
    EXPECT_FALSE(r.push(0.1, {0, 0, 1}, emit));   // repeated time
    EXPECT_FALSE(r.push(0.2, {std::numeric_limits<double>::quiet_NaN(), 0, 1}, emit));
    const std::size_t before = times.size();
    EXPECT_EQ(before, 11u);  // 0.00 ... 0.10
    r.push(1.0, {0, 0, 2}, emit);  // 0.9 s gap: nothing invented in between
    ASSERT_EQ(times.size(), before + 1);
    EXPECT_DOUBLE_EQ(times.back(), 1.0);
    EXPECT_EQ(r.counts().gapResets, 1u);
    EXPECT_EQ(r.counts().droppedBackwards, 2u);
    EXPECT_EQ(r.counts().droppedNotFinite, 1u);
}

}  // namespace
}  // namespace libfloor::rt
