// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scoring many recorded walks: each walk's track against its ground truth (evaluateTrack), with
// the walk-level figures (time to first fix, time lost), and the figures pooled over the walks:
// quantiles over every scored point of every walk, the time to first fix as a median over the
// walks, the time lost as a share of the summed track time.

#include <libfloor_rt/evaluation/track_evaluation.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace libfloor::rt {

struct WalkScore {
    std::int64_t durationMs = 0;  // the log's first event to its last
    TrackEvaluation evaluation;
    // See timeToFirstFixMs(); none: the walk never got within the radius on the right floor.
    std::optional<std::int64_t> timeToFirstFixMs;
    std::int64_t trackMs = 0;     // the track's first update to its last
    std::int64_t lostMs = 0;      // lostTimeMs() of the track

    bool scored() const noexcept { return !evaluation.points.empty(); }
    // The time to first fix as it is pooled: a walk that never got there counts as its duration.
    std::int64_t firstFixOrDurationMs() const noexcept { return timeToFirstFixMs.value_or(durationMs); }
    double lostTimeShare() const noexcept {
        return trackMs > 0 ? static_cast<double>(lostMs) / static_cast<double>(trackMs) : 0.0;
    }
};

// `track` ascending in time; `logStartMs`/`logEndMs` the times of the log's first and last event.
WalkScore scoreWalk(std::span<const TrackPoint> track, std::span<const TruthPoint> truth, std::int64_t logStartMs,
                    std::int64_t logEndMs);

struct PooledScore {
    std::size_t walks = 0;              // walks with at least one scored point; the others are left out
    ErrorFigures errors;                // over every scored point of those walks
    std::size_t pointsBeforeFix = 0;    // truth points left unscored: no fix yet (TrackEvaluation)
    double medianTimeToFirstFixS = 0.0; // median over the walks of firstFixOrDurationMs()
    std::size_t walksWithoutFix = 0;    // walks that never got within the radius (counted as their duration)
    double lostTimeShare = 0.0;         // Σ lostMs / Σ trackMs over the walks
};

PooledScore poolWalkScores(std::span<const WalkScore> walks);

}  // namespace libfloor::rt
