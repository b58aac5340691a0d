// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/floor_evidence.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor::rt {

namespace {

// Likelihoods are computed this many vertices at a time, so the working set stays a block's.
constexpr std::uint32_t kVerticesPerBlock = 4096;

}  // namespace

FloorEvidence::FloorEvidence(const LocalizerMap& map, FloorEvidenceConfig config) : m_map(map), m_config(config) {
    const std::size_t floors = std::max<std::size_t>(1, std::max<std::size_t>(map.floorElevations.size(), map.mesh.floorCount));
    m_vertexFloor.assign(map.mesh.vertices.size(), 0);
    m_vertexArea.assign(map.mesh.vertices.size(), 0.0f);
    for (std::size_t v = 0; v < map.mesh.vertices.size(); ++v)
        m_vertexFloor[v] = std::min<std::uint16_t>(static_cast<std::uint16_t>(floors - 1), floorOfHeight(map, map.mesh.vertices[v].z));
    for (const NavTriangle& t : map.mesh.triangles)
        for (const std::uint32_t v : t.v)
            if (v < m_vertexArea.size()) m_vertexArea[v] += t.area / 3.0f;
    m_floorArea.assign(floors, 0.0);
    for (std::size_t v = 0; v < m_vertexArea.size(); ++v) m_floorArea[m_vertexFloor[v]] += static_cast<double>(m_vertexArea[v]);
    m_logEvidence.assign(floors, 0.0);
    reset();
}

void FloorEvidence::reset() {
    std::size_t withMesh = 0;
    for (const double a : m_floorArea) withMesh += a > 0.0 ? 1 : 0;
    m_probability.assign(m_floorArea.size(), 0.0);
    for (std::size_t f = 0; f < m_floorArea.size(); ++f)
        if (m_floorArea[f] > 0.0) m_probability[f] = 1.0 / static_cast<double>(withMesh);
    m_lastAltitudeM.reset();
    m_scans = 0;
}

void FloorEvidence::update(const WifiPredictionView& view, const WifiObservation& observation, const WifiLikelihoodModel& model,
                           const ScanLevel& level, std::optional<double> barometricAltitudeM, ParallelRunner& runner) {
    if (view.pointCount != m_vertexFloor.size() || view.pointCount == 0) return;
    const std::size_t floors = m_floorArea.size();

    // Transition since the previous scan. The climb is measured from the height of the last
    // climb (or the first scan), not the previous scan: stairs take longer than a scan interval.
    const bool climbed = barometricAltitudeM && m_lastAltitudeM && std::abs(*barometricAltitudeM - *m_lastAltitudeM) >= m_config.climbM;
    if (barometricAltitudeM && (climbed || !m_lastAltitudeM)) m_lastAltitudeM = barometricAltitudeM;
    const double epsilon = climbed ? m_config.climbEpsilon : m_config.stayEpsilon;
    std::size_t withMesh = 0;
    for (const double a : m_floorArea) withMesh += a > 0.0 ? 1 : 0;
    for (std::size_t f = 0; f < floors; ++f)
        if (m_floorArea[f] > 0.0) m_probability[f] = (1.0 - epsilon) * m_probability[f] + epsilon / static_cast<double>(withMesh);

    // Evidence: a log-sum-exp per floor over every vertex, block by block: the blocks' likelihoods
    // in parallel (each vertex's residual row only in a scratch row, never kept), the sums in
    // vertex order.
    m_maxLog.assign(floors, -std::numeric_limits<double>::infinity());
    m_sum.assign(floors, 0.0);
    m_residuals.begin(view, observation, model, level);
    m_blockLog.resize(std::min<std::size_t>(kVerticesPerBlock, view.pointCount));
    const std::size_t rowSize = m_residuals.rowSize();
    for (std::uint32_t first = 0; first < view.pointCount; first += kVerticesPerBlock) {
        const std::uint32_t end = std::min(view.pointCount, first + kVerticesPerBlock);
        runner.run(end - first, [&](std::size_t b, std::size_t e) {
            constexpr std::size_t kStackRow = 256;
            float stackRow[kStackRow];
            std::vector<float> heapRow(rowSize > kStackRow ? rowSize : 0);
            const std::span<float> row = rowSize > kStackRow ? std::span<float>(heapRow) : std::span<float>(stackRow, rowSize);
            for (std::size_t i = b; i < e; ++i)
                m_blockLog[i] = m_residuals.pointLogLikelihood(first + static_cast<std::uint32_t>(i), model, row);
        });
        for (std::uint32_t p = first; p < end; ++p) {
            const double ll = m_blockLog[p - first];
            const std::uint16_t f = m_vertexFloor[p];
            if (m_vertexArea[p] > 0.0f && ll > m_maxLog[f]) {
                // Rescale what the floor has summed so far to the new maximum.
                if (std::isfinite(m_maxLog[f])) m_sum[f] *= portable::exp(m_maxLog[f] - ll);
                m_maxLog[f] = ll;
            }
            if (m_vertexArea[p] > 0.0f) m_sum[f] += static_cast<double>(m_vertexArea[p]) * portable::exp(ll - m_maxLog[f]);
        }
    }
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < floors; ++f) {
        m_logEvidence[f] = m_floorArea[f] > 0.0 && m_sum[f] > 0.0 ? m_maxLog[f] + portable::log(m_sum[f] / m_floorArea[f])
                                                                 : -std::numeric_limits<double>::infinity();
        if (m_probability[f] > 0.0) best = std::max(best, portable::log(m_probability[f]) + m_config.temperature * m_logEvidence[f]);
    }
    if (!std::isfinite(best)) return;  // nothing to learn from this scan
    double total = 0.0;
    for (std::size_t f = 0; f < floors; ++f) {
        m_probability[f] = m_probability[f] > 0.0 && std::isfinite(m_logEvidence[f])
                               ? portable::exp(portable::log(m_probability[f]) + m_config.temperature * m_logEvidence[f] - best)
                               : 0.0;
        total += m_probability[f];
    }
    for (double& p : m_probability) p /= total;
    ++m_scans;
}

int FloorEvidence::mostLikelyFloor() const noexcept {
    if (m_scans == 0) return -1;
    return static_cast<int>(std::max_element(m_probability.begin(), m_probability.end()) - m_probability.begin());
}

std::size_t FloorEvidence::workingSetBytes() const noexcept {
    return m_vertexFloor.capacity() * sizeof(std::uint16_t) + m_vertexArea.capacity() * sizeof(float) +
           (m_floorArea.capacity() + m_probability.capacity() + m_logEvidence.capacity() + m_maxLog.capacity() + m_sum.capacity() +
            m_blockLog.capacity()) * sizeof(double) +
           m_residuals.workingSetBytes();
}

}  // namespace libfloor::rt
