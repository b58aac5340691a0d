// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's build worker without its GUI (editor/gui/build_controller.cpp): the map build runs
// on a worker thread, on its own copy of the building, while the thread that started it reads
// the progress that the build and the Wi-Fi fit's TBB workers report, and asks it to stop.

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/generate/building_generator.hpp>

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>

using namespace libfloor;

namespace {

Building surveyedBuilding() {
    Building b = generateBuilding(GeneratorOptions{.floors = 2, .width = 36.0, .depth = 20.0, .accessPoints = 6});
    synthesizeReferences(b, SurveyOptions{.count = 60});
    return b;
}

// What the editor's QPromise holds between the worker and the window: the latest progress.
struct SharedProgress {
    std::mutex mutex;
    std::condition_variable_any changed;
    std::string stage;
    bool fitStepped = false;  // an intermediate report of the Wi-Fi fit, from one of TBB's workers
    int reports = 0;
    void set(const MapBuildProgress& p) {
        {
            const std::lock_guard lock(mutex);
            stage = std::string(p.stage);
            fitStepped = fitStepped || (p.stage == "wifi-fit" && p.intermediate);
            ++reports;
        }
        changed.notify_all();
    }
    std::pair<std::string, int> get() {
        const std::lock_guard lock(mutex);
        return {stage, reports};
    }
};

// Starts the build on a worker thread, as BuildController::start does. With `holdInFit`, the
// fit's first step waits until a stop is requested, so that Cancel lands inside the fit on any
// machine (the editor's report does not wait; the stop is seen the same way).
struct BuildWorker {
    SharedProgress progress;
    std::stop_source stop;
    std::optional<MapBuildResult> result;  // written by the worker, read after join()
    std::thread thread;

    BuildWorker(Building building, bool holdInFit)
        : thread([this, holdInFit, b = std::move(building)] {
              result = buildMapBundle(
                  b, MapBuildOptions{.includeGrid = true},
                  [this, holdInFit](const MapBuildProgress& p) {
                      progress.set(p);
                      if (!holdInFit || p.stage != "wifi-fit" || !p.intermediate) return;
                      std::unique_lock lock(progress.mutex);
                      progress.changed.wait(lock, stop.get_token(), [] { return false; });
                  },
                  stop.get_token());
          }) {}
    ~BuildWorker() {
        if (thread.joinable()) thread.join();
    }
};

TEST(MapBuildWorker, ABuildOnAWorkerThreadGivesTheBundleOfTheCallingThread) {
    const MapBuildResult here = buildMapBundle(surveyedBuilding(), MapBuildOptions{.includeGrid = true});
    ASSERT_TRUE(here.ok);
    BuildWorker worker(surveyedBuilding(), false);
    worker.thread.join();
    ASSERT_TRUE(worker.result.has_value());
    ASSERT_TRUE(worker.result->ok);
    EXPECT_TRUE(worker.result->bundle == here.bundle);
    const auto [stage, reports] = worker.progress.get();
    EXPECT_EQ(stage, "write");
    EXPECT_GT(reports, 20);
}

TEST(MapBuildWorker, CancelFromTheStartingThreadWhileTheFitRunsEndsTheWorker) {
    BuildWorker worker(surveyedBuilding(), true);
    {
        // As the window waits for progress signals, then the user presses Cancel.
        std::unique_lock lock(worker.progress.mutex);
        worker.progress.changed.wait(lock, [&] { return worker.progress.fitStepped; });
    }
    worker.stop.request_stop();
    worker.thread.join();
    ASSERT_TRUE(worker.result.has_value());
    EXPECT_TRUE(worker.result->cancelled);
    EXPECT_FALSE(worker.result->ok);
    EXPECT_TRUE(worker.result->bundle.empty());
    EXPECT_EQ(worker.progress.get().first, "wifi-fit");  // no later stage started
}

}  // namespace
