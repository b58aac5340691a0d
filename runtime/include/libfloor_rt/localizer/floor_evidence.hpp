// SPDX-License-Identifier: Apache-2.0
#pragma once

// Which floor the walker is on, from the Wi-Fi scans alone, kept apart from the particles (ours).
// Resampling keeps only the floors the cloud stands on: once an early scan has pushed every
// particle onto the wrong one of two floors that look alike (an atrium), the cloud cannot come
// back. This keeps the evidence of every floor instead: a hidden Markov model over the floors,
// updated with each scan's likelihood averaged over each floor's whole mesh,
//     E_f = log( Σ_{v on f} a_v · p(scan | v) / Σ_{v on f} a_v ),
// a_v a third of the area of the triangles around vertex v, p the filter's own Wi-Fi likelihood
// (the same residuals, σ, RSSI offset and non-detection terms). Between scans a floor changes
// with probability `stayEpsilon` (shared out over the floors), or `climbEpsilon` when the
// barometer has moved by at least `climbM` since the previous scan. The scans' evidence is
// tempered by `temperature`: consecutive scans of a walk are not independent (the same places,
// the same errors of the radio map), so each counts as a fraction of an independent one.

#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/parallel_runner.hpp>
#include <libfloor_rt/localizer/wifi_residuals.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace libfloor::rt {

class FloorEvidence {
public:
    FloorEvidence(const LocalizerMap& map, FloorEvidenceConfig config = {});

    // Back to knowing nothing: every floor with mesh equally likely.
    void reset();
    // One scan: the transition since the previous scan, then the scan's evidence. `view` holds
    // the predictions at mesh vertices. Rows are filled `runner`'s threads at a time.
    void update(const WifiPredictionView& view, const WifiObservation& observation, const WifiLikelihoodModel& model,
                const ScanLevel& level, std::optional<double> barometricAltitudeM, ParallelRunner& runner);

    // Posterior per floor index (sums to 1 over the floors with mesh; 0 for floors without).
    std::span<const double> probabilities() const noexcept { return m_probability; }
    // The most likely floor and its probability; -1 before the first scan.
    int mostLikelyFloor() const noexcept;
    std::size_t scans() const noexcept { return m_scans; }

    std::size_t workingSetBytes() const noexcept;

private:
    const LocalizerMap& m_map;
    FloorEvidenceConfig m_config;
    std::vector<std::uint16_t> m_vertexFloor;
    std::vector<float> m_vertexArea;
    std::vector<double> m_floorArea;
    std::vector<double> m_probability;
    std::vector<double> m_logEvidence;   // this scan's E_f
    std::vector<double> m_maxLog, m_sum; // per floor: the log-sum-exp's running maximum and sum
    std::vector<double> m_blockLog;      // a block's vertex log-likelihoods
    WifiResiduals m_residuals;
    std::optional<double> m_lastAltitudeM;
    std::size_t m_scans = 0;
};

}  // namespace libfloor::rt
