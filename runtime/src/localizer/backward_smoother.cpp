// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/backward_smoother.hpp>

#include <libfloor_rt/localizer/parallel_runner.hpp>
#include <libfloor_rt/localizer/random_stream.hpp>
#include <libfloor_rt/localizer/resampling.hpp>

#include <algorithm>

namespace libfloor::rt {

namespace {

// The comb's offsets must not repeat the filter's own per-particle streams.
constexpr std::uint64_t kRecordingStream = 0x534D4F4F54480000ull;

SmoothingParticle recorded(const Particle& p, double weight, const NavMeshView& mesh) noexcept {
    SmoothingParticle s;
    s.x = static_cast<float>(p.x);
    s.y = static_cast<float>(p.y);
    s.z = static_cast<float>(p.z);
    s.heading = static_cast<float>(p.heading);
    s.zAnchor = static_cast<float>(p.zAnchor);
    s.headingBias = p.headingBias;
    s.stepScale = p.stepScale;
    s.weight = static_cast<float>(weight);  // below float's range (1e-38) is no weight
    s.cell = p.cell;
    s.floor = p.floor;
    s.ground = p.cell < mesh.triangles.size() ? mesh.triangles[p.cell].surfaceClass : 0;
    return s;
}

}  // namespace

BackwardSmoother::BackwardSmoother(std::size_t particlesPerUpdate, std::size_t maxUpdates, std::uint64_t seed)
    : m_particlesPerUpdate(particlesPerUpdate), m_maxUpdates(maxUpdates), m_seed(seed) {}

std::size_t BackwardSmoother::workingSetBytes() const noexcept {
    std::size_t bytes = 0;
    for (const UpdateRecord& r : m_history) bytes += sizeof(UpdateRecord) + r.particles.capacity() * sizeof(SmoothingParticle);
    return bytes;
}

void BackwardSmoother::record(std::int64_t tMs, std::uint64_t update, const SmoothingControl& control,
                              std::span<const Particle> particles, const NavMeshView& mesh) {
    if (m_particlesPerUpdate == 0 || particles.empty()) return;
    UpdateRecord r;
    if (m_maxUpdates > 0 && m_history.size() >= m_maxUpdates) {  // reuse the oldest buffer
        r = std::move(m_history.front());
        m_history.pop_front();
    }
    r.tMs = tMs;
    r.update = update;
    r.control = control;
    r.followsPrevious = !m_restartPending;
    m_restartPending = false;
    r.particles.clear();
    const std::size_t n = particles.size(), kept = m_particlesPerUpdate;
    double total = 0.0;
    for (const Particle& p : particles) total += p.weight > 0.0 ? p.weight : 0.0;
    if (n <= kept || !(total > 0.0)) {
        r.particles.reserve(n);
        for (const Particle& p : particles) r.particles.push_back(recorded(p, p.weight, mesh));
    } else {
        // A systematic comb of `kept` teeth over the cumulative weights: equally weighted copies.
        r.particles.reserve(kept);
        RandomStream random(m_seed ^ kRecordingStream, update, 0);
        const double offset = random.uniform(), spacing = total / static_cast<double>(kept);
        std::size_t i = 0;
        double cumulative = std::max(0.0, particles[0].weight);
        for (std::size_t k = 0; k < kept; ++k) {
            const double point = (offset + static_cast<double>(k)) * spacing;
            while ((point > cumulative || !(particles[i].weight > 0.0)) && i + 1 < n)
                cumulative += std::max(0.0, particles[++i].weight);
            r.particles.push_back(recorded(particles[i], 1.0 / static_cast<double>(kept), mesh));
        }
    }
    m_history.push_back(std::move(r));
}

SmoothedTrack BackwardSmoother::smooth(const LocalizerMap& map, const NavMeshLocator& locator, const LocalizerConfig& config,
                                       unsigned threads) const {
    SmoothedTrack track;
    if (m_history.empty()) return track;
    const MeshTransitionContext context(map, locator);
    ParallelRunner runner(threads);
    ClusterEstimator cluster(map, config.clusterCellM, config.clusterRadiusM);
    const std::size_t floors = std::max<std::size_t>(1, map.floorElevations.size());
    track.estimates.resize(m_history.size());
    std::vector<Particle> weighted;

    const auto stepAt = [&](std::size_t t) {
        return FilteredStep<SmoothingParticle>{std::span<const SmoothingParticle>(m_history[t].particles), m_history[t].followsPrevious};
    };
    std::vector<MeshTransitionDensity> densities;  // densities[t]: the move from update t − 1 to update t
    densities.reserve(m_history.size());
    for (const UpdateRecord& r : m_history) densities.emplace_back(config, r.control, context);
    const auto densityTowards = [&](std::size_t t, const SmoothingParticle& to) { return densities[t + 1].towards(to); };
    const auto onSmoothed = [&](std::size_t t, std::span<const double> weights, bool fromFilter) {
        const UpdateRecord& r = m_history[t];
        weighted.resize(r.particles.size());
        for (std::size_t k = 0; k < r.particles.size(); ++k) {
            const SmoothingParticle& s = r.particles[k];
            Particle& p = weighted[k];
            p.x = s.x;
            p.y = s.y;
            p.z = s.z;
            p.heading = s.heading;
            p.cell = s.cell;
            p.floor = s.floor;
            p.weight = weights[k];
        }
        PositionEstimate e = config.estimator == EstimatorKind::BestCluster ? cluster.estimate(weighted, &locator)
                                                                            : weightedMean(weighted, floors);
        if (!e.valid) e = weightedMean(weighted, floors);
        e.tMs = r.tMs;
        e.lost = r.control.lost;
        e.effectiveSampleSize = effectiveSampleSize(weighted);
        track.estimates[t] = {r.update, e, fromFilter};
    };
    track.stats = smoothMarginalsBackward<SmoothingParticle>(m_history.size(), stepAt, densityTowards, onSmoothed, runner);
    return track;
}

}  // namespace libfloor::rt
