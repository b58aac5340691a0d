// SPDX-License-Identifier: Apache-2.0
#pragma once

// Wi-Fi evaluation against precomputed predictions (thesis 5.4.1, L9490-9499): for one scan, the
// residuals (measured − predicted dBm) of the seen APs at the prediction points (mesh or grid
// vertices) the particles need, computed once per scan and point; a particle inside a triangle
// then interpolates the three corner predictions barycentrically, which is the same as
// interpolating the residuals since the weights sum to one:
//     log p = −Σ_ap (Σ_i b_i r_i,ap)² / (2σ²)      ((2.111), a Gaussian per AP).
// Points are gathered serially (markPoint), the residual rows filled in parallel (fillRow, one
// row per call, independent), the particles evaluated in parallel (rows are read only).
//
// The likelihood itself (ours, beyond (2.111)): a per-AP term that stops growing at `outlierCap`
// (an access point moved, switched off, or modelled badly costs at most that much, instead of
// outweighing every other AP), and the sum scaled by min(1, effectiveAps / APs in the scan): the
// errors of one scan's APs are correlated (the same body, the same model errors nearby), so 60
// APs do not carry 60 independent pieces of evidence.

#include <libfloor_rt/localizer/localizer_config.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/sensors/wifi_observation.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace libfloor::rt {

struct WifiLikelihoodModel {
    double sigmaDb = 10.0;
    double outlierCap = 0.0;     // cap of r²/(2σ²) per AP; 0 = none (pure Gaussian)
    double effectiveAps = 0.0;   // 0 = every AP counts fully
    // Access points the map predicts at a point but the scan did not hear (ours): each costs
    // min((predicted − unheardDbm)², ...) like a reading at unheardDbm, when predicted above it.
    // Off when unheardDbm is not above the predictions' threshold.
    double unheardDbm = -200.0;
    // Variance (dB²) of a level shared by all of one scan's residuals: what is still unknown of
    // the phone's offset plus the radio map's own bias at a place (rssi_offset.hpp). The
    // likelihood is then the Gaussian with covariance σ²·I + c·11ᵀ, which judges a place by the
    // pattern of its residuals more than by their common level. 0: independent APs. Only
    // without the outlier cap.
    double commonModeVarianceDb2 = 0.0;
};

inline WifiLikelihoodModel wifiLikelihoodModelOf(const LocalizerConfig& config) noexcept {
    WifiLikelihoodModel model;
    model.sigmaDb = config.wifiSigmaDb;
    model.outlierCap = config.wifiOutlierCap;
    model.effectiveAps = config.wifiEffectiveAps;
    model.unheardDbm = config.wifiUnheardDbm;
    return model;
}

// The phone's offset (rssi_offset.hpp) taken out of every reading, and which APs the mean
// residual that estimates it averages over.
struct ScanLevel {
    double offsetDb = 0.0;
    double minPredictedDbm = -1000.0;  // APs the map predicts at least this strongly at the point
};

class WifiResiduals {
public:
    // Starts a scan: forgets the previous scan's rows. `view` must stay valid until the next begin.
    void begin(const WifiPredictionView& view, const WifiObservation& observation, const WifiLikelihoodModel& model = {},
               const ScanLevel& level = {});

    // Serial: makes sure point p gets a row.
    void markPoint(std::uint32_t point);
    std::size_t markedCount() const noexcept { return m_marked.size(); }
    // Thread-safe for distinct i < markedCount(): computes the row of the i-th marked point.
    void fillRow(std::size_t i) noexcept;

    std::size_t apCount() const noexcept { return m_apIndex.size(); }
    // The residual row of a marked point (apCount() values).
    std::span<const float> row(std::uint32_t point) const noexcept {
        return {m_rows.data() + static_cast<std::size_t>(m_rowOf[point]) * stride(), m_apIndex.size()};
    }
    // Σ over the point's unheard APs of min((predicted − unheard)²/(2σ²), cap); 0 when off.
    float unheardPenalty(std::uint32_t point) const noexcept {
        return m_unheard ? m_rows[static_cast<std::size_t>(m_rowOf[point]) * stride() + m_apIndex.size()] : 0.0f;
    }

    // The mean residual over the scan's APs that the map predicts at the points at least
    // ScanLevel::minPredictedDbm strongly, interpolated; NaN where it predicts none of them so
    // strongly. What the RSSI offset estimator measures.
    double meanPredictedResidual(const std::uint32_t points[3], const float b[3]) const noexcept;
    double meanPredictedResidual(std::uint32_t point) const noexcept;

    // Σ over APs of the squared interpolated residual at barycentric weights b on three points.
    double squaredResidual(const std::uint32_t points[3], const float b[3]) const noexcept;
    double squaredResidual(std::uint32_t point) const noexcept;

    // The scan's log-likelihood at barycentric weights b on three points (or at one point) under
    // `model`, with Σ r² on the side for the lost-track test.
    double logLikelihood(const std::uint32_t points[3], const float b[3], const WifiLikelihoodModel& model,
                         double& squared) const noexcept;
    double logLikelihood(std::uint32_t point, const WifiLikelihoodModel& model, double& squared) const noexcept;
    // The same as logLikelihood(point, ...) for any point, marked or not, with its row computed
    // into `scratch` (at least rowSize() floats) instead of kept: for a pass over every point.
    // Thread-safe.
    double pointLogLikelihood(std::uint32_t point, const WifiLikelihoodModel& model, std::span<float> scratch) const noexcept;
    std::size_t rowSize() const noexcept { return stride(); }

    std::size_t workingSetBytes() const noexcept {
        return (m_apIndex.capacity() + m_stamp.capacity() + m_rowOf.capacity() + m_marked.capacity()) * 4 +
               (m_measured.capacity() + m_rows.capacity() + m_unheardCost.capacity() + m_noUnheardCost.capacity()) * sizeof(float) +
               m_slotOf.capacity() * sizeof(std::int16_t);
    }

private:
    // A row: the residual per scan AP, the unheard penalty (when on), then the sum and the
    // count of the residuals of the APs the point stores.
    std::size_t stride() const noexcept { return m_apIndex.size() + (m_unheard ? 1 : 0) + 2; }
    const float* rowData(std::uint32_t point) const noexcept {
        return m_rows.data() + static_cast<std::size_t>(m_rowOf[point]) * stride();
    }

    void fillUnheardCosts();
    // The row of point p into out (stride() floats): one pass over its stored values when the
    // scan's APs strictly ascend (m_slotOf), else the merge; the same floats either way.
    void computeRow(std::uint32_t p, float* out) const noexcept;
    void mergeRow(std::uint32_t p, float* out) const noexcept;
    double rowLogLikelihood(const float* row, const WifiLikelihoodModel& model, double& squared) const noexcept;

    WifiPredictionView m_view;
    WifiLikelihoodModel m_model;
    bool m_unheard = false;
    // What an unheard AP predicted at v dBm costs, indexed v + 128 (predictions are whole dBm).
    std::vector<float> m_unheardCost;
    double m_unheardCostDbm = 0.0, m_unheardCostSigma = 0.0, m_unheardCostCap = 0.0;  // the model m_unheardCost is for
    double m_unheardCostMax = 0.0;       // the largest cost
    double m_unheardCostQuantum = 0.0;   // the smallest ulp of a nonzero cost
    bool m_unheardExact = false;         // a point's costs sum exactly in a double in any order
    double m_levelMinPredicted = -1000.0;
    std::vector<std::uint32_t> m_apIndex;  // the scan's APs, ascending
    std::vector<float> m_measured;         // per scan AP, then zeros up to the row's length
    std::vector<float> m_noUnheardCost;    // 256 zeros: the costs while the unheard term is off
    bool m_strictlyAscending = false;
    std::vector<std::int16_t> m_slotOf;    // per access point of the view: its index in the scan, else the row's last float
    int m_levelMinValue = 128;             // the smallest int8 prediction ≥ m_levelMinPredicted
    std::vector<std::uint32_t> m_stamp;    // per point: scan number when marked (sized at the first markPoint)
    std::vector<std::uint32_t> m_rowOf;    // per point
    std::vector<std::uint32_t> m_marked;
    std::vector<float> m_rows;
    std::uint32_t m_scan = 0;
};

}  // namespace libfloor::rt
