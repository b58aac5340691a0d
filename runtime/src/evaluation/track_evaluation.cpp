// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/evaluation/track_evaluation.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace libfloor::rt {

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (at - static_cast<double>(lo));
}

TrackEvaluation evaluateTrack(std::span<const TrackPoint> track, std::span<const TruthPoint> truth) {
    TrackEvaluation ev;
    if (track.empty()) return ev;
    for (const TruthPoint& t : truth) {
        const auto after = std::upper_bound(track.begin(), track.end(), t.tMs,
                                            [](std::int64_t tMs, const TrackPoint& p) { return tMs < p.tMs; });
        if (after == track.begin()) continue;
        const TrackPoint& e = *(after - 1);
        if (!e.fixed) {
            ++ev.pointsBeforeFix;
            continue;
        }
        PointError pe;
        pe.tMs = t.tMs;
        pe.errorM = portable::hypot(e.x - t.x, e.y - t.y);
        pe.lost = e.lost;
        if (t.floor) {
            pe.floorKnown = true;
            pe.floorHit = e.floor == *t.floor;
            pe.floorDifference = std::abs(e.floor - *t.floor);
        }
        ev.points.push_back(pe);
    }
    const ErrorFigures f = errorFiguresOf(ev.points);
    ev.medianM = f.medianM;
    ev.p75M = f.p75M;
    ev.p90M = f.p90M;
    ev.meanM = f.meanM;
    ev.maxM = f.maxM;
    ev.floorHitRate = f.floorHitRate;
    ev.lostShare = f.lostShare;
    ev.ipinScoreM = f.ipinScoreM;
    return ev;
}

ErrorFigures errorFiguresOf(std::span<const PointError> points) {
    ErrorFigures f;
    f.points = points.size();
    if (points.empty()) return f;
    std::vector<double> errors;
    errors.reserve(points.size());
    std::size_t floorHits = 0, lost = 0;
    double sum = 0.0;
    for (const PointError& p : points) {
        errors.push_back(p.errorM);
        sum += p.errorM;
        f.maxM = std::max(f.maxM, p.errorM);
        f.floorKnown += p.floorKnown;
        floorHits += p.floorKnown && p.floorHit;
        lost += p.lost;
    }
    f.medianM = quantile(errors, 0.5);
    f.p75M = quantile(errors, 0.75);
    f.p90M = quantile(errors, 0.9);
    f.meanM = sum / static_cast<double>(points.size());
    f.floorHitRate = f.floorKnown ? static_cast<double>(floorHits) / static_cast<double>(f.floorKnown) : 0.0;
    f.ipinScoreM = ipinScore(points);
    f.lostShare = static_cast<double>(lost) / static_cast<double>(points.size());
    return f;
}

double ipinScore(std::span<const PointError> points, double floorPenaltyM) {
    std::vector<double> scores;
    scores.reserve(points.size());
    for (const PointError& p : points) scores.push_back(p.errorM + floorPenaltyM * static_cast<double>(p.floorDifference));
    return quantile(std::move(scores), 0.75);
}

std::optional<std::int64_t> timeToFirstFixMs(std::span<const PointError> points, std::int64_t startMs, double radiusM) {
    for (const PointError& p : points)
        if (p.errorM <= radiusM && (!p.floorKnown || p.floorHit)) return p.tMs - startMs;
    return std::nullopt;
}

std::int64_t lostTimeMs(std::span<const TrackPoint> track) {
    std::int64_t lost = 0;
    for (std::size_t i = 0; i + 1 < track.size(); ++i)
        if (track[i].lost) lost += track[i + 1].tMs - track[i].tMs;
    return lost;
}

}  // namespace libfloor::rt
