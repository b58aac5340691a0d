// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/wifi_residuals.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace libfloor::rt {

namespace {

// v when keep, else +0.0, without a branch (a mask on the bits: NaN and infinities stay as they are).
double keepIf(double v, bool keep) noexcept {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    bits &= ~static_cast<std::uint64_t>(0) * static_cast<std::uint64_t>(keep);
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

}  // namespace

void WifiResiduals::begin(const WifiPredictionView& view, const WifiObservation& observation, const WifiLikelihoodModel& model,
                          const ScanLevel& level) {
    m_view = view;
    m_model = model;
    const bool unheard = model.unheardDbm > static_cast<double>(view.threshold);
    if (unheard && (!m_unheard || m_unheardCost.empty() || m_unheardCostDbm != model.unheardDbm ||
                    m_unheardCostSigma != model.sigmaDb || m_unheardCostCap != model.outlierCap))
        fillUnheardCosts();
    m_unheard = unheard;
    // A point stores at most accessPointCount values (the bundle reader checks it): when that many
    // of the largest cost stay below 2^53 units, the costs' sum is exact in any order.
    m_unheardExact = unheard && std::isfinite(m_unheardCostMax) && std::isfinite(m_unheardCostQuantum) &&
                     static_cast<double>(view.accessPointCount) * m_unheardCostMax < std::ldexp(m_unheardCostQuantum, 53);
    m_levelMinPredicted = level.minPredictedDbm;
    m_apIndex.clear();
    m_measured.clear();
    for (const ApReading& r : observation.readings) {
        if (r.apIndex >= view.accessPointCount) continue;  // an AP the predictions do not cover
        m_apIndex.push_back(r.apIndex);
        m_measured.push_back(static_cast<float>(r.rssi - level.offsetDb));
    }
    // The scan's slot of every access point, for rows filled in one pass over a point's stored
    // values; only when the scan's APs strictly ascend (otherwise rows take the merge).
    m_strictlyAscending = std::adjacent_find(m_apIndex.begin(), m_apIndex.end(),
                                             [](std::uint32_t a, std::uint32_t b) { return a >= b; }) == m_apIndex.end() &&
                          m_apIndex.size() + 3 < static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max());
    m_measured.resize(stride(), 0.0f);  // indexable at every slot of a row (computeRow)
    if (m_noUnheardCost.empty()) m_noUnheardCost.assign(256, 0.0f);
    if (m_strictlyAscending) {
        m_slotOf.assign(view.accessPointCount, static_cast<std::int16_t>(stride() - 1));
        for (std::size_t a = 0; a < m_apIndex.size(); ++a) m_slotOf[m_apIndex[a]] = static_cast<std::int16_t>(a);
    }
    // The smallest whole dBm the level estimate counts (predictions are whole dBm); 128: none.
    m_levelMinValue = 128;
    for (int v = -128; v < 128; ++v) {
        if (static_cast<double>(v) >= m_levelMinPredicted) {
            m_levelMinValue = v;
            break;
        }
    }
    if (++m_scan == 0) {  // wrapped: stamps of 0 must never look current
        std::fill(m_stamp.begin(), m_stamp.end(), 0);
        m_scan = 1;
    }
    m_marked.clear();
}

void WifiResiduals::fillUnheardCosts() {
    m_unheardCostDbm = m_model.unheardDbm;
    m_unheardCostSigma = m_model.sigmaDb;
    m_unheardCostCap = m_model.outlierCap;
    m_unheardCost.assign(256, 0.0f);
    const double scale = 0.5 / (m_model.sigmaDb * m_model.sigmaDb);
    const double cap = m_model.outlierCap > 0.0 ? m_model.outlierCap : std::numeric_limits<double>::infinity();
    for (int v = -128; v < 128; ++v) {
        const double excess = static_cast<double>(v) - m_model.unheardDbm;
        if (excess > 0.0) m_unheardCost[static_cast<std::size_t>(v + 128)] = static_cast<float>(std::min(excess * excess * scale, cap));
    }
    // Every cost is a whole multiple of the smallest unit in the last place among them (a float's
    // ulp is a power of two), and so is every partial sum of costs: such sums are exact in a
    // double while below 2^53 units. begin() checks that bound for a point's most values.
    m_unheardCostMax = 0.0;
    m_unheardCostQuantum = std::numeric_limits<double>::infinity();
    for (const float c : m_unheardCost) {
        if (!(c > 0.0f)) continue;
        int exponent = 0;
        std::frexp(c, &exponent);  // c = m · 2^exponent, 0.5 ≤ m < 1: its ulp is 2^(exponent − 24), at least 2^−149
        m_unheardCostQuantum = std::min(m_unheardCostQuantum, std::ldexp(1.0, std::max(exponent - 24, -149)));
        m_unheardCostMax = std::max(m_unheardCostMax, static_cast<double>(c));
    }
}

void WifiResiduals::markPoint(std::uint32_t point) {
    if (point >= m_view.pointCount) return;
    if (m_stamp.size() != m_view.pointCount) {  // the first point of a view of another size: m_scan ≥ 1 is current
        m_stamp.assign(m_view.pointCount, 0);
        m_rowOf.assign(m_view.pointCount, 0);
    }
    if (m_stamp[point] == m_scan) return;
    m_stamp[point] = m_scan;
    m_rowOf[point] = static_cast<std::uint32_t>(m_marked.size());
    m_marked.push_back(point);
    m_rows.resize(m_marked.size() * stride());
}

void WifiResiduals::fillRow(std::size_t i) noexcept { computeRow(m_marked[i], m_rows.data() + i * stride()); }

void WifiResiduals::computeRow(std::uint32_t p, float* out) const noexcept {
    constexpr std::size_t kFlags = 256;
    if (!m_strictlyAscending || stride() > kFlags) {
        mergeRow(p, out);
        return;
    }
    // One pass over the point's stored values: each lands in its scan slot (a value not in the
    // scan writes the last float of the row, written last below) or, unheard, adds its cost; then
    // the sum of the residuals the level estimate uses, over the slots. Both sums add what the
    // merge below adds, in its order: the scan's slots ascend with the access points, so the
    // stored residuals come in slot order; the costs either in stored order or, where every
    // order gives the exact sum (m_unheardExact), in four interleaved partial sums. What a value
    // does not add is +0.0 (keepIf), which leaves a sum as it is (none is ever −0). No branches
    // per value: whether it is in the scan is unpredictable.
    const std::size_t aps = m_apIndex.size();
    const std::size_t last = stride() - 1;
    const float absent = static_cast<float>(m_view.absentAt(p));
    for (std::size_t a = 0; a < aps; ++a) out[a] = m_measured[a] - absent;
    const std::uint32_t begin = m_view.pointStart[p];
    const std::uint32_t end = m_view.pointStart[p + 1];
    const std::size_t slots = m_slotOf.size();
    const std::int16_t* slotOf = m_slotOf.data();
    const float* measured = m_measured.data();
    const float* cost = m_unheard ? m_unheardCost.data() : m_noUnheardCost.data();
    const int levelMin = m_levelMinValue;
    std::uint8_t counted[kFlags];  // per slot: the residual counts towards the level estimate
    std::fill_n(counted, stride(), std::uint8_t{0});
    const auto place = [&](std::uint32_t k) noexcept {
        const std::uint16_t ap = m_view.accessPoint[k];
        const std::int8_t value = m_view.rssi[k];
        const std::size_t at = ap < slots ? static_cast<std::size_t>(slotOf[ap]) : last;
        out[at] = measured[at] - static_cast<float>(value);
        const bool notHeard = at == last;
        counted[at] = static_cast<std::uint8_t>(static_cast<unsigned>(!notHeard) & static_cast<unsigned>(value >= levelMin));
        return keepIf(static_cast<double>(cost[static_cast<std::size_t>(value + 128)]), notHeard);
    };
    double unheard = 0.0;
    std::uint32_t k = begin;
    if (m_unheardExact) {
        double u1 = 0.0, u2 = 0.0, u3 = 0.0;
        for (; k + 4 <= end; k += 4) {
            unheard += place(k);
            u1 += place(k + 1);
            u2 += place(k + 2);
            u3 += place(k + 3);
        }
        unheard = (unheard + u1) + (u2 + u3);
    }
    for (; k < end; ++k) unheard += place(k);
    double storedSum = 0.0;
    int storedCount = 0;
    for (std::size_t a = 0; a < aps; ++a) {
        storedSum += keepIf(static_cast<double>(out[a]), counted[a] != 0);
        storedCount += counted[a];
    }
    if (m_unheard) out[aps] = static_cast<float>(unheard);
    out[stride() - 2] = static_cast<float>(storedSum);
    out[last] = static_cast<float>(storedCount);
}

void WifiResiduals::mergeRow(std::uint32_t p, float* out) const noexcept {
    double unheard = 0.0;
    const auto addUnheard = [&](std::int8_t predicted) { unheard += m_unheardCost[static_cast<std::size_t>(predicted + 128)]; };
    // Both the stored values of the point and the scan's APs ascend: one merge.
    std::uint32_t k = m_view.pointStart[p];
    const std::uint32_t end = m_view.pointStart[p + 1];
    double storedSum = 0.0;
    int storedCount = 0;
    for (std::size_t a = 0; a < m_apIndex.size(); ++a) {
        while (k < end && m_view.accessPoint[k] < m_apIndex[a]) {
            if (m_unheard) addUnheard(m_view.rssi[k]);
            ++k;
        }
        const bool stored = k < end && m_view.accessPoint[k] == m_apIndex[a];
        const double predicted = stored ? m_view.rssi[k] : m_view.absentAt(p);
        if (stored) ++k;
        out[a] = m_measured[a] - static_cast<float>(predicted);
        if (stored && predicted >= m_levelMinPredicted) {
            storedSum += out[a];
            ++storedCount;
        }
    }
    if (m_unheard) {
        for (; k < end; ++k) addUnheard(m_view.rssi[k]);
        out[m_apIndex.size()] = static_cast<float>(unheard);
    }
    out[stride() - 2] = static_cast<float>(storedSum);
    out[stride() - 1] = static_cast<float>(storedCount);
}

double WifiResiduals::meanPredictedResidual(const std::uint32_t points[3], const float b[3]) const noexcept {
    double sum = 0.0, count = 0.0;
    for (int i = 0; i < 3; ++i) {
        const float* r = rowData(points[i]);
        sum += b[i] * r[stride() - 2];
        count += b[i] * r[stride() - 1];
    }
    return count > 0.0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

double WifiResiduals::meanPredictedResidual(std::uint32_t point) const noexcept {
    const float* r = rowData(point);
    return r[stride() - 1] > 0.0f ? r[stride() - 2] / r[stride() - 1] : std::numeric_limits<double>::quiet_NaN();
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

namespace {

double scanWeight(const WifiLikelihoodModel& model, std::size_t aps) noexcept {
    if (model.effectiveAps <= 0.0 || aps == 0) return 1.0;
    return std::min(1.0, model.effectiveAps / static_cast<double>(aps));
}

// With covariance σ²I + c·11ᵀ the quadratic form is (Σr² − c·s²/(σ² + n·c))/σ² for s = Σr
// (Sherman–Morrison); this is the part after the minus, halved. Its log-determinant is the same
// for every particle of a scan and is left out. Never more than Σr²/(2σ²) (Cauchy–Schwarz).
double commonModeRelief(const WifiLikelihoodModel& model, double level, std::size_t aps) noexcept {
    const double c = model.commonModeVarianceDb2;
    if (!(c > 0.0) || model.outlierCap > 0.0 || aps == 0) return 0.0;
    const double s2 = model.sigmaDb * model.sigmaDb;
    return 0.5 * c * level * level / (s2 * (s2 + static_cast<double>(aps) * c));
}

}  // namespace

double WifiResiduals::logLikelihood(const std::uint32_t points[3], const float b[3], const WifiLikelihoodModel& model,
                                    double& squared) const noexcept {
    const std::span<const float> r0 = row(points[0]), r1 = row(points[1]), r2 = row(points[2]);
    const double scale = 0.5 / (model.sigmaDb * model.sigmaDb);
    const double cap = model.outlierCap > 0.0 ? model.outlierCap : std::numeric_limits<double>::infinity();
    double sum = 0.0, penalty = 0.0, level = 0.0;
    for (std::size_t a = 0; a < r0.size(); ++a) {
        const double r = b[0] * r0[a] + b[1] * r1[a] + b[2] * r2[a];
        sum += r * r;
        level += r;
        penalty += std::min(r * r * scale, cap);
    }
    penalty -= commonModeRelief(model, level, r0.size());
    if (m_unheard)
        penalty += b[0] * unheardPenalty(points[0]) + b[1] * unheardPenalty(points[1]) + b[2] * unheardPenalty(points[2]);
    squared = sum;
    return -penalty * scanWeight(model, r0.size());
}

double WifiResiduals::logLikelihood(std::uint32_t point, const WifiLikelihoodModel& model, double& squared) const noexcept {
    return rowLogLikelihood(rowData(point), model, squared);
}

double WifiResiduals::pointLogLikelihood(std::uint32_t point, const WifiLikelihoodModel& model, std::span<float> scratch) const noexcept {
    computeRow(point, scratch.data());
    double squared = 0.0;
    return rowLogLikelihood(scratch.data(), model, squared);
}

double WifiResiduals::rowLogLikelihood(const float* row, const WifiLikelihoodModel& model, double& squared) const noexcept {
    const double scale = 0.5 / (model.sigmaDb * model.sigmaDb);
    const double cap = model.outlierCap > 0.0 ? model.outlierCap : std::numeric_limits<double>::infinity();
    double sum = 0.0, penalty = 0.0, level = 0.0;
    const std::size_t aps = m_apIndex.size();
    for (std::size_t a = 0; a < aps; ++a) {
        const float v = row[a];
        const double x = static_cast<double>(v) * v;
        sum += x;
        level += v;
        penalty += std::min(x * scale, cap);
    }
    penalty -= commonModeRelief(model, level, aps);
    penalty += m_unheard ? row[aps] : 0.0f;
    squared = sum;
    return -penalty * scanWeight(model, aps);
}

double WifiResiduals::squaredResidual(std::uint32_t point) const noexcept {
    double sum = 0.0;
    for (const float r : row(point)) sum += static_cast<double>(r) * r;
    return sum;
}

}  // namespace libfloor::rt
