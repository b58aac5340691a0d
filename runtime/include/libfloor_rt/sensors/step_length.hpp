// SPDX-License-Identifier: Apache-2.0
#pragma once

// Step length: what one detected step moves the walker, with its uncertainty.
//  - Fixed: the thesis's µ = 70 cm, σ = 15 cm per step (final system, L12680).
//  - Stairs: the known tread depth (an input of the building), σ = 10 cm.
//  - Dynamic (thesis outlook item 1): a linear model in step frequency and acceleration
//    spread, the form of Shin et al. (2007),
//        L = base + kFrequency·(f − f0) + kSpread·(σ_a − σ0),
//    f the cadence (Hz, smoothed over recent steps), σ_a the standard deviation of the
//    accelerometer magnitude during the step (m/s²); clamped to [minM, maxM]. Faster and
//    more vigorous walking makes longer steps. docs/floor-localize.md says where the default
//    coefficients come from.

#include <libfloor_rt/sensors/step_detector.hpp>

namespace libfloor::rt {

enum class StepLengthModel { Fixed, Dynamic };

struct StepLengthConfig {
    StepLengthModel model = StepLengthModel::Fixed;
    double fixedM = 0.70;
    double fixedSigmaM = 0.15;
    double stairSigmaM = 0.10;
    // Dynamic model.
    double baseM = 0.70;
    double referenceFrequencyHz = 1.8;
    double kFrequency = 0.0;  // m per Hz
    double referenceSpread = 1.5;  // m/s²
    double kSpread = 0.0;     // m per m/s²
    double dynamicSigmaM = 0.12;
    double minM = 0.35;
    double maxM = 1.10;
    double cadenceSmoothing = 0.3;      // weight of the newest interval in the cadence average
    double maxCadenceIntervalS = 1.2;   // longer intervals are pauses, not cadence
};

struct StepLength {
    double meanM = 0.0;
    double sigmaM = 0.0;
};

// The dynamic model with its default coefficients (docs/floor-localize.md).
StepLengthConfig dynamicStepLengthDefaults() noexcept;

class StepLengthEstimator {
public:
    explicit StepLengthEstimator(StepLengthConfig config = {}) noexcept : m_config(config) {}

    // A step on level floor.
    StepLength onStep(const StepEvent& step) noexcept;
    // A step on stairs: the tread depth, whatever the model.
    StepLength onStairStep(const StepEvent& step, double treadDepthM) noexcept;

    double cadenceHz() const noexcept { return m_cadenceHz; }
    const StepLengthConfig& config() const noexcept { return m_config; }

private:
    void updateCadence(const StepEvent& step) noexcept;

    StepLengthConfig m_config;
    double m_cadenceHz = 1.8;
    bool m_hasCadence = false;
};

}  // namespace libfloor::rt
