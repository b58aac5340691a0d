// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/wifi_residuals.hpp>

#include <algorithm>

namespace libfloor::rt {

void WifiResiduals::begin(const WifiPredictionView& view, const WifiObservation& observation) {
    m_view = view;
    m_apIndex.clear();
    m_measured.clear();
    for (const ApReading& r : observation.readings) {
        if (r.apIndex >= view.accessPointCount) continue;  // an AP the predictions do not cover
        m_apIndex.push_back(r.apIndex);
        m_measured.push_back(static_cast<float>(r.rssi));
    }
    if (m_stamp.size() != view.pointCount) {
        m_stamp.assign(view.pointCount, 0);
        m_rowOf.assign(view.pointCount, 0);
        m_scan = 0;
    }
    if (++m_scan == 0) {  // wrapped: stamps of 0 must never look current
        std::fill(m_stamp.begin(), m_stamp.end(), 0);
        m_scan = 1;
    }
    m_marked.clear();
}

void WifiResiduals::markPoint(std::uint32_t point) {
    if (point >= m_stamp.size() || m_stamp[point] == m_scan) return;
    m_stamp[point] = m_scan;
    m_rowOf[point] = static_cast<std::uint32_t>(m_marked.size());
    m_marked.push_back(point);
    m_rows.resize(m_marked.size() * m_apIndex.size());
}

void WifiResiduals::fillRow(std::size_t i) noexcept {
    const std::uint32_t p = m_marked[i];
    float* out = m_rows.data() + i * m_apIndex.size();
    // Both the stored values of the point and the scan's APs ascend: one merge.
    std::uint32_t k = m_view.pointStart[p];
    const std::uint32_t end = m_view.pointStart[p + 1];
    for (std::size_t a = 0; a < m_apIndex.size(); ++a) {
        while (k < end && m_view.accessPoint[k] < m_apIndex[a]) ++k;
        const double predicted = (k < end && m_view.accessPoint[k] == m_apIndex[a]) ? m_view.rssi[k] : m_view.threshold;
        out[a] = m_measured[a] - static_cast<float>(predicted);
    }
}

double WifiResiduals::squaredResidual(const std::uint32_t points[3], const float b[3]) const noexcept {
    const std::span<const float> r0 = row(points[0]), r1 = row(points[1]), r2 = row(points[2]);
    double sum = 0.0;
    for (std::size_t a = 0; a < r0.size(); ++a) {
        const double r = b[0] * r0[a] + b[1] * r1[a] + b[2] * r2[a];
        sum += r * r;
    }
    return sum;
}

double WifiResiduals::squaredResidual(std::uint32_t point) const noexcept {
    double sum = 0.0;
    for (const float r : row(point)) sum += static_cast<double>(r) * r;
    return sum;
}

}  // namespace libfloor::rt
