// SPDX-License-Identifier: Apache-2.0
#pragma once

// The phone's RSSI offset, estimated online (beyond the thesis). Phones of different makes read
// the same signal several dB apart, and the radio map was fitted to other phones; an offset
// left in the readings pulls every position estimate towards (reads high) or away from (reads
// low) the access points. One scalar Kalman filter per localizer:
//   state     δ, the dB to subtract from every reading; prior N(0, priorSigmaDb²),
//             a random walk of driftSigmaDb per scan (a phone's reading drifts with its case
//             and how it is held);
//   measured  after each scan's weighting, the particles' weighted mean residual
//             (reading − δ − prediction) over the APs the map predicts at the particle at
//             least minPredictedDbm strongly: a phone reports only what it hears, so near its
//             sensitivity (about −90 dBm) the readings it does report are the lucky, strong
//             ones and would read as an offset that is not there;
//   noise     σ²/n for n APs of σ each (the likelihood's σ), plus the weighted variance of that
//             residual over the particles (while the cloud is spread, the residual says more about
//             where it is than about the phone), plus mapBiasSigmaDb²: the radio map's own error
//             is shared by the APs of one place, so one scan cannot tell it from the phone's.
// The Wi-Fi likelihood takes the same shared level into account (wifi_residuals.hpp,
// commonModeVarianceDb2 = what is left unknown of δ plus mapBiasSigmaDb²).

#include <cstddef>
#include <span>

namespace libfloor::rt {

struct RssiOffsetConfig {
    double priorSigmaDb = 5.0;    // phones read within about ±10 dB of each other
    double driftSigmaDb = 0.2;    // per scan
    double mapBiasSigmaDb = 3.0;
    double maxOffsetDb = 15.0;    // the estimate is clamped to ± this
    double minPredictedDbm = -80.0;  // 10 dB above a phone's sensitivity
};

class RssiOffsetEstimator {
public:
    explicit RssiOffsetEstimator(RssiOffsetConfig config = {}) : m_config(config) { reset(); }

    void reset() noexcept;
    double offsetDb() const noexcept { return m_offset; }
    double sigmaDb() const noexcept;
    std::size_t scans() const noexcept { return m_scans; }

    // One scan: meanResidual[i] over the APs the map predicts at particle i (already with the
    // current offset taken out of the readings), weights[i] its normalized weight, apCount the
    // scan's APs used, perApSigmaDb the likelihood's σ. Particles with weight 0 or no residual
    // (NaN) are left out. Returns false when nothing could be used.
    bool update(std::span<const double> meanResidual, std::span<const double> weights, std::size_t apCount, double perApSigmaDb) noexcept;

private:
    RssiOffsetConfig m_config;
    double m_offset = 0.0;
    double m_variance = 0.0;
    std::size_t m_scans = 0;
};

}  // namespace libfloor::rt
