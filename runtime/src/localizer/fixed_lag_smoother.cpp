// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/fixed_lag_smoother.hpp>

namespace libfloor::rt {

void FixedLagSmoother::record(std::int64_t tMs, std::uint64_t update, std::span<const Particle> particles) {
    if (m_lag == 0) return;
    Snapshot snapshot;
    if (m_history.size() > m_lag) {  // reuse the oldest buffer
        snapshot = std::move(m_history.front());
        m_history.pop_front();
    }
    snapshot.tMs = tMs;
    snapshot.update = update;
    snapshot.particles.assign(particles.begin(), particles.end());
    m_history.push_back(std::move(snapshot));
}

void FixedLagSmoother::reorder(const std::vector<std::uint32_t>& ancestors) {
    std::vector<Particle> scratch;
    for (Snapshot& s : m_history) {
        if (s.particles.size() != ancestors.size()) continue;
        scratch.resize(ancestors.size());
        for (std::size_t k = 0; k < ancestors.size(); ++k) scratch[k] = s.particles[ancestors[k]];
        s.particles.swap(scratch);
    }
}

FixedLagSmoother::Smoothed FixedLagSmoother::estimateOf(const Snapshot& snapshot, std::span<const Particle> current,
                                                        std::size_t floorCount) const {
    std::vector<Particle> weighted = snapshot.particles;
    for (std::size_t k = 0; k < weighted.size() && k < current.size(); ++k) weighted[k].weight = current[k].weight;
    Smoothed out;
    out.update = snapshot.update;
    out.estimate = weightedMean(weighted, floorCount);
    out.estimate.tMs = snapshot.tMs;
    return out;
}

std::optional<FixedLagSmoother::Smoothed> FixedLagSmoother::smoothed(std::span<const Particle> current,
                                                                     std::size_t floorCount) const {
    if (m_lag == 0 || m_history.size() <= m_lag) return std::nullopt;
    return estimateOf(m_history[m_history.size() - 1 - m_lag], current, floorCount);
}

std::vector<FixedLagSmoother::Smoothed> FixedLagSmoother::flush(std::span<const Particle> current, std::size_t floorCount) const {
    std::vector<Smoothed> out;
    // The entries not yet given out by smoothed(): the newest `lag` ones.
    const std::size_t first = m_history.size() > m_lag ? m_history.size() - m_lag : 0;
    for (std::size_t k = first; k < m_history.size(); ++k) out.push_back(estimateOf(m_history[k], current, floorCount));
    return out;
}

}  // namespace libfloor::rt
