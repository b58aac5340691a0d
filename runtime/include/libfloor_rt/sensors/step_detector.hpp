// SPDX-License-Identifier: Apache-2.0
#pragma once

// Step detection, the thesis's best variant (SD3b, section 2.4.1 and table 6.5): the
// accelerometer magnitude, resampled to 100 Hz, through a high-pass (1 Hz) and two low-pass
// (3 Hz) biquads ("HLL-pass", table A.1), then zero crossings: each positive half-wave followed
// by a negative one is one step. A Schmitt-trigger band of ±hysteresis around zero keeps sensor
// noise from making crossings while standing. Every step carries the probabilistic strength
// p = exp(-λ/A) of (2.30), A the peak of its positive half-wave, λ = 0.15.
//
// The magnitude makes the detector independent of how the phone is held in front of the body.

#include <libfloor_rt/sensors/biquad.hpp>
#include <libfloor_rt/sensors/fixed_rate_resampler.hpp>
#include <libfloor_rt/sensors/vector3.hpp>

#include <cstddef>
#include <optional>

namespace libfloor::rt {

struct StepDetectorConfig {
    double sampleRateHz = 100.0;
    double maxGapS = 0.25;         // longer accelerometer gaps restart the filters
    double highPassHz = 1.0;
    double lowPassHz = 3.0;
    double hysteresis = 0.1;       // m/s², half-width of the band around zero
    double minStepIntervalS = 0.25;  // a half-wave sooner than this after a step joins that step (4 Hz cadence)
    double lambda = 0.15;          // step strength p = exp(-lambda / peak), (2.30)
    double gravity = 9.80665;      // the filters start settled at this magnitude
};

struct StepEvent {
    double tS = 0.0;          // when the positive half-wave ended (filtered signal crossed -hysteresis)
    double strength = 0.0;    // p in [0, 1]
    double peak = 0.0;        // m/s², filtered magnitude's maximum in the half-wave
    double intervalS = 0.0;   // since the previous step; 0 for the first step after a reset
    double magnitudeStdDev = 0.0;  // σ of the raw magnitude since the previous step (m/s²)
    double magnitudeRange = 0.0;   // max − min of the raw magnitude since the previous step
};

class StepDetector {
public:
    explicit StepDetector(StepDetectorConfig config = {}) noexcept;

    // Feeds one accelerometer sample (device frame, m/s²); calls onStep(const StepEvent&) for
    // every step it completes.
    template <typename OnStep>
    void pushAccelerometer(double tS, const Vector3& a, OnStep&& onStep) {
        m_resampler.push(tS, a, [&](double t, const Vector3& v) {
            if (const std::optional<StepEvent> step = processSample(t, norm(v))) onStep(*step);
        });
    }

    // One resampled magnitude sample (for callers that resample themselves).
    std::optional<StepEvent> processSample(double tS, double magnitude) noexcept;

    double lastFiltered() const noexcept { return m_lastFiltered; }
    std::size_t stepCount() const noexcept { return m_steps; }
    const ResamplerCounts& resamplerCounts() const noexcept { return m_resampler.counts(); }
    const StepDetectorConfig& config() const noexcept { return m_config; }

private:
    void restartFilters(double magnitude) noexcept;

    StepDetectorConfig m_config;
    FixedRateResampler<Vector3> m_resampler;
    Biquad m_highPass;
    Biquad m_lowPass1;
    Biquad m_lowPass2;
    bool m_started = false;
    double m_lastT = 0.0;
    double m_lastFiltered = 0.0;
    bool m_high = false;        // inside a positive half-wave
    double m_peak = 0.0;
    std::optional<double> m_lastStepT;
    // Raw-magnitude statistics since the previous step (shifted by gravity for precision).
    std::size_t m_n = 0;
    double m_sum = 0.0;
    double m_sumSq = 0.0;
    double m_min = 0.0;
    double m_max = 0.0;
    std::size_t m_steps = 0;
};

}  // namespace libfloor::rt
