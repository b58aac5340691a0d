// SPDX-License-Identifier: Apache-2.0
#pragma once

// Forward filtering, backward smoothing of the marginals (FFBSm; Doucet, Godsill & Andrieu 2000,
// after Kitagawa 1996). Once a particle filter has run over a whole log, the weight of its
// particle i at step t given every observation up to the last step T is
//
//     w_{t|T}^i = Σ_j w_{t+1|T}^j · w_t^i f(x_{t+1}^j | x_t^i) / ν_j,    ν_j = Σ_k w_t^k f(x_{t+1}^j | x_t^k),
//
// backwards from w_{T|T} = w_T. The inner ratio is the probability that later particle j came
// from earlier particle i; it sums to 1 over i. Generic over the state and the transition
// density f, so that the linear-Gaussian toy of the tests (where the Rauch-Tung-Striebel smoother
// gives the exact answer) and the filter on the navigation mesh run the same code.
//
// Cost: one density per pair of particles of consecutive steps, O(T · M²) evaluations; the pairs
// with a non-zero density are kept for the current step only (memory O(non-zero pairs)).
//
// A later particle that no earlier one can have moved to (f = 0 for every k: a particle the
// lost-track recovery re-drew, a move the density does not cover) carries no weight back, and
// the rest is renormalized. When no smoothed weight at t + 1 has an ancestor, or step t + 1 does
// not follow step t (the filter was restarted), the recursion starts again at t from the
// filter's own weights.
//
// Deterministic for any thread count: the densities are computed in parallel per later
// particle, each chunk writing only its own entries; the sums run in index order on one thread.

#include <libfloor_rt/localizer/parallel_runner.hpp>
#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <span>
#include <vector>

namespace libfloor::rt {

// One step of the forward pass as the filter left it. State has a `weight` member: the filter's
// weight after the step's observations (any scale; normalized here).
template <typename State>
struct FilteredStep {
    std::span<const State> states;
    bool followsPrevious = true;  // false: no transition leads here from the step before
};

struct BackwardSmoothingStats {
    std::size_t steps = 0;
    std::size_t restarts = 0;          // steps before the last where the filter's own weights were used
    std::uint64_t pairsEvaluated = 0;  // densities computed
    std::uint64_t pairsLinked = 0;     // of them non-zero
    double orphanedWeight = 0.0;       // smoothed weight without any ancestor, summed over the steps
    std::size_t peakBytes = 0;         // the backward pass's own buffers at their largest
};

namespace detail {

template <typename State>
void normalizedWeights(std::span<const State> states, std::vector<double>& out) {
    out.resize(states.size());
    double total = 0.0;
    for (std::size_t i = 0; i < states.size(); ++i) {
        out[i] = static_cast<double>(states[i].weight);
        if (!(out[i] > 0.0) || !std::isfinite(out[i])) out[i] = 0.0;
        total += out[i];
    }
    if (total > 0.0) {
        for (double& w : out) w /= total;
    } else if (!out.empty()) {
        for (double& w : out) w = 1.0 / static_cast<double>(out.size());  // no information: uniform
    }
}

}  // namespace detail

// stepAt(t) -> FilteredStep<State> for t in [0, stepCount); its span must stay valid during the call.
// densityTowards(t, to) -> a callable d with d(from) = log f(to at step t + 1 | from at step t),
// −infinity where impossible (so what depends on the later state alone is computed once per
// later particle, not once per pair); called concurrently.
// onSmoothed(t, std::span<const double> weights, bool fromFilter), for t = stepCount − 1 down to 0;
// the weights sum to 1; fromFilter: the filter's own weights (the last step and every restart).
template <typename State, typename StepAt, typename DensityTowards, typename OnSmoothed>
BackwardSmoothingStats smoothMarginalsBackward(std::size_t stepCount, const StepAt& stepAt, const DensityTowards& densityTowards,
                                               const OnSmoothed& onSmoothed, ParallelRunner& runner) {
    BackwardSmoothingStats stats;
    stats.steps = stepCount;
    if (stepCount == 0) return stats;

    constexpr std::size_t kBlock = 16;
    struct Link {
        std::uint32_t from = 0;
        double share = 0.0;  // first the log density, then w_t^from · f / ν
    };
    std::vector<std::vector<Link>> links;  // per later particle
    std::vector<double> later, filtered, smoothed;
    std::vector<std::uint64_t> evaluated;  // densities computed per later particle

    FilteredStep<State> next = stepAt(stepCount - 1);
    detail::normalizedWeights(next.states, later);
    onSmoothed(stepCount - 1, std::span<const double>(later), true);

    for (std::size_t t = stepCount - 1; t-- > 0;) {
        const FilteredStep<State> step = stepAt(t);
        detail::normalizedWeights(step.states, filtered);
        bool restart = !next.followsPrevious || step.states.empty();
        if (!restart) {
            links.resize(next.states.size());
            evaluated.resize(next.states.size());
            // Later particles in blocks handed out one by one: their costs differ widely (a
            // particle without smoothed weight costs nothing), so fixed halves would leave a
            // worker idle. Which worker takes a block does not change what is written.
            const std::size_t count = next.states.size(), blocks = (count + kBlock - 1) / kBlock;
            std::atomic<std::size_t> nextBlock{0};
            std::atomic<bool> outOfMemory{false};
            const auto linkBack = [&](std::size_t j) {
                std::vector<Link>& out = links[j];
                out.clear();
                evaluated[j] = 0;
                if (!(later[j] > 0.0)) return;
                const auto logDensity = densityTowards(t, next.states[j]);
                double best = -std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < step.states.size(); ++i) {
                    if (!(filtered[i] > 0.0)) continue;
                    ++evaluated[j];
                    const double l = logDensity(step.states[i]);
                    if (!(l > -std::numeric_limits<double>::infinity())) continue;
                    out.push_back({static_cast<std::uint32_t>(i), l});
                    if (l > best) best = l;
                }
                // Shifted by the largest log density, so that ν cannot underflow.
                double nu = 0.0;
                for (Link& link : out) {
                    link.share = filtered[link.from] * portable::exp(link.share - best);
                    nu += link.share;
                }
                if (!(nu > 0.0) || !std::isfinite(nu)) {
                    out.clear();
                    return;
                }
                for (Link& link : out) link.share /= nu;
            };
            runner.run(runner.threadCount(), [&](std::size_t, std::size_t) {
                try {
                    for (std::size_t b = nextBlock.fetch_add(1); b < blocks; b = nextBlock.fetch_add(1))
                        for (std::size_t j = b * kBlock; j < std::min(count, (b + 1) * kBlock); ++j) linkBack(j);
                } catch (const std::bad_alloc&) {  // the only exception here; raised again on the calling thread
                    outOfMemory = true;
                    nextBlock = blocks;
                }
            }, 1);
            if (outOfMemory) throw std::bad_alloc();

            std::size_t bytes = 0;
            smoothed.assign(step.states.size(), 0.0);
            double linked = 0.0;
            for (std::size_t j = 0; j < links.size(); ++j) {
                bytes += links[j].capacity() * sizeof(Link);
                stats.pairsEvaluated += evaluated[j];
                if (links[j].empty()) {
                    stats.orphanedWeight += later[j];
                    continue;
                }
                stats.pairsLinked += links[j].size();
                linked += later[j];
                for (const Link& link : links[j]) smoothed[link.from] += later[j] * link.share;
            }
            bytes += links.capacity() * sizeof(std::vector<Link>) + evaluated.capacity() * sizeof(std::uint64_t) +
                     (later.capacity() + filtered.capacity() + smoothed.capacity()) * sizeof(double);
            if (bytes > stats.peakBytes) stats.peakBytes = bytes;
            if (linked > 0.0) {
                for (double& w : smoothed) w /= linked;
            } else {
                restart = true;
            }
        }
        if (restart) {
            smoothed = filtered;
            ++stats.restarts;
        }
        onSmoothed(t, std::span<const double>(smoothed), restart);
        later.swap(smoothed);
        next = step;
    }
    return stats;
}

}  // namespace libfloor::rt
