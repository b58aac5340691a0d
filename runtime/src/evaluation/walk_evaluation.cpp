// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/evaluation/walk_evaluation.hpp>

#include <vector>

namespace libfloor::rt {

WalkScore scoreWalk(std::span<const TrackPoint> track, std::span<const TruthPoint> truth, std::int64_t logStartMs,
                    std::int64_t logEndMs) {
    WalkScore s;
    s.durationMs = logEndMs - logStartMs;
    s.evaluation = evaluateTrack(track, truth);
    s.timeToFirstFixMs = timeToFirstFixMs(s.evaluation.points, logStartMs);
    if (!track.empty()) s.trackMs = track.back().tMs - track.front().tMs;
    s.lostMs = lostTimeMs(track);
    return s;
}

PooledScore poolWalkScores(std::span<const WalkScore> walks) {
    PooledScore pooled;
    std::vector<PointError> points;
    std::vector<double> firstFixS;
    std::int64_t lostMs = 0, trackMs = 0;
    for (const WalkScore& w : walks) {
        if (!w.scored()) continue;
        ++pooled.walks;
        points.insert(points.end(), w.evaluation.points.begin(), w.evaluation.points.end());
        pooled.pointsBeforeFix += w.evaluation.pointsBeforeFix;
        firstFixS.push_back(static_cast<double>(w.firstFixOrDurationMs()) / 1000.0);
        pooled.walksWithoutFix += !w.timeToFirstFixMs.has_value();
        lostMs += w.lostMs;
        trackMs += w.trackMs;
    }
    pooled.errors = errorFiguresOf(points);
    pooled.medianTimeToFirstFixS = quantile(std::move(firstFixS), 0.5);
    pooled.lostTimeShare = trackMs > 0 ? static_cast<double>(lostMs) / static_cast<double>(trackMs) : 0.0;
    return pooled;
}

}  // namespace libfloor::rt
