// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/step_detector.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

StepDetector::StepDetector(StepDetectorConfig config) noexcept
    : m_config(config),
      m_resampler(ResamplerConfig{config.sampleRateHz, config.maxGapS}),
      m_highPass(designHighPass(config.sampleRateHz, config.highPassHz)),
      m_lowPass1(designLowPass(config.sampleRateHz, config.lowPassHz)),
      m_lowPass2(designLowPass(config.sampleRateHz, config.lowPassHz)) {}

void StepDetector::restartFilters(double magnitude) noexcept {
    // Settled at the gravity magnitude: the high-pass then outputs 0 and the low-passes follow.
    m_highPass.settleTo(m_config.gravity);
    m_lowPass1.settleTo(0.0);
    m_lowPass2.settleTo(0.0);
    m_high = false;
    m_peak = 0.0;
    m_lastStepT.reset();
    m_n = 0;
    m_sum = m_sumSq = 0.0;
    m_min = m_max = magnitude;
}

std::optional<StepEvent> StepDetector::processSample(double tS, double magnitude) noexcept {
    if (!std::isfinite(tS) || !std::isfinite(magnitude)) return std::nullopt;
    const double period = 1.0 / m_config.sampleRateHz;
    if (!m_started || tS - m_lastT > m_config.maxGapS + period || tS < m_lastT) {
        restartFilters(magnitude);
        m_started = true;
    }
    m_lastT = tS;

    const double d = magnitude - m_config.gravity;
    ++m_n;
    m_sum += d;
    m_sumSq += d * d;
    m_min = std::min(m_min, magnitude);
    m_max = std::max(m_max, magnitude);

    const double a = m_lowPass2.process(m_lowPass1.process(m_highPass.process(magnitude)));
    m_lastFiltered = a;

    if (!m_high) {
        if (a > m_config.hysteresis) {
            m_high = true;
            m_peak = a;
        }
        return std::nullopt;
    }
    m_peak = std::max(m_peak, a);
    if (a >= -m_config.hysteresis) return std::nullopt;

    // The positive half-wave ended: one step, unless it follows the previous one too closely.
    m_high = false;
    if (m_lastStepT && tS - *m_lastStepT < m_config.minStepIntervalS) return std::nullopt;

    StepEvent step;
    step.tS = tS;
    step.peak = m_peak;
    step.strength = m_peak > 0.0 ? portable::exp(-m_config.lambda / m_peak) : 0.0;
    step.intervalS = m_lastStepT ? tS - *m_lastStepT : 0.0;
    const double n = static_cast<double>(m_n);
    const double mean = m_sum / n;
    step.magnitudeStdDev = std::sqrt(std::max(0.0, m_sumSq / n - mean * mean));
    step.magnitudeRange = m_max - m_min;

    m_lastStepT = tS;
    m_n = 0;
    m_sum = m_sumSq = 0.0;
    m_min = m_max = magnitude;
    ++m_steps;
    return step;
}

}  // namespace libfloor::rt
