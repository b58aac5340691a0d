// SPDX-License-Identifier: Apache-2.0
#pragma once

// Fixed-lag smoothing (thesis L8824-8833, outlook L13135-13143): the estimate of update t is
// given out only at update t + L, as the mean of the positions the particles alive at t + L had
// at t (their ancestors' positions, followed through every resampling), weighted by the weights
// at t + L. Later observations thus correct earlier positions, e.g. a mode that turned out to
// be wrong no longer pulls the estimate into a wall. Cost: L copies of the positions, permuted
// on every resampling.

#include <libfloor_rt/localizer/estimators.hpp>
#include <libfloor_rt/localizer/particle.hpp>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace libfloor::rt {

class FixedLagSmoother {
public:
    explicit FixedLagSmoother(std::size_t lag = 0) : m_lag(lag) {}

    std::size_t lag() const noexcept { return m_lag; }
    std::size_t workingSetBytes() const noexcept {
        std::size_t bytes = 0;
        for (const Snapshot& s : m_history) bytes += s.particles.capacity() * sizeof(Particle);
        return bytes;
    }
    void clear() { m_history.clear(); }

    // Stores the positions of the set after an update's evaluation (before resampling).
    void record(std::int64_t tMs, std::uint64_t update, std::span<const Particle> particles);
    // Follows a resampling: new particle k descends from old particle ancestors[k].
    void reorder(const std::vector<std::uint32_t>& ancestors);

    struct Smoothed {
        std::uint64_t update = 0;  // which update this estimate belongs to
        PositionEstimate estimate;
    };
    // The estimate of the update `lag` updates back, with the current weights; none until the
    // history is that long.
    std::optional<Smoothed> smoothed(std::span<const Particle> current, std::size_t floorCount) const;
    // Every update still in the history, oldest first, with the current weights (the end of a replay).
    std::vector<Smoothed> flush(std::span<const Particle> current, std::size_t floorCount) const;

private:
    struct Snapshot {
        std::int64_t tMs = 0;
        std::uint64_t update = 0;
        std::vector<Particle> particles;
    };
    Smoothed estimateOf(const Snapshot& snapshot, std::span<const Particle> current, std::size_t floorCount) const;

    std::size_t m_lag = 0;
    std::deque<Snapshot> m_history;
};

}  // namespace libfloor::rt
