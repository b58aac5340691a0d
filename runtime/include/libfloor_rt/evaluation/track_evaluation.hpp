// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scoring an estimated track against ground truth: at every ground-truth time the estimate in
// force then (the newest update at or before it) is compared with the true position. The
// figures are those of the thesis's Chapter 6 and the competitions: median, 75th and 90th
// percentile of the horizontal error, the share of points on the right floor, and the share of
// the time the filter considered itself lost; and the IPIN/ILC competitions' score.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace libfloor::rt {

struct TrackPoint {
    std::int64_t tMs = 0;
    double x = 0.0;
    double y = 0.0;
    int floor = 0;
    bool lost = false;
    bool fixed = true;  // PositionEstimate::fixed: false while an unknown start is still a guess
};

struct TruthPoint {
    std::int64_t tMs = 0;
    double x = 0.0;
    double y = 0.0;
    std::optional<int> floor;  // bundle floor index; none: not scored for the floor
};

struct PointError {
    std::int64_t tMs = 0;
    double errorM = 0.0;  // horizontal
    bool floorKnown = false;
    bool floorHit = false;
    int floorDifference = 0;  // |estimated − true floor index|; 0 when the floor is not known
    bool lost = false;
};

// The figures of a set of scored points (one track, or the points of many walks pooled).
struct ErrorFigures {
    std::size_t points = 0;
    double medianM = 0.0;
    double p75M = 0.0;
    double p90M = 0.0;
    double meanM = 0.0;
    double maxM = 0.0;
    std::size_t floorKnown = 0;  // points with a known true floor
    double floorHitRate = 0.0;   // over those
    double ipinScoreM = 0.0;     // see ipinScore()
    double lostShare = 0.0;      // of the points, whose estimate in force was flagged lost
};

struct TrackEvaluation {
    std::vector<PointError> points;  // one per truth point at or after the first fixed estimate
    std::size_t pointsBeforeFix = 0; // truth points whose estimate in force had no fix yet
    double medianM = 0.0;
    double p75M = 0.0;
    double p90M = 0.0;
    double meanM = 0.0;
    double maxM = 0.0;
    double floorHitRate = 0.0;  // over the points with a known floor
    double lostShare = 0.0;     // of the scored points
    double ipinScoreM = 0.0;
};

// `track` ascending in time. Truth points before the first estimate, or whose estimate in force
// has no fix yet (TrackPoint::fixed), are not scored: before its first scan an unknown start has
// no position to give, as a fingerprint lookup has none before its first scan. They are counted
// in pointsBeforeFix; the time to the first fix measures that wait.
TrackEvaluation evaluateTrack(std::span<const TrackPoint> track, std::span<const TruthPoint> truth);

// The q-quantile (0..1) of the values by linear interpolation; 0 for none.
double quantile(std::vector<double> values, double q);

ErrorFigures errorFiguresOf(std::span<const PointError> points);

// The score of the IPIN and ILC competitions: the 75th percentile over the points of the
// horizontal error plus `floorPenaltyM` per floor of difference (15 m in both competitions).
inline constexpr double kIpinFloorPenaltyM = 15.0;
double ipinScore(std::span<const PointError> points, double floorPenaltyM = kIpinFloorPenaltyM);

// Time to first fix: from `startMs` (the log's first event) to the first scored point whose
// estimate was within `radiusM` horizontally and on the right floor (points without a known
// floor need only the distance). None when no point gets there.
inline constexpr double kFirstFixRadiusM = 5.0;
std::optional<std::int64_t> timeToFirstFixMs(std::span<const PointError> points, std::int64_t startMs,
                                             double radiusM = kFirstFixRadiusM);

// Time lost: each estimate is in force from its update to the next one; the time from the first
// update to the last during which the estimate in force carried the lost flag, in ms.
std::int64_t lostTimeMs(std::span<const TrackPoint> track);

}  // namespace libfloor::rt
