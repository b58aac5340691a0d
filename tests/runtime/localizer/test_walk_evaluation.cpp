// SPDX-License-Identifier: Apache-2.0
// Scoring many walks on hand-made tracks whose figures are known: the IPIN score, the time to
// first fix, the time lost, figures pooled over walks, and dead reckoning pooled over walks.
#include <libfloor_rt/evaluation/pdr_evaluation.hpp>
#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/evaluation/walk_evaluation.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace libfloor::rt {
namespace {

PointError point(std::int64_t tMs, double errorM, std::optional<int> floorDifference) {
    PointError p;
    p.tMs = tMs;
    p.errorM = errorM;
    if (floorDifference) {
        p.floorKnown = true;
        p.floorHit = *floorDifference == 0;
        p.floorDifference = *floorDifference;
    }
    return p;
}

TEST(TrackScores, IpinScoreAddsFifteenMetresPerFloorBeforeTheSeventyFifthPercentile) {
    const std::vector<PointError> points{point(0, 1.0, 0), point(1, 2.0, 0), point(2, 3.0, 0), point(3, 4.0, 1)};
    // Scores 1, 2, 3, 19: p75 at rank 2.25 = 3 + 0.25 · 16.
    EXPECT_DOUBLE_EQ(ipinScore(points), 7.0);
    EXPECT_DOUBLE_EQ(ipinScore(points, 0.0), 3.25);
    EXPECT_DOUBLE_EQ(ipinScore({}), 0.0);
}

TEST(TrackScores, EvaluateTrackGivesTheFloorDifferenceAndTheIpinScore) {
    const std::vector<TrackPoint> track{{0, 0.0, 0.0, 2, false}};
    const std::vector<TruthPoint> truth{{100, 3.0, 4.0, 0}, {200, 0.0, 1.0, std::nullopt}};
    const TrackEvaluation ev = evaluateTrack(track, truth);
    ASSERT_EQ(ev.points.size(), 2u);
    EXPECT_EQ(ev.points[0].floorDifference, 2);
    EXPECT_EQ(ev.points[1].floorDifference, 0);  // floor unknown: no penalty
    // Scores 5 + 30 = 35 and 1: p75 = 1 + 0.75 · 34.
    EXPECT_DOUBLE_EQ(ev.ipinScoreM, 26.5);
}

TEST(TrackScores, PointsBeforeTheFirstFixAreCountedNotScored) {
    // An unknown start guesses until its first scan: the 40 m guess at 100 ms is not scored.
    std::vector<TrackPoint> track{{0, 40.0, 0.0, 0, false}, {500, 3.0, 4.0, 0, false}};
    track[0].fixed = false;
    const std::vector<TruthPoint> truth{{100, 0.0, 0.0, 0}, {600, 0.0, 0.0, 0}, {700, 0.0, 0.0, 0}};
    const TrackEvaluation ev = evaluateTrack(track, truth);
    EXPECT_EQ(ev.pointsBeforeFix, 1u);
    ASSERT_EQ(ev.points.size(), 2u);
    EXPECT_EQ(ev.points[0].tMs, 600);
    EXPECT_DOUBLE_EQ(ev.medianM, 5.0);
    WalkScore walk;
    walk.evaluation = ev;
    const PooledScore pooled = poolWalkScores(std::vector<WalkScore>{walk, walk});
    EXPECT_EQ(pooled.pointsBeforeFix, 2u);
    EXPECT_EQ(pooled.errors.points, 4u);
}

TEST(TrackScores, TimeToFirstFixIsTheFirstPointWithinFiveMetresOnTheRightFloor) {
    const std::vector<PointError> points{point(1000, 8.0, 0), point(2000, 3.0, 1), point(3000, 4.9, 0), point(4000, 1.0, 0)};
    ASSERT_TRUE(timeToFirstFixMs(points, 500).has_value());
    EXPECT_EQ(*timeToFirstFixMs(points, 500), 2500);  // the 3 m point is on the wrong floor
    // A point without a known floor needs only the distance.
    const std::vector<PointError> noFloor{point(1500, 6.0, std::nullopt), point(1800, 5.0, std::nullopt)};
    EXPECT_EQ(timeToFirstFixMs(noFloor, 0), 1800);
    const std::vector<PointError> never{point(1000, 5.5, 0), point(2000, 2.0, 1)};
    EXPECT_FALSE(timeToFirstFixMs(never, 0).has_value());
}

TEST(TrackScores, TimeLostCountsEachLostEstimateUntilTheNextUpdate) {
    const std::vector<TrackPoint> track{
        {0, 0, 0, 0, true}, {1000, 0, 0, 0, false}, {3000, 0, 0, 0, true}, {4000, 0, 0, 0, true}};
    EXPECT_EQ(lostTimeMs(track), 2000);  // the last estimate ends the track
    const std::vector<TruthPoint> truth{{500, 0, 0, 0}, {3500, 0, 0, 0}};
    const WalkScore s = scoreWalk(track, truth, -1000, 5000);
    EXPECT_EQ(s.durationMs, 6000);
    EXPECT_EQ(s.trackMs, 4000);
    EXPECT_DOUBLE_EQ(s.lostTimeShare(), 0.5);
    ASSERT_TRUE(s.timeToFirstFixMs.has_value());
    EXPECT_EQ(*s.timeToFirstFixMs, 1500);  // from the log's first event, not the first update
}

WalkScore walkWith(std::vector<double> errors, std::int64_t durationMs, std::optional<std::int64_t> firstFixMs,
                   std::int64_t lostMs = 0, std::int64_t trackMs = 0) {
    WalkScore s;
    s.durationMs = durationMs;
    for (std::size_t i = 0; i < errors.size(); ++i) s.evaluation.points.push_back(point(static_cast<std::int64_t>(i), errors[i], i == 0 ? 1 : 0));
    s.timeToFirstFixMs = firstFixMs;
    s.lostMs = lostMs;
    s.trackMs = trackMs;
    return s;
}

TEST(PooledScores, QuantilesOverEveryPointAndFirstFixAsAMedianOverWalks) {
    const std::vector<WalkScore> walks{walkWith({1.0, 2.0, 3.0}, 30000, 2000, 1000, 20000), walkWith({10.0}, 60000, std::nullopt, 0, 60000),
                                       walkWith({}, 90000, std::nullopt), walkWith({0.5, 4.0}, 40000, 4000, 3000, 20000)};
    const PooledScore p = poolWalkScores(walks);
    EXPECT_EQ(p.walks, 3u);  // the walk without scored points is left out
    EXPECT_EQ(p.errors.points, 6u);
    // Pooled points 0.5 1 2 3 4 10 (not the median of the walks' medians, 2).
    EXPECT_DOUBLE_EQ(p.errors.medianM, 2.5);
    EXPECT_DOUBLE_EQ(p.errors.p75M, 3.75);
    EXPECT_DOUBLE_EQ(p.errors.p90M, 7.0);
    EXPECT_DOUBLE_EQ(p.errors.meanM, 20.5 / 6.0);
    EXPECT_DOUBLE_EQ(p.errors.maxM, 10.0);
    EXPECT_DOUBLE_EQ(p.errors.floorHitRate, 3.0 / 6.0);
    // First fix 2 s, never (its 60 s duration), 4 s.
    EXPECT_DOUBLE_EQ(p.medianTimeToFirstFixS, 4.0);
    EXPECT_EQ(p.walksWithoutFix, 1u);
    EXPECT_DOUBLE_EQ(p.lostTimeShare, 4000.0 / 100000.0);
}

TEST(PooledScores, NoWalksGiveZeroes) {
    const PooledScore p = poolWalkScores({});
    EXPECT_EQ(p.walks, 0u);
    EXPECT_EQ(p.errors.points, 0u);
    EXPECT_DOUBLE_EQ(p.medianTimeToFirstFixS, 0.0);
}

TEST(PooledDeadReckoning, DriftPerHundredMetresAndMediansOverValidWalks) {
    EXPECT_DOUBLE_EQ(perHundredMetres(5.0, 200.0), 2.5);
    EXPECT_DOUBLE_EQ(perHundredMetres(5.0, 0.0), 0.0);
    const auto walk = [](double path, double finalError, double meanError, double lengthError, double heading) {
        PdrEvaluation e;
        e.valid = true;
        e.truthPathLengthM = path;
        e.finalPositionErrorM = finalError;
        e.meanPositionErrorM = meanError;
        e.pathLengthErrorPercent = lengthError;
        e.medianAbsHeadingErrorRad = heading;
        return e;
    };
    std::vector<PdrEvaluation> walks{walk(100.0, 4.0, 2.0, 10.0, 0.1), walk(50.0, 4.0, 1.0, -5.0, 0.3), walk(200.0, 2.0, 2.0, 2.0, 0.2)};
    walks.push_back(PdrEvaluation{});  // invalid: left out
    const PooledPdrEvaluation p = poolPdrEvaluations(walks);
    EXPECT_EQ(p.walks, 3u);
    EXPECT_DOUBLE_EQ(p.finalErrorPer100M, 4.0);  // 4, 8, 1
    EXPECT_DOUBLE_EQ(p.meanErrorPer100M, 2.0);   // 2, 2, 1
    EXPECT_DOUBLE_EQ(p.pathLengthErrorPercent, 2.0);
    EXPECT_DOUBLE_EQ(p.medianAbsHeadingErrorRad, 0.2);
}

}  // namespace
}  // namespace libfloor::rt
