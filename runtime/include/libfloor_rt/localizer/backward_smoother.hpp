// SPDX-License-Identifier: Apache-2.0
#pragma once

// Off-line smoothing of a whole track (docs/localizer.md, "Off-line smoothing"): for apps that
// upload tracks for analytics and want the best position at every update given the whole log,
// not only the past. During the forward pass the filter hands every update's particles to
// record(): up to `particlesPerUpdate` of them are kept (a systematic comb over the weights when
// the filter has more, so the kept set represents the same distribution), with the control the
// prediction used (step or rest, gyroscope turn, heading noise, barometric climb). smooth() then
// runs FFBSm (marginal_backward_smoothing.hpp) with the mesh motion model's transition density
// (smoothing_transition.hpp) and turns each update's smoothed weights into an estimate the way
// the filter does (the cluster estimator, so the position is on the walkable mesh, or the
// weighted mean).
//
// Memory: 32 bytes per kept particle per update, at most `maxUpdates` updates (the oldest are
// dropped beyond that, and the smoothed track then starts later); workingSetBytes() reports it.
// smooth() costs O(updates · particlesPerUpdate²) densities, most rejected by a few subtractions.

#include <libfloor_rt/localizer/estimators.hpp>
#include <libfloor_rt/localizer/localizer_config.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/marginal_backward_smoothing.hpp>
#include <libfloor_rt/localizer/particle.hpp>
#include <libfloor_rt/localizer/smoothing_transition.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

namespace libfloor::rt {

struct SmoothedEstimate {
    std::uint64_t update = 0;   // the filter update this estimate belongs to
    PositionEstimate estimate;  // from the smoothed weights; `lost` is the filter's flag of that update
    bool fromFilter = false;    // the smoother had no backward link here: the filter's own weights
};

struct SmoothedTrack {
    std::vector<SmoothedEstimate> estimates;  // one per recorded update, oldest first
    BackwardSmoothingStats stats;
};

class BackwardSmoother {
public:
    // particlesPerUpdate 0: off, nothing is recorded. maxUpdates 0: no limit.
    explicit BackwardSmoother(std::size_t particlesPerUpdate = 0, std::size_t maxUpdates = 0, std::uint64_t seed = 1);

    bool recording() const noexcept { return m_particlesPerUpdate > 0; }
    std::size_t recordedUpdates() const noexcept { return m_history.size(); }
    // The recorded particles and control of every kept update.
    std::size_t workingSetBytes() const noexcept;

    // After an update's evaluation, before resampling (the weights the filter's estimate used);
    // `mesh` is the one the particles' cells index.
    void record(std::int64_t tMs, std::uint64_t update, const SmoothingControl& control, std::span<const Particle> particles,
                const NavMeshView& mesh);
    // The filter was initialized again: the next update does not follow from the last one.
    void markRestart() noexcept { m_restartPending = true; }
    void clear() noexcept { m_history.clear(); }

    // The backward pass over everything recorded, on `threads` workers (0: one per core); the
    // same output for any thread count. `config` must be the filter's.
    SmoothedTrack smooth(const LocalizerMap& map, const NavMeshLocator& locator, const LocalizerConfig& config,
                         unsigned threads) const;

private:
    struct UpdateRecord {
        std::int64_t tMs = 0;
        std::uint64_t update = 0;
        SmoothingControl control;
        bool followsPrevious = true;
        std::vector<SmoothingParticle> particles;
    };

    std::size_t m_particlesPerUpdate = 0;
    std::size_t m_maxUpdates = 0;
    std::uint64_t m_seed = 1;
    bool m_restartPending = false;
    std::deque<UpdateRecord> m_history;
};

}  // namespace libfloor::rt
