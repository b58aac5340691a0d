// SPDX-License-Identifier: GPL-3.0-or-later
// The off-line smoother (backward_smoother.hpp) with the localizer on the compiled office and
// museum samples: simulated walks from an unknown start, the smoothed track against the
// real-time one; the same output for any thread count; recording off by default, bounded and
// reported when on.
#include "sample_bundles.hpp"

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace libfloor::rt {
namespace {

// Pooled over seeds 1-3, 5000 particles, 1000 kept per update (docs/localizer.md, "Off-line
// smoothing"), in the simulator's own radio world, measured (real time -> smoothed): office
// median 4.20 -> 3.56 m, p90 11.41 -> 10.14 m, floor 88.7 -> 95.1 %; museum median 8.09 -> 8.59 m,
// p90 13.94 -> 12.90 m, floor 71.5 -> 72.7 %. The bounds are the docs' claims: on the office the
// median no worse than the real-time track's, on the museum the p90, and these figures.
constexpr double kOfficeSmoothedMedianM = 3.56;
constexpr double kOfficeSmoothedFloor = 0.951;
constexpr double kMuseumSmoothedMedianM = 8.66;
constexpr double kMuseumSmoothedFloor = 0.714;

struct SmoothingRun {
    std::vector<TrackPoint> realTime, smoothed;
    std::vector<TruthPoint> truth;
    SmoothedTrack track;
    std::size_t updates = 0;
    std::size_t recorderBytes = 0;
};

SimulatedWalk simulated(const test::SampleBundle& sample, std::uint64_t seed, std::optional<double> durationS = std::nullopt) {
    SimulationOptions options;
    options.seed = seed;
    options.durationLimitS = durationS;
    BundleSimulation sim = simulateWalk(sample.bundle, options);
    EXPECT_TRUE(sim.ok) << sim.error;
    return std::move(sim.walk);
}

LocalizerConfig smoothingConfig(std::uint64_t seed, std::size_t particles, unsigned threads) {
    LocalizerConfig config;
    config.particleCount = particles;
    config.seed = seed;
    config.threads = threads;
    config.recordForSmoothing = true;
    return config;
}

SmoothingRun localizeAndSmooth(const test::SampleBundle& sample, const SimulatedWalk& walk, const LocalizerConfig& config) {
    SmoothingRun run;
    Localizer localizer(sample.map, config);
    EXPECT_EQ(localizer.status(), Status::Ok) << localizer.detail();
    for (const SensorEvent& e : walk.log.events) {
        if (!localizer.push(e)) continue;
        const PositionEstimate& est = localizer.estimate();
        run.realTime.push_back({est.tMs, est.x, est.y, est.floor, est.lost, est.fixed});
    }
    run.updates = run.realTime.size();
    run.recorderBytes = localizer.filter()->trackRecorder().workingSetBytes();
    run.track = localizer.smoothTrack();
    for (const SmoothedEstimate& s : run.track.estimates)
        run.smoothed.push_back({s.estimate.tMs, s.estimate.x, s.estimate.y, s.estimate.floor, s.estimate.lost, s.estimate.fixed});
    for (const TruthSample& t : walk.truth)
        run.truth.push_back({static_cast<std::int64_t>(std::llround(t.tS * 1000.0)), t.x, t.y, t.floor});
    return run;
}

struct Pooled {
    std::vector<double> realTimeErrors, smoothedErrors;
    std::size_t floorKnown = 0, realTimeFloorHits = 0, smoothedFloorHits = 0;
};

void pool(const TrackEvaluation& realTime, const TrackEvaluation& smoothed, Pooled& p) {
    for (const PointError& e : realTime.points) {
        p.realTimeErrors.push_back(e.errorM);
        p.floorKnown += e.floorKnown;
        p.realTimeFloorHits += e.floorHit;
    }
    for (const PointError& e : smoothed.points) {
        p.smoothedErrors.push_back(e.errorM);
        p.smoothedFloorHits += e.floorHit;
    }
}

Pooled smoothSeeds(const std::string& name) {
    Pooled pooled;
    const test::SampleBundle& sample = test::sampleBundle(name);
    EXPECT_TRUE(sample.error.empty()) << sample.error;
    if (!sample.error.empty()) return pooled;
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const SimulatedWalk walk = simulated(sample, seed);
        const SmoothingRun run = localizeAndSmooth(sample, walk, smoothingConfig(seed, 5000, 2));
        EXPECT_EQ(run.track.estimates.size(), run.updates);
        const TrackEvaluation rt = evaluateTrack(run.realTime, run.truth), sm = evaluateTrack(run.smoothed, run.truth);
        EXPECT_EQ(rt.points.size(), sm.points.size());
        const BackwardSmoothingStats& s = run.track.stats;
        std::printf("%s seed %llu: %zu updates; real time median %.2f m, p75 %.2f m, p90 %.2f m, floor %.1f %%; smoothed median "
                    "%.2f m, p75 %.2f m, p90 %.2f m, floor %.1f %%; %zu restarts, %.1f %% of the pairs linked, orphaned weight "
                    "%.2f, recorded %.1f MiB, backward pass %.1f MiB\n",
                    name.c_str(), static_cast<unsigned long long>(seed), run.updates, rt.medianM, rt.p75M, rt.p90M,
                    100.0 * rt.floorHitRate, sm.medianM, sm.p75M, sm.p90M, 100.0 * sm.floorHitRate, s.restarts,
                    100.0 * static_cast<double>(s.pairsLinked) / static_cast<double>(std::max<std::uint64_t>(1, s.pairsEvaluated)),
                    s.orphanedWeight, static_cast<double>(run.recorderBytes) / 1048576.0,
                    static_cast<double>(s.peakBytes) / 1048576.0);
        pool(rt, sm, pooled);
    }
    const auto rate = [&](std::size_t hits) { return static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(1, pooled.floorKnown)); };
    std::printf("%s pooled over 3 seeds: real time median %.2f m, p75 %.2f m, p90 %.2f m, floor %.1f %%; smoothed median %.2f m, "
                "p75 %.2f m, p90 %.2f m, floor %.1f %%\n",
                name.c_str(), quantile(pooled.realTimeErrors, 0.5), quantile(pooled.realTimeErrors, 0.75),
                quantile(pooled.realTimeErrors, 0.9), 100.0 * rate(pooled.realTimeFloorHits), quantile(pooled.smoothedErrors, 0.5),
                quantile(pooled.smoothedErrors, 0.75), quantile(pooled.smoothedErrors, 0.9), 100.0 * rate(pooled.smoothedFloorHits));
    return pooled;
}

double floorRate(const Pooled& p, std::size_t hits) {
    return static_cast<double>(hits) / static_cast<double>(std::max<std::size_t>(1, p.floorKnown));
}

TEST(TrackSmoothing, OfficeSmoothedTrackIsBetterThanTheRealTimeOne) {
    const Pooled p = smoothSeeds("office");
    ASSERT_FALSE(p.smoothedErrors.empty());
    EXPECT_LE(quantile(p.smoothedErrors, 0.5), quantile(p.realTimeErrors, 0.5));
    EXPECT_LE(std::round(100.0 * quantile(p.smoothedErrors, 0.5)) / 100.0, kOfficeSmoothedMedianM);  // to 0.01 m
    EXPECT_GE(std::round(1000.0 * floorRate(p, p.smoothedFloorHits)) / 1000.0, kOfficeSmoothedFloor);  // to 0.1 %, as printed
}

// The museum's cloud is often on the wrong level for tens of seconds (76.8 % right floor): the
// smoother can only reweight what the filter had, so only the tail gets better there.
TEST(TrackSmoothing, MuseumSmoothedTrackHasTheShorterTail) {
    const Pooled p = smoothSeeds("museum");
    ASSERT_FALSE(p.smoothedErrors.empty());
    EXPECT_LE(quantile(p.smoothedErrors, 0.9), quantile(p.realTimeErrors, 0.9));
    EXPECT_LE(std::round(100.0 * quantile(p.smoothedErrors, 0.5)) / 100.0, kMuseumSmoothedMedianM);  // to 0.01 m
    EXPECT_GE(std::round(1000.0 * floorRate(p, p.smoothedFloorHits)) / 1000.0, kMuseumSmoothedFloor);  // to 0.1 %, as printed
}

bool sameTrack(const SmoothedTrack& a, const SmoothedTrack& b) {
    if (a.estimates.size() != b.estimates.size()) return false;
    for (std::size_t k = 0; k < a.estimates.size(); ++k) {
        const PositionEstimate &x = a.estimates[k].estimate, &y = b.estimates[k].estimate;
        if (a.estimates[k].update != b.estimates[k].update || x.tMs != y.tMs || x.x != y.x || x.y != y.y || x.z != y.z ||
            x.floor != y.floor || x.floorProbability != y.floorProbability || x.sigmaM != y.sigmaM ||
            a.estimates[k].fromFilter != b.estimates[k].fromFilter)
            return false;
    }
    return true;
}

TEST(TrackSmoothing, SameSeedGivesTheSameSmoothedTrackOnAnyThreadCount) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    const SimulatedWalk walk = simulated(sample, 4, 60.0);
    LocalizerConfig config = smoothingConfig(4, 2000, 1);
    config.smoothingParticles = 500;
    Localizer one(sample.map, config);
    for (const SensorEvent& e : walk.log.events) one.push(e);
    config.threads = 2;
    Localizer two(sample.map, config);
    for (const SensorEvent& e : walk.log.events) two.push(e);
    const SmoothedTrack reference = one.smoothTrack();
    ASSERT_GT(reference.estimates.size(), 30u);
    EXPECT_TRUE(sameTrack(reference, two.smoothTrack()));
    // The backward pass alone on three workers, over the same recording.
    const ParticleFilter& filter = *one.filter();
    EXPECT_TRUE(sameTrack(reference, filter.trackRecorder().smooth(sample.map, filter.locator(), filter.config(), 3)));
}

TEST(TrackSmoothing, RecordingIsOffByDefaultAndBoundedWhenOn) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    const SimulatedWalk walk = simulated(sample, 5, 40.0);

    LocalizerConfig config;
    config.particleCount = 1500;
    Localizer plain(sample.map, config);
    for (const SensorEvent& e : walk.log.events) plain.push(e);
    ASSERT_GT(plain.updateCount(), 20u);
    EXPECT_FALSE(plain.filter()->trackRecorder().recording());
    EXPECT_EQ(plain.filter()->trackRecorder().workingSetBytes(), 0u);
    EXPECT_TRUE(plain.smoothTrack().estimates.empty());

    config.recordForSmoothing = true;
    config.smoothingParticles = 400;
    config.smoothingMaxUpdates = 20;
    Localizer capped(sample.map, config);
    for (const SensorEvent& e : walk.log.events) capped.push(e);
    const BackwardSmoother& recorder = capped.filter()->trackRecorder();
    EXPECT_EQ(recorder.recordedUpdates(), 20u);
    // 32 bytes per kept particle and a little per update; part of the filter's reported memory.
    EXPECT_GE(recorder.workingSetBytes(), 20u * 400u * sizeof(SmoothingParticle));
    EXPECT_LE(recorder.workingSetBytes(), 20u * (400u * sizeof(SmoothingParticle) + 256u));
    EXPECT_GE(capped.filter()->workingSetBytes(), recorder.workingSetBytes());
    const SmoothedTrack track = capped.smoothTrack();
    ASSERT_EQ(track.estimates.size(), 20u);
    EXPECT_EQ(track.estimates.back().update, capped.updateCount());
    EXPECT_EQ(track.estimates.front().update, capped.updateCount() - 19);
    EXPECT_TRUE(track.estimates.back().fromFilter);
    for (const SmoothedEstimate& s : track.estimates) {
        EXPECT_TRUE(s.estimate.valid);
        EXPECT_GE(s.estimate.floorProbability, 0.0);
        EXPECT_LE(s.estimate.floorProbability, 1.0 + 1e-9);
    }
    // Smoothed estimates are on the walkable mesh, as the cluster estimator's are.
    const NavMeshLocator& locator = capped.filter()->locator();
    for (const SmoothedEstimate& s : track.estimates)
        EXPECT_TRUE(locator.locate({s.estimate.x, s.estimate.y, s.estimate.z}, 1.5).has_value()) << "update " << s.update;
}

TEST(TrackSmoothing, RefusesTheGridTransitionWithAReason) {
    const test::SampleBundle& sample = test::sampleBundle("office");
    ASSERT_TRUE(sample.error.empty()) << sample.error;
    LocalizerConfig config;
    config.transition = TransitionModel::GridRandomWalk;
    config.recordForSmoothing = true;
    const Localizer localizer(sample.map, config);
    EXPECT_EQ(localizer.status(), Status::InvalidArgument);
    EXPECT_NE(localizer.detail().find("mesh transition"), std::string::npos) << localizer.detail();
    config.transition = TransitionModel::Mesh;
    config.smoothingParticles = 0;
    const Localizer none(sample.map, config);
    EXPECT_EQ(none.status(), Status::InvalidArgument);
    EXPECT_NE(none.detail().find("smoothingParticles"), std::string::npos) << none.detail();
}

}  // namespace
}  // namespace libfloor::rt
