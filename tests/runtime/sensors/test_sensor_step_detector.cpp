// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/step_detector.hpp>
#include <libfloor_rt/sensors/step_length.hpp>

#include "synthetic_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace libfloor::rt {
namespace {

struct SyntheticWalk {
    int steps = 0;
    int detected = 0;
    int weak = 0;
};

// Standing 2 s, `steps` steps at cadences in [fMin, fMax] with ±8 % per-step jitter, standing
// 2 s. Each step: a heel-strike bump (fundamental plus a second harmonic) of random amplitude on
// the gravity magnitude, sensor noise, phone tilted 40° forward, sampled aperiodically at
// ≈200 Hz.
SyntheticWalk runWalk(std::uint64_t seed, int steps, double fMin, double fMax) {
    test::Noise noise(seed);
    StepDetector detector;
    SyntheticWalk walk;
    walk.steps = steps;
    const double tilt = 40.0 * std::numbers::pi / 180.0;
    double t = 0.0;
    const auto sample = [&](double magnitude) {
        const Vector3 a{0.05 * noise.normal(), magnitude * std::sin(tilt), magnitude * std::cos(tilt)};
        detector.pushAccelerometer(t, a, [&](const StepEvent& s) {
            if (s.strength >= 0.5) ++walk.detected; else ++walk.weak;
        });
        t += noise.uniform(0.002, 0.008);
    };
    while (t < 2.0) sample(9.81 + 0.05 * noise.normal());
    const double cadence = noise.uniform(fMin, fMax);
    for (int i = 0; i < steps; ++i) {
        const double duration = (1.0 / cadence) * noise.uniform(0.92, 1.08);
        const double amplitude = noise.uniform(1.5, 3.0);
        const double second = noise.uniform(0.2, 0.4);
        const double start = t;
        while (t < start + duration) {
            const double phase = (t - start) / duration;
            const double bump = std::sin(2.0 * std::numbers::pi * phase) + second * std::sin(4.0 * std::numbers::pi * phase + 0.6);
            sample(9.81 + amplitude * bump + 0.3 * noise.normal());
        }
    }
    const double end = t + 2.0;
    while (t < end) sample(9.81 + 0.05 * noise.normal());
    return walk;
}

TEST(SensorStepDetector, CountsSyntheticWalksWithinTwoPercent) {
    int total = 0;
    int detected = 0;
    const double cadences[][2] = {{1.6, 1.7}, {1.75, 1.85}, {1.9, 2.0}};
    std::uint64_t seed = 11;
    for (const auto& c : cadences) {
        for (int rep = 0; rep < 3; ++rep) {
            const SyntheticWalk w = runWalk(seed++, 100, c[0], c[1]);
            EXPECT_NEAR(w.detected, w.steps, 0.02 * w.steps) << "cadence " << c[0] << "-" << c[1] << " seed " << seed - 1;
            total += w.steps;
            detected += w.detected;
        }
    }
    EXPECT_NEAR(detected, total, 0.02 * total);
}

TEST(SensorStepDetector, StandingStillGivesNoSteps) {
    test::Noise noise(3);
    StepDetector detector;
    int steps = 0;
    for (int i = 0; i < 6000; ++i) {
        const double m = 9.81 + 0.05 * noise.normal();
        detector.pushAccelerometer(i * 0.005, {0.0, 0.0, m}, [&](const StepEvent& s) { steps += s.strength >= 0.5; });
    }
    EXPECT_EQ(steps, 0);
}

TEST(SensorStepDetector, StrengthFollowsTheThesisFormula) {
    StepDetector detector;
    std::optional<StepEvent> step;
    for (int n = 0; n < 400 && !step; ++n) {
        const double m = 9.81 + 2.0 * std::sin(2.0 * std::numbers::pi * 1.8 * n / 100.0);
        step = detector.processSample(n / 100.0, m);
    }
    ASSERT_TRUE(step);
    EXPECT_NEAR(step->strength, std::exp(-0.15 / step->peak), 1e-12);
    EXPECT_GT(step->strength, 0.75);  // a 2 m/s² step, attenuated by the HLL filters to ≈0.7 m/s²
}

TEST(SensorStepLength, FixedStairAndDynamicModels) {
    StepEvent step;
    step.intervalS = 1.0 / 1.8;
    step.magnitudeStdDev = 1.5;
    StepLengthEstimator fixed;
    const StepLength f = fixed.onStep(step);
    EXPECT_DOUBLE_EQ(f.meanM, 0.70);
    EXPECT_DOUBLE_EQ(f.sigmaM, 0.15);
    const StepLength stair = fixed.onStairStep(step, 0.30);
    EXPECT_DOUBLE_EQ(stair.meanM, 0.30);
    EXPECT_DOUBLE_EQ(stair.sigmaM, 0.10);

    StepLengthConfig c;
    c.model = StepLengthModel::Dynamic;
    c.baseM = 0.70;
    c.kFrequency = 0.3;
    c.kSpread = 0.05;
    StepLengthEstimator dynamic(c);
    EXPECT_NEAR(dynamic.onStep(step).meanM, 0.70, 1e-12);  // at the reference cadence and spread
    step.intervalS = 0.5;                                   // 2 Hz; the smoothed cadence moves by 0.3 of the change
    step.magnitudeStdDev = 2.5;
    const double cadence = 1.8 + 0.3 * (2.0 - 1.8);
    EXPECT_NEAR(dynamic.onStep(step).meanM, 0.70 + 0.3 * (cadence - 1.8) + 0.05 * 1.0, 1e-12);
    step.magnitudeStdDev = 100.0;  // shaking: clamped
    EXPECT_DOUBLE_EQ(dynamic.onStep(step).meanM, c.maxM);
}

}  // namespace
}  // namespace libfloor::rt
