// SPDX-License-Identifier: Apache-2.0
#pragma once

// Weight bookkeeping and resampling (thesis 4.5.2): normalization, the effective sample size
// N_eff ≈ 1 / Σ w² (4.75), and systematic resampling (a comb of N equally spaced points over
// the cumulative weights, one pass, L8648), applied only when N_eff falls below a share of N.

#include <libfloor_rt/localizer/particle.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace libfloor::rt {

// Scales the weights to sum 1; returns the sum before (0: every weight was zero, left as is).
double normalizeWeights(std::span<Particle> particles) noexcept;

double effectiveSampleSize(std::span<const Particle> particles) noexcept;

// The ancestor index of every new particle for a comb starting at `offset` in [0, 1): ascending,
// particle i taken about w_i · N times.
void systematicAncestors(std::span<const Particle> particles, double offset, std::vector<std::uint32_t>& ancestors);

// Replaces the set by the ancestors' copies with weight 1/N.
void applyAncestors(std::vector<Particle>& particles, const std::vector<std::uint32_t>& ancestors,
                    std::vector<Particle>& scratch);

}  // namespace libfloor::rt
