// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/evaluation/pdr_evaluation.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>
#include <libfloor_rt/sensors/gps_observation.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

namespace {

struct TruthPoint {
    std::int64_t tMs;
    double x;
    double y;
};

std::vector<TruthPoint> inMetres(const std::vector<GroundTruthEvent>& truth) {
    std::vector<TruthPoint> points;
    points.reserve(truth.size());
    const GeoReference origin = truth.empty() ? GeoReference{} : GeoReference{truth[0].y, truth[0].x, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (const GroundTruthEvent& e : truth) {
        if (!std::isfinite(e.x) || !std::isfinite(e.y)) continue;
        if (e.frame == GroundTruthFrame::Wgs84) {
            const PlanPosition p = toPlan(origin, e.y, e.x, 0.0);
            points.push_back({e.time.tMs, p.x, p.y});
        } else {
            points.push_back({e.time.tMs, e.x, e.y});
        }
    }
    std::stable_sort(points.begin(), points.end(), [](const TruthPoint& a, const TruthPoint& b) { return a.tMs < b.tMs; });
    return points;
}

// The middle value (mean of the two middle ones); 0 for none.
double medianOf(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}

}  // namespace

PdrEvaluation evaluatePdr(const PdrTrack& track, const std::vector<GroundTruthEvent>& truthEvents, double minSegmentM) {
    PdrEvaluation ev;
    const std::vector<TruthPoint> truth = inMetres(truthEvents);
    ev.truthPoints = truth.size();
    if (truth.size() < 2) return ev;

    for (std::size_t i = 1; i < truth.size(); ++i) ev.truthPathLengthM += portable::hypot(truth[i].x - truth[i - 1].x, truth[i].y - truth[i - 1].y);
    const PdrPoint start = pdrPositionAt(track, truth.front().tMs);
    const PdrPoint end = pdrPositionAt(track, truth.back().tMs);
    ev.pdrPathLengthM = end.distanceM - start.distanceM;
    for (std::size_t i = 1; i < track.points.size(); ++i) {  // points[0] is the start, not a step
        const std::int64_t t = track.points[i].tMs;
        if (t > truth.front().tMs && t <= truth.back().tMs) ++ev.stepsInWindow;
    }
    if (ev.truthPathLengthM > 0.0) ev.pathLengthErrorPercent = (ev.pdrPathLengthM - ev.truthPathLengthM) / ev.truthPathLengthM * 100.0;

    // Alignment on the first ground-truth point that is far enough from the start.
    std::size_t k = 1;
    while (k < truth.size() && portable::hypot(truth[k].x - truth[0].x, truth[k].y - truth[0].y) < minSegmentM) ++k;
    if (k == truth.size()) return ev;
    const PdrPoint atK = pdrPositionAt(track, truth[k].tMs);
    if (portable::hypot(atK.x - start.x, atK.y - start.y) < 1e-6) return ev;
    ev.alignmentRotationRad = angleDifference(portable::atan2(atK.y - start.y, atK.x - start.x),
                                              portable::atan2(truth[k].y - truth[0].y, truth[k].x - truth[0].x));
    const double c = portable::cos(ev.alignmentRotationRad);
    const double s = portable::sin(ev.alignmentRotationRad);
    const auto aligned = [&](std::int64_t tMs, double& x, double& y) {
        const PdrPoint p = pdrPositionAt(track, tMs);
        const double dx = p.x - start.x;
        const double dy = p.y - start.y;
        x = truth[0].x + c * dx - s * dy;
        y = truth[0].y + s * dx + c * dy;
    };

    double sumError = 0.0;
    for (const TruthPoint& t : truth) {
        double x = 0.0;
        double y = 0.0;
        aligned(t.tMs, x, y);
        const double e = portable::hypot(x - t.x, y - t.y);
        sumError += e;
        ev.maxPositionErrorM = std::max(ev.maxPositionErrorM, e);
        ev.finalPositionErrorM = e;
    }
    ev.meanPositionErrorM = sumError / static_cast<double>(truth.size());

    // Segments of at least minSegmentM: dense ground truth (a simulator's 2 Hz points) is joined
    // point by point until the segment is long enough; sparse waypoints give one segment each.
    std::vector<double> absErrors;
    for (std::size_t a = 0, b = 1; b < truth.size(); ++b) {
        const double gx = truth[b].x - truth[a].x;
        const double gy = truth[b].y - truth[a].y;
        if (portable::hypot(gx, gy) < minSegmentM) continue;
        double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
        aligned(truth[a].tMs, x0, y0);
        aligned(truth[b].tMs, x1, y1);
        a = b;
        if (portable::hypot(x1 - x0, y1 - y0) < minSegmentM / 2.0) continue;
        const double e = angleDifference(portable::atan2(gy, gx), portable::atan2(y1 - y0, x1 - x0));
        absErrors.push_back(std::abs(e));
        ev.finalHeadingErrorRad = e;
    }
    ev.headingSegments = absErrors.size();
    if (!absErrors.empty()) {
        double sum = 0.0;
        for (double e : absErrors) sum += e;
        ev.meanAbsHeadingErrorRad = sum / static_cast<double>(absErrors.size());
        ev.medianAbsHeadingErrorRad = medianOf(std::move(absErrors));
    }
    ev.valid = true;
    return ev;
}

double perHundredMetres(double errorM, double truthPathLengthM) noexcept {
    return truthPathLengthM > 0.0 ? errorM / truthPathLengthM * 100.0 : 0.0;
}

PooledPdrEvaluation poolPdrEvaluations(std::span<const PdrEvaluation> walks) {
    std::vector<double> finalPer100, meanPer100, lengthError, heading;
    for (const PdrEvaluation& w : walks) {
        if (!w.valid || !(w.truthPathLengthM > 0.0)) continue;
        finalPer100.push_back(perHundredMetres(w.finalPositionErrorM, w.truthPathLengthM));
        meanPer100.push_back(perHundredMetres(w.meanPositionErrorM, w.truthPathLengthM));
        lengthError.push_back(w.pathLengthErrorPercent);
        heading.push_back(w.medianAbsHeadingErrorRad);
    }
    PooledPdrEvaluation pooled;
    pooled.walks = finalPer100.size();
    pooled.finalErrorPer100M = medianOf(std::move(finalPer100));
    pooled.meanErrorPer100M = medianOf(std::move(meanPer100));
    pooled.pathLengthErrorPercent = medianOf(std::move(lengthError));
    pooled.medianAbsHeadingErrorRad = medianOf(std::move(heading));
    return pooled;
}

}  // namespace libfloor::rt
