// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/rssi_offset.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

void RssiOffsetEstimator::reset() noexcept {
    m_offset = 0.0;
    m_variance = m_config.priorSigmaDb * m_config.priorSigmaDb;
    m_scans = 0;
}

double RssiOffsetEstimator::sigmaDb() const noexcept { return std::sqrt(m_variance); }

bool RssiOffsetEstimator::update(std::span<const double> meanResidual, std::span<const double> weights, std::size_t apCount,
                                 double perApSigmaDb) noexcept {
    if (apCount == 0 || meanResidual.size() != weights.size() || !(perApSigmaDb > 0.0)) return false;
    double weightSum = 0.0, mean = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] > 0.0) || !std::isfinite(meanResidual[i])) continue;
        weightSum += weights[i];
        mean += weights[i] * meanResidual[i];
    }
    if (!(weightSum > 0.0)) return false;
    mean /= weightSum;
    double spread = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] > 0.0) || !std::isfinite(meanResidual[i])) continue;
        const double d = meanResidual[i] - mean;
        spread += weights[i] * d * d;
    }
    spread /= weightSum;

    m_variance += m_config.driftSigmaDb * m_config.driftSigmaDb;
    const double noise = perApSigmaDb * perApSigmaDb / static_cast<double>(apCount) + spread +
                         m_config.mapBiasSigmaDb * m_config.mapBiasSigmaDb;
    const double gain = m_variance / (m_variance + noise);
    // The residual was taken with the current offset removed: it is the innovation itself.
    m_offset = std::clamp(m_offset + gain * mean, -m_config.maxOffsetDb, m_config.maxOffsetDb);
    m_variance *= 1.0 - gain;
    ++m_scans;
    return true;
}

}  // namespace libfloor::rt
