// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/resampling.hpp>

namespace libfloor::rt {

double normalizeWeights(std::span<Particle> particles) noexcept {
    double sum = 0.0;
    for (const Particle& p : particles) sum += p.weight;
    if (!(sum > 0.0)) return 0.0;
    const double scale = 1.0 / sum;
    for (Particle& p : particles) p.weight *= scale;
    return sum;
}

double effectiveSampleSize(std::span<const Particle> particles) noexcept {
    double squares = 0.0;
    for (const Particle& p : particles) squares += p.weight * p.weight;
    return squares > 0.0 ? 1.0 / squares : 0.0;
}

void systematicAncestors(std::span<const Particle> particles, double offset, std::vector<std::uint32_t>& ancestors) {
    const std::size_t n = particles.size();
    ancestors.resize(n);
    if (n == 0) return;
    const double spacing = 1.0 / static_cast<double>(n);
    double cumulative = particles[0].weight;
    std::size_t i = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double point = (offset + static_cast<double>(k)) * spacing;
        while (point > cumulative && i + 1 < n) cumulative += particles[++i].weight;
        ancestors[k] = static_cast<std::uint32_t>(i);
    }
}

void applyAncestors(std::vector<Particle>& particles, const std::vector<std::uint32_t>& ancestors,
                    std::vector<Particle>& scratch) {
    scratch.resize(ancestors.size());
    const double w = ancestors.empty() ? 0.0 : 1.0 / static_cast<double>(ancestors.size());
    for (std::size_t k = 0; k < ancestors.size(); ++k) {
        scratch[k] = particles[ancestors[k]];
        scratch[k].weight = w;
    }
    particles.swap(scratch);
}

}  // namespace libfloor::rt
