// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/activity_detector.hpp>

#include "synthetic_motion.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

namespace libfloor::rt {
namespace {

struct Segment {
    Activity truth;
    double accelAmplitude;  // sine amplitude of the magnitude: σ = A/√2
    double pressureRateHpaS;
};

// 20 s per segment; accelerometer at ≈100 Hz, barometer at 25 Hz. Returns, per segment, the
// share of classifications equal to the truth (the first second of each segment excluded: the
// window still holds the previous activity).
std::array<double, 4> classifySegments(ActivityClassifier classifier, std::uint64_t seed) {
    ActivityConfig config;
    config.classifier = classifier;
    ActivityDetector detector(config);
    test::Noise noise(seed);
    const Segment segments[] = {{Activity::Standing, 0.0, 0.0},
                                {Activity::Walking, 2.26, 0.0},
                                {Activity::StairsUp, 1.82, -0.0302},
                                {Activity::StairsDown, 2.36, +0.0324}};
    std::array<double, 4> share{};
    double t = 0.0;
    double pressure = 1000.0;
    double nextBaro = 0.0;
    for (std::size_t s = 0; s < 4; ++s) {
        const double start = t;
        int right = 0;
        int total = 0;
        while (t < start + 20.0) {
            const double m = 9.81 + segments[s].accelAmplitude * std::sin(2.0 * std::numbers::pi * 1.8 * t) + 0.25 * noise.normal();
            detector.pushAccelerometer(t, {0.0, 0.0, m});
            if (t >= nextBaro) {
                pressure += segments[s].pressureRateHpaS * 0.04;
                nextBaro += 0.04;
                const auto e = detector.pushPressure(t, pressure + 0.001 * noise.normal());
                if (e && t > start + 1.0) {
                    ++total;
                    right += e->activity == segments[s].truth;
                }
            }
            t += noise.uniform(0.008, 0.012);
        }
        share[s] = total ? static_cast<double>(right) / total : 0.0;
    }
    return share;
}

TEST(SensorActivity, NaiveBayesRecognisesSyntheticSegments) {
    const std::array<double, 4> share = classifySegments(ActivityClassifier::NaiveBayes, 21);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_GE(share[i], 0.9) << toString(static_cast<Activity>(i));
}

TEST(SensorActivity, DecisionTreeRecognisesSyntheticSegments) {
    const std::array<double, 4> share = classifySegments(ActivityClassifier::DecisionTree, 22);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_GE(share[i], 0.9) << toString(static_cast<Activity>(i));
}

TEST(SensorActivity, TreeThresholdsAndAccelerometerOnlyMode) {
    ActivityConfig tree;
    tree.classifier = ActivityClassifier::DecisionTree;
    EXPECT_EQ(classifyActivity({0.5, -0.02}, tree).activity, Activity::Standing);  // elevator-like: still standing
    EXPECT_EQ(classifyActivity({0.7, 0.006}, tree).activity, Activity::Walking);
    EXPECT_EQ(classifyActivity({0.7, -0.007}, tree).activity, Activity::StairsUp);
    EXPECT_EQ(classifyActivity({0.7, 0.007}, tree).activity, Activity::StairsDown);
    const ActivityConfig bayes;
    EXPECT_EQ(classifyActivity({0.3, std::nullopt}, bayes).activity, Activity::Standing);
    EXPECT_EQ(classifyActivity({1.5, std::nullopt}, bayes).activity, Activity::Walking);
}

}  // namespace
}  // namespace libfloor::rt
