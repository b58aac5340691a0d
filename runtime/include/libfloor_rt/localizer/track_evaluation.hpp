// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scoring an estimated track against ground truth: at every ground-truth time the estimate in
// force then (the newest update at or before it) is compared with the true position. The
// figures are those of the thesis's Chapter 6 and the competitions: median, 75th and 90th
// percentile of the horizontal error, the share of points on the right floor, and the share of
// the time the filter considered itself lost.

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
    bool lost = false;
};

struct TrackEvaluation {
    std::vector<PointError> points;  // one per truth point at or after the first estimate
    double medianM = 0.0;
    double p75M = 0.0;
    double p90M = 0.0;
    double meanM = 0.0;
    double maxM = 0.0;
    double floorHitRate = 0.0;  // over the points with a known floor
    double lostShare = 0.0;     // of the scored points
};

// `track` ascending in time. Truth points before the first estimate are not scored.
TrackEvaluation evaluateTrack(std::span<const TrackPoint> track, std::span<const TruthPoint> truth);

// The q-quantile (0..1) of the values by linear interpolation; 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace libfloor::rt
