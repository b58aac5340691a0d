// SPDX-License-Identifier: Apache-2.0
// The localizer's worker threads: the parallel runner on its own (every index once, whatever
// the loop sizes, thousands of starts and stops, a chunk that throws), and 1,000 localizers with worker threads
// created, run over the start of a simulated walk and destroyed, each giving the particles of
// the single-threaded localizer (the filter's promise: the same seed gives the same particles on
// any thread count). Runtime and tools only, on the office bundle that the fixture
// runtime.threads_bundle writes, so the ThreadSanitizer build (scripts/test.sh) needs no
// libfloor; the tests are labelled "threads".
#include "localizer_replay_helpers.hpp"

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/c_api/floor_localizer.h>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/localizer/parallel_runner.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace libfloor::rt {
namespace {

TEST(ParallelRunnerThreads, EveryIndexRunsExactlyOnceOverLoopsOfChangingSize) {
    ParallelRunner runner(4);
    ASSERT_EQ(runner.threadCount(), 4u);
    std::vector<int> hits;
    std::set<std::thread::id> seen;
    std::mutex seenMutex;
    // Sizes that use 1, 2, 3 and 4 chunks in turn, so a worker left out of one loop must join
    // the next correctly.
    const std::size_t sizes[] = {0, 1, 255, 512, 300, 1024, 4096, 767, 10000, 2};
    for (int round = 0; round < 300; ++round) {
        for (const std::size_t n : sizes) {
            hits.assign(n, 0);
            runner.run(n, [&](std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i) ++hits[i];
                std::lock_guard lock(seenMutex);
                seen.insert(std::this_thread::get_id());
            });
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i], 1) << "index " << i << " of " << n << ", round " << round;
        }
    }
    EXPECT_EQ(seen.size(), 4u);  // the calling thread and the three workers all took chunks
}

TEST(ParallelRunnerThreads, StartedAndStoppedTwoThousandTimes) {
    // As a localizer per walk does: threads started, one loop or none, threads joined.
    for (int i = 0; i < 2000; ++i) {
        ParallelRunner runner(1 + i % 4);
        std::vector<std::uint8_t> hits(i % 3 == 0 ? 0 : 1024, 0);
        runner.run(hits.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) ++hits[k];
        });
        for (const std::uint8_t h : hits) ASSERT_EQ(h, 1) << "runner " << i;
    }
}

TEST(ParallelRunnerThreads, AChunkThatThrowsIsRaisedOnTheCallerOnlyOnceEveryOtherChunkHasEnded) {
    ParallelRunner runner(4);
    constexpr std::size_t kCount = 4 * 256;  // four chunks: the caller's [0, 256) and three workers'
    std::atomic<int> ended{0};
    // The caller's chunk throws at once while the workers' are still running: they use the body
    // and what it refers to, so run() must not return (nor unwind this frame) before they end.
    const auto callerThrows = [&](std::size_t begin, std::size_t) {
        if (begin == 0) throw std::runtime_error("caller's chunk");
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        ++ended;
    };
    try {
        runner.run(kCount, callerThrows);
        ADD_FAILURE() << "run() returned without the exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "caller's chunk");
        EXPECT_EQ(ended.load(), 3);
    }
    // A worker's exception, which would end the process on its thread, is raised on the caller.
    ended = 0;
    const auto workerThrows = [&](std::size_t begin, std::size_t) {
        if (begin == kCount / 2) throw std::runtime_error("worker's chunk");
        ++ended;
    };
    EXPECT_THROW(runner.run(kCount, workerThrows), std::runtime_error);
    EXPECT_EQ(ended.load(), 3);
    // Neither leaves anything behind for the next loop.
    std::vector<int> hits(kCount, 0);
    runner.run(kCount, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) ++hits[i];
    });
    EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), static_cast<std::ptrdiff_t>(kCount));
}

// The office bundle of the fixture and the first minute of a simulated walk through it.
class OfficeThreads : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const std::string path = std::string(FLOOR_THREADS_DATA_DIR) + "/office.floorbundle";
        s_file = new BundleFile;
        s_bundle = new MapBundle;
        if (s_file->open(path) != Status::Ok) {
            s_error = "cannot open " + path + " (written by the fixture runtime.threads_bundle)";
            return;
        }
        if (s_bundle->open(s_file->bytes()) != Status::Ok) {
            s_error = path + ": " + s_bundle->detail();
            return;
        }
        s_map = new LocalizerMap(localizerMapOf(*s_bundle));
        s_error = checkLocalizerMap(*s_map);
        SimulationOptions options;
        options.seed = 5;
        BundleSimulation sim = simulateWalk(*s_bundle, options);
        if (!sim.ok) {
            s_error = "simulation: " + sim.error;
            return;
        }
        s_events = new std::vector<SensorEvent>;
        for (const SensorEvent& e : sim.walk.log.events)
            if (timeOf(e).tMs <= timeOf(sim.walk.log.events.front()).tMs + 60'000) s_events->push_back(e);
    }
    static void TearDownTestSuite() {
        delete s_events;
        delete s_map;
        delete s_bundle;
        delete s_file;
    }
    void SetUp() override { ASSERT_TRUE(s_error.empty()) << s_error; }

    static inline BundleFile* s_file = nullptr;
    static inline MapBundle* s_bundle = nullptr;
    static inline LocalizerMap* s_map = nullptr;
    static inline std::vector<SensorEvent>* s_events = nullptr;
    static inline std::string s_error;
};

struct Outcome {
    std::size_t updates = 0;
    bool usedWifi = false;
    std::vector<Particle> particles;
};

// 800 particles: three chunks of at least 256 for the runner's workers.
Outcome runLocalizer(const LocalizerMap& map, const std::vector<SensorEvent>& events, unsigned threads, std::size_t count) {
    LocalizerConfig config;
    config.particleCount = 800;
    config.seed = 11;
    config.threads = threads;
    Localizer localizer(map, config);
    Outcome out;
    for (std::size_t i = 0; i < count && i < events.size(); ++i) {
        if (!localizer.push(events[i])) continue;
        ++out.updates;
        out.usedWifi = out.usedWifi || localizer.lastReport().wifiUsed;
    }
    out.particles.assign(localizer.particles().begin(), localizer.particles().end());
    return out;
}

void expectSameParticles(const Outcome& a, const Outcome& b, int run) {
    ASSERT_EQ(a.updates, b.updates) << "localizer " << run;
    ASSERT_EQ(a.particles.size(), b.particles.size()) << "localizer " << run;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        ASSERT_EQ(a.particles[i].x, b.particles[i].x) << "localizer " << run << ", particle " << i;
        ASSERT_EQ(a.particles[i].y, b.particles[i].y) << "localizer " << run << ", particle " << i;
        ASSERT_EQ(a.particles[i].floor, b.particles[i].floor) << "localizer " << run << ", particle " << i;
        ASSERT_EQ(a.particles[i].weight, b.particles[i].weight) << "localizer " << run << ", particle " << i;
    }
}

TEST_F(OfficeThreads, AThousandLocalizersWithWorkerThreadsCreatedRunAndDestroyed) {
    // Each runs a different prefix of the walk (up to its first minute), so that the runs stop
    // at every stage of an update; the longest ones include Wi-Fi scans.
    const std::size_t total = s_events->size();
    ASSERT_GT(total, 1000u);
    const auto prefix = [&](int i) { return total * static_cast<std::size_t>(1 + i % 8) / 8; };
    std::vector<Outcome> reference;
    for (int k = 0; k < 8; ++k) reference.push_back(runLocalizer(*s_map, *s_events, 1, prefix(k)));
    EXPECT_GT(reference.front().updates, 0u);
    EXPECT_TRUE(reference.back().usedWifi);
    for (int i = 0; i < 1000; ++i) {
        // Up to a few events only for most: creating and destroying is what is stressed; every
        // eighth runs its whole prefix.
        const unsigned threads = 2 + static_cast<unsigned>(i % 3);
        if (i % 8 == 0) {
            expectSameParticles(runLocalizer(*s_map, *s_events, threads, prefix(i / 8)), reference[(i / 8) % 8], i);
        } else {
            const Outcome out = runLocalizer(*s_map, *s_events, threads, 50 * static_cast<std::size_t>(i % 8));
            ASSERT_EQ(out.particles.size(), 800u) << "localizer " << i;
        }
        if (::testing::Test::HasFatalFailure()) return;
    }
}

TEST_F(OfficeThreads, AThousandCApiHandlesWithWorkerThreadsCreatedUpdatedAndDestroyed) {
    const std::span<const std::byte> bytes = s_file->bytes();
    floor_localizer_options options;
    floor_localizer_default_options(&options);
    options.particle_count = 800;
    options.threads = 3;
    std::size_t updates = 0;
    for (int i = 0; i < 1000; ++i) {
        floor_localizer* handle = nullptr;
        ASSERT_EQ(floor_localizer_create(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &options, &handle),
                  FLOOR_OK)
            << "handle " << i;
        // Two seconds of still accelerometer samples: one timeout update (no step) each.
        for (std::int64_t t = 0; t <= 2000; t += 20) {
            const int rc = floor_localizer_push_accelerometer(handle, t, -1, 0.0, 0.0, 9.81);
            ASSERT_GE(rc, 0) << floor_localizer_last_error(handle);
            updates += static_cast<std::size_t>(rc);
        }
        floor_localizer_destroy(handle);
    }
    EXPECT_GE(updates, 1000u);
}

}  // namespace
}  // namespace libfloor::rt
