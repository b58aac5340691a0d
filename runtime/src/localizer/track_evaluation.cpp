// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/track_evaluation.hpp>

#include <algorithm>
#include <cmath>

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
    std::vector<double> errors;
    std::size_t floorKnown = 0, floorHits = 0, lost = 0;
    for (const TruthPoint& t : truth) {
        const auto after = std::upper_bound(track.begin(), track.end(), t.tMs,
                                            [](std::int64_t tMs, const TrackPoint& p) { return tMs < p.tMs; });
        if (after == track.begin()) continue;
        const TrackPoint& e = *(after - 1);
        PointError pe;
        pe.tMs = t.tMs;
        pe.errorM = std::hypot(e.x - t.x, e.y - t.y);
        pe.lost = e.lost;
        if (t.floor) {
            pe.floorKnown = true;
            pe.floorHit = e.floor == *t.floor;
            ++floorKnown;
            floorHits += pe.floorHit;
        }
        lost += pe.lost;
        errors.push_back(pe.errorM);
        ev.points.push_back(pe);
    }
    if (errors.empty()) return ev;
    ev.medianM = quantile(errors, 0.5);
    ev.p75M = quantile(errors, 0.75);
    ev.p90M = quantile(errors, 0.9);
    double sum = 0.0;
    for (const double e : errors) sum += e;
    ev.meanM = sum / static_cast<double>(errors.size());
    ev.maxM = *std::max_element(errors.begin(), errors.end());
    ev.floorHitRate = floorKnown ? static_cast<double>(floorHits) / static_cast<double>(floorKnown) : 0.0;
    ev.lostShare = static_cast<double>(lost) / static_cast<double>(errors.size());
    return ev;
}

}  // namespace libfloor::rt
