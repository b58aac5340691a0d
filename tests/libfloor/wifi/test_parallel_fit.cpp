// SPDX-License-Identifier: GPL-3.0-or-later
// The Wi-Fi fit on TBB's workers: progress reported from the workers one at a time, a stop
// requested from inside a report, and results that do not depend on the scheduling.
#include "synthetic_survey.hpp"

#include <libfloor/model/references.hpp>
#include <libfloor/wifi/model_fitting.hpp>
#include <libfloor/wifi/observations.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stop_token>
#include <thread>
#include <vector>

namespace libfloor {
namespace {

constexpr int kAccessPoints = 24;

// Two floors with walls, 24 access points heard at 50 references each.
Building surveyedLayout() {
    Building b = testing::makeLayout({.floors = 2, .width = 40, .depth = 30, .wallsAcross = 3, .wallsAlong = 2});
    std::vector<testing::TruthAp> truth;
    for (int i = 0; i < kAccessPoints; ++i) {
        PropagationParams p;
        p.position = {3.0 + 1.5 * i, 4.0 + (i * 7) % 22, 2.5 + 3.0 * (i % 2)};
        p.txPower = -38.0 - i % 5;
        p.exponent = 2.0 + 0.05 * i;
        truth.push_back({testing::addAccessPoint(b, "ap-" + std::to_string(i)), p, traitsOf(WifiModelKind::Ld)});
    }
    testing::addReferences(b, truth, 50, 1, 3.0, 17);
    return b;
}

struct Survey {
    Building building = surveyedLayout();
    WifiEnvironment environment{building};
    ObservationSet observations;
    Survey() {
        std::vector<Diagnostic> diagnostics;
        observations = collectObservations(environment, building, collectReferenceSamples(building), diagnostics);
        EXPECT_TRUE(diagnostics.empty());
    }
};

WifiFitOptions quickOptions() {
    WifiFitOptions options;
    options.candidatesPerFloor = 60;
    options.refinedStarts = 2;
    options.maxEvaluations = 80;
    return options;
}

TEST(WifiParallelFit, ProgressComesFromTheWorkersOneAtATimeAndTheFitDoesNotDependOnIt) {
    const Survey s;
    const WifiModelFit quiet = fitWifiModel(s.environment, s.building, s.observations, WifiModelKind::Ld, quickOptions());

    // The report is not locked here: fitWifiModel promises one call at a time.
    std::vector<double> fractions;
    std::set<std::thread::id> threads;
    const WorkProgress progress(
        [&](double fraction) {
            fractions.push_back(fraction);
            threads.insert(std::this_thread::get_id());
        },
        {});
    const WifiModelFit reported = fitWifiModel(s.environment, s.building, s.observations, WifiModelKind::Ld, quickOptions(), progress);

    ASSERT_EQ(fractions.size(), static_cast<std::size_t>(kAccessPoints));
    for (int k = 0; k < kAccessPoints; ++k) EXPECT_DOUBLE_EQ(fractions[k], (k + 1.0) / kAccessPoints);
    ASSERT_EQ(reported.accessPoints.size(), quiet.accessPoints.size());
    for (std::size_t i = 0; i < quiet.accessPoints.size(); ++i) {
        SCOPED_TRACE(quiet.accessPoints[i].accessPointId);
        ASSERT_EQ(reported.accessPoints[i].status, ApFitStatus::Fitted);
        ASSERT_EQ(quiet.accessPoints[i].status, ApFitStatus::Fitted);
        const PropagationParams& a = *quiet.accessPoints[i].model.everywhere;
        const PropagationParams& b = *reported.accessPoints[i].model.everywhere;
        EXPECT_EQ(a.position, b.position);
        EXPECT_EQ(a.txPower, b.txPower);
        EXPECT_EQ(a.exponent, b.exponent);
        EXPECT_EQ(quiet.accessPoints[i].rmse, reported.accessPoints[i].rmse);
    }
}

TEST(WifiParallelFit, AStopRequestedFromAReportEndsEveryWorker) {
    const Survey s;
    std::stop_source stop;
    std::size_t reports = 0;
    const WorkProgress progress(
        [&](double fraction) {
            ++reports;
            if (fraction >= 0.25) stop.request_stop();
        },
        stop.get_token());
    EXPECT_THROW(fitWifiModel(s.environment, s.building, s.observations, WifiModelKind::Ld, quickOptions(), progress),
                 WorkCancelled);
    // The stop is seen before the next access point starts: besides the 6 reports up to the one
    // that asked, at most one per other worker, for the access point it was fitting then.
    const std::size_t workers = std::max(1u, std::thread::hardware_concurrency());
    EXPECT_GE(reports, static_cast<std::size_t>(kAccessPoints / 4));
    EXPECT_LE(reports, static_cast<std::size_t>(kAccessPoints / 4) + workers - 1);
}

}  // namespace
}  // namespace libfloor
