// SPDX-License-Identifier: GPL-3.0-or-later
// Simulated walks on the office and museum samples (the walk simulator on their compiled
// bundles, in the simulator's own radio world: not the bundle's fitted models), localized from
// an unknown start on an unknown floor over three seeds; the office walk goes up by the stairs
// and back down by the elevator. The bounds are the figures of docs/localizer.md "Measured".
#include "localizer_replay_helpers.hpp"
#include "sample_bundles.hpp"

#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace libfloor::rt {
namespace {

// Pooled over seeds 1-3 (walk and world seed alike), as docs/localizer.md prints them: metres
// to 0.01 m, the right floor to 0.1 %, floor changes followed of those counted.
struct MeasuredFigures {
    double medianM, p75M, p90M;
    double floorPercent;
    std::size_t followed, changes;
};
constexpr MeasuredFigures kOffice{3.84, 7.21, 11.62, 88.8, 6, 6};
// The office with a phone reading kPhoneHighDb high: pooled medians with and without the
// online offset estimate (docs/localizer.md), and how close the estimate ends to the offset.
constexpr double kPhoneHighDb = 8.0;
struct PhoneOffsetFigures {
    double minFoundDb, maxFoundDb;  // of the kPhoneHighDb, on every seed (docs: 5.5-6.1 dB; measured 5.47-6.14)
    double withEstimateM, withoutEstimateM;
};
constexpr PhoneOffsetFigures kOfficePhoneHigh{5.45, 6.15, 3.20, 1.72};
constexpr MeasuredFigures kMuseum{8.09, 10.56, 14.05, 71.5, 7, 12};

struct SimulatedRun {
    test::ReplayRun run;
    TrackEvaluation evaluation;
    SimulatedWalk walk;
};

// phoneOffsetDb: the simulated phone reads every access point that much high; estimateOffset:
// whether the localizer estimates that offset online.
SimulatedRun simulateAndLocalize(const test::SampleBundle& sample, std::uint64_t seed, std::size_t particles,
                                 double phoneOffsetDb = 0.0, bool estimateOffset = true) {
    SimulatedRun out;
    SimulationOptions options;
    options.seed = seed;
    options.wifi.phoneOffsetDb = phoneOffsetDb;
    BundleSimulation sim = simulateWalk(sample.bundle, options);
    EXPECT_TRUE(sim.ok) << sim.error;
    out.walk = std::move(sim.walk);
    LocalizerConfig config;
    config.particleCount = particles;
    config.seed = seed;
    config.threads = 2;
    config.estimateRssiOffset = estimateOffset;
    out.run = test::replayLog(sample.map, out.walk.log, config);
    std::vector<TruthPoint> truth;
    for (const TruthSample& t : out.walk.truth)
        truth.push_back({static_cast<std::int64_t>(std::llround(t.tS * 1000.0)), t.x, t.y, t.floor});
    out.evaluation = evaluateTrack(out.run.track, truth);
    return out;
}

struct Pooled {
    std::vector<double> errors;
    std::size_t floorKnown = 0, floorHits = 0;
    std::size_t changes = 0, followed = 0;  // floor changes of the truth, and those the estimate followed
    std::size_t stairChanges = 0, elevatorChanges = 0;
};

// A floor change of the truth is followed when the estimate is on the new floor 15 s later
// (the barometer alone lags 2-3 s, thesis 6.2.5) and the truth is still there.
void countFloorChanges(const SimulatedRun& r, Pooled& pooled) {
    const auto& truth = r.walk.truth;
    for (std::size_t i = 1; i < truth.size(); ++i) {
        if (truth[i].floor == truth[i - 1].floor) continue;
        const double checkAt = truth[i].tS + 15.0;
        std::size_t j = i;
        while (j < truth.size() && truth[j].tS < checkAt) ++j;
        if (j >= truth.size() || truth[j].floor != truth[i].floor) continue;
        bool elevator = false;
        for (std::size_t k = i > 40 ? i - 40 : 0; k <= i; ++k) elevator = elevator || truth[k].motion == SimMotion::Elevator;
        (elevator ? pooled.elevatorChanges : pooled.stairChanges)++;
        ++pooled.changes;
        const auto tMs = static_cast<std::int64_t>(std::llround(truth[j].tS * 1000.0));
        const auto at = std::upper_bound(r.run.track.begin(), r.run.track.end(), tMs,
                                         [](std::int64_t t, const TrackPoint& p) { return t < p.tMs; });
        if (at != r.run.track.begin() && (at - 1)->floor == truth[j].floor) ++pooled.followed;
    }
}

Pooled localizeSeeds(const std::string& sampleName) {
    Pooled pooled;
    const test::SampleBundle& sample = test::sampleBundle(sampleName);
    EXPECT_TRUE(sample.error.empty()) << sample.error;
    if (!sample.error.empty()) return pooled;
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const SimulatedRun r = simulateAndLocalize(sample, seed, 5000);
        const TrackEvaluation& ev = r.evaluation;
        std::printf("%s seed %llu: %.0f s walk, %zu updates, %zu truth points: median %.2f m, p75 %.2f m, p90 %.2f m, "
                    "floor %.1f %%, lost %.1f %%, elevator rides %zu\n",
                    sampleName.c_str(), static_cast<unsigned long long>(seed), r.walk.durationS, r.run.updates,
                    ev.points.size(), ev.medianM, ev.p75M, ev.p90M, 100.0 * ev.floorHitRate, 100.0 * ev.lostShare,
                    r.run.elevatorRides);
        EXPECT_GT(ev.points.size(), 50u);
        for (const PointError& p : ev.points) {
            pooled.errors.push_back(p.errorM);
            pooled.floorKnown += p.floorKnown;
            pooled.floorHits += p.floorHit;
        }
        countFloorChanges(r, pooled);
    }
    std::printf("%s pooled over 3 seeds: median %.2f m, p75 %.2f m, p90 %.2f m, floor %.1f %%; floor changes followed %zu of %zu "
                "(%zu by stairs, %zu by elevator)\n",
                sampleName.c_str(), quantile(pooled.errors, 0.5), quantile(pooled.errors, 0.75), quantile(pooled.errors, 0.9),
                100.0 * static_cast<double>(pooled.floorHits) / static_cast<double>(std::max<std::size_t>(1, pooled.floorKnown)),
                pooled.followed, pooled.changes, pooled.stairChanges, pooled.elevatorChanges);
    return pooled;
}

double floorRate(const Pooled& p) {
    return static_cast<double>(p.floorHits) / static_cast<double>(std::max<std::size_t>(1, p.floorKnown));
}

double rounded(double v, double step) { return std::round(v / step) * step; }

// The measured figures, rounded as the docs print them, are no worse than the docs'.
void expectTheDocumentedFigures(const Pooled& p, const MeasuredFigures& documented) {
    EXPECT_LE(rounded(quantile(p.errors, 0.5), 0.01), documented.medianM + 1e-9);
    EXPECT_LE(rounded(quantile(p.errors, 0.75), 0.01), documented.p75M + 1e-9);
    EXPECT_LE(rounded(quantile(p.errors, 0.9), 0.01), documented.p90M + 1e-9);
    EXPECT_GE(rounded(100.0 * floorRate(p), 0.1), documented.floorPercent - 1e-9);
    EXPECT_EQ(p.changes, documented.changes);
    EXPECT_GE(p.followed, documented.followed);
}

TEST(LocalizerSimulated, OfficeFromAnUnknownStartFollowingStairsAndElevator) {
    const Pooled p = localizeSeeds("office");
    EXPECT_GT(p.stairChanges, 0u);
    EXPECT_GT(p.elevatorChanges, 0u);
    expectTheDocumentedFigures(p, kOffice);
}

// A phone that reads 8 dB high. The simulator's radio world is not the bundle's map, so the
// offset the localizer should find is not known; but it must find more for the same walk read
// by that phone than by one without offset: between minFoundDb and maxFoundDb of the 8 dB (part
// of the offset goes into where the cloud is: readings that are too strong also fit places
// nearer the access points). The pooled medians of the high phone with and without the estimate are those of
// docs/localizer.md.
TEST(LocalizerSimulated, OfficeWithAPhoneThatReadsHigh) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    std::vector<double> estimated, ignored;
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const SimulatedRun plain = simulateAndLocalize(sample, seed, 5000, 0.0, true);
        const SimulatedRun high = simulateAndLocalize(sample, seed, 5000, kPhoneHighDb, true);
        const SimulatedRun ignoring = simulateAndLocalize(sample, seed, 5000, kPhoneHighDb, false);
        std::printf("office seed %llu: estimated offset %.2f dB (phone +0 dB), %.2f dB (phone %+.0f dB); the high phone's median "
                    "%.2f m, without the estimate %.2f m\n",
                    static_cast<unsigned long long>(seed), plain.run.rssiOffsetDb, high.run.rssiOffsetDb, kPhoneHighDb,
                    high.evaluation.medianM, ignoring.evaluation.medianM);
        const double found = high.run.rssiOffsetDb - plain.run.rssiOffsetDb;
        EXPECT_GE(found, kOfficePhoneHigh.minFoundDb) << "seed " << seed;
        EXPECT_LE(found, kOfficePhoneHigh.maxFoundDb) << "seed " << seed;
        EXPECT_EQ(ignoring.run.rssiOffsetDb, 0.0);
        for (const PointError& p : high.evaluation.points) estimated.push_back(p.errorM);
        for (const PointError& p : ignoring.evaluation.points) ignored.push_back(p.errorM);
    }
    std::printf("office, phone %+.0f dB, pooled over 3 seeds: median %.2f m, p90 %.2f m with the offset estimate; %.2f m, %.2f m without\n",
                kPhoneHighDb, quantile(estimated, 0.5), quantile(estimated, 0.9), quantile(ignored, 0.5), quantile(ignored, 0.9));
    EXPECT_LE(rounded(quantile(estimated, 0.5), 0.01), kOfficePhoneHigh.withEstimateM + 1e-9);
    EXPECT_LE(rounded(quantile(ignored, 0.5), 0.01), kOfficePhoneHigh.withoutEstimateM + 1e-9);
}

TEST(LocalizerSimulated, MuseumFromAnUnknownStart) {
    const Pooled p = localizeSeeds("museum");
    expectTheDocumentedFigures(p, kMuseum);
}

}  // namespace
}  // namespace libfloor::rt
