// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/step_length.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

StepLengthConfig dynamicStepLengthDefaults() noexcept {
    StepLengthConfig c;
    c.model = StepLengthModel::Dynamic;
    // Least squares on the 40 F1 walks of ILC site 1 (docs/floor-localize.md); the F2 walks
    // stayed out of the fit to check it.
    c.baseM = 0.530;
    c.referenceFrequencyHz = 1.8;
    c.kFrequency = -0.434;
    c.referenceSpread = 1.5;
    c.kSpread = 0.068;
    return c;
}

void StepLengthEstimator::updateCadence(const StepEvent& step) noexcept {
    if (!(step.intervalS > 0.0) || step.intervalS > m_config.maxCadenceIntervalS) return;
    const double f = 1.0 / step.intervalS;
    m_cadenceHz = m_hasCadence ? m_cadenceHz + m_config.cadenceSmoothing * (f - m_cadenceHz) : f;
    m_hasCadence = true;
}

StepLength StepLengthEstimator::onStep(const StepEvent& step) noexcept {
    updateCadence(step);
    if (m_config.model == StepLengthModel::Fixed) return {m_config.fixedM, m_config.fixedSigmaM};
    const double spread = std::isfinite(step.magnitudeStdDev) ? step.magnitudeStdDev : m_config.referenceSpread;
    const double length = m_config.baseM + m_config.kFrequency * (m_cadenceHz - m_config.referenceFrequencyHz) +
                          m_config.kSpread * (spread - m_config.referenceSpread);
    return {std::clamp(length, m_config.minM, m_config.maxM), m_config.dynamicSigmaM};
}

StepLength StepLengthEstimator::onStairStep(const StepEvent& step, double treadDepthM) noexcept {
    updateCadence(step);
    return {treadDepthM, m_config.stairSigmaM};
}

}  // namespace libfloor::rt
