// SPDX-License-Identifier: GPL-3.0-or-later
// The build refuses input beyond its limits (docs/limits.md) at the stage where the count is first
// known, and nothing later runs: the segments in the validate stage, APs x prediction points before
// Wi-Fi prediction, the bundle's size before it is handed out. At the limit it builds the same bundle.
// The office sample stands in for a large building by lowering the limits to its own counts.
#include "bundle_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace libfloor {
namespace {

using testing::officeBuilding;
using testing::officeBundle;

const Diagnostic* errorOf(const MapBuildResult& result, const std::string& code) {
    const auto it = std::find_if(result.diagnostics.begin(), result.diagnostics.end(),
                                 [&](const Diagnostic& d) { return d.code == code && d.severity == Severity::Error; });
    return it == result.diagnostics.end() ? nullptr : &*it;
}

std::vector<std::string> stagesRun(const MapBuildResult& result) {
    std::vector<std::string> stages;
    for (const MapBuildStageTime& t : result.timings) stages.push_back(t.stage);
    return stages;
}

MapBuildOptions withGrid(InputLimits limits) { return MapBuildOptions{.includeGrid = true, .limits = limits}; }

TEST(MapBuildLimits, FloorOverTheSegmentLimitStopsInTheValidateStage) {
    // Office F0: 17 walls, one 4-point outline, one non-walkable room of 4 points (the others are walkable).
    const MapBuildResult refused = buildMapBundle(officeBuilding(), withGrid(InputLimits{.maxSegmentsPerFloor = 24}));
    EXPECT_FALSE(refused.ok);
    EXPECT_TRUE(refused.bundle.empty());
    const Diagnostic* d = errorOf(refused, "floor-too-many-segments");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->elementId, "F0");
    EXPECT_EQ(d->pointer, "/floors/0");
    EXPECT_NE(d->message.find("25 segments (17 walls, 4 floor polygon edges, 4 non-walkable room edges), more than the limit of 24"),
              std::string::npos)
        << d->message;
    EXPECT_EQ(stagesRun(refused), std::vector<std::string>{"validate"});
}

TEST(MapBuildLimits, PredictionsOverTheLimitStopBeforeWifiPredict) {
    const MapBuildResult& full = officeBundle();
    ASSERT_TRUE(full.ok);
    const std::size_t values = full.counts.modelledAccessPoints * (full.counts.meshVertices + full.counts.gridVertices);
    ASSERT_GT(values, 0u);
    const MapBuildResult refused = buildMapBundle(officeBuilding(), withGrid(InputLimits{.maxPredictionValues = values - 1}));
    EXPECT_FALSE(refused.ok);
    const Diagnostic* d = errorOf(refused, "build-too-many-predictions");
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find(std::to_string(full.counts.modelledAccessPoints) + " access points x " +
                              std::to_string(full.counts.meshVertices) + " mesh vertices + " +
                              std::to_string(full.counts.gridVertices) + " grid vertices = " + std::to_string(values) + " values"),
              std::string::npos)
        << d->message;
    EXPECT_NE(d->hint.find("--no-grid"), std::string::npos);
    const std::vector<std::string> stages = stagesRun(refused);
    ASSERT_FALSE(stages.empty());
    EXPECT_EQ(stages.back(), "wifi-predict");  // started, refused before computing
    EXPECT_LT(refused.timings.back().seconds, 0.05);

    const MapBuildResult atLimit = buildMapBundle(officeBuilding(), withGrid(InputLimits{.maxPredictionValues = values}));
    ASSERT_TRUE(atLimit.ok);
    EXPECT_EQ(atLimit.bundle, full.bundle);
}

TEST(MapBuildLimits, BundleOverTheLimitIsNotHandedOut) {
    const MapBuildResult& full = officeBundle();
    ASSERT_TRUE(full.ok);
    const MapBuildResult refused = buildMapBundle(officeBuilding(), withGrid(InputLimits{.maxBundleBytes = full.bundle.size() - 1}));
    EXPECT_FALSE(refused.ok);
    EXPECT_TRUE(refused.bundle.empty());
    const Diagnostic* d = errorOf(refused, "bundle-too-large");
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find(std::to_string(full.bundle.size()) + " bytes"), std::string::npos) << d->message;

    const MapBuildResult atLimit = buildMapBundle(officeBuilding(), withGrid(InputLimits{.maxBundleBytes = full.bundle.size()}));
    ASSERT_TRUE(atLimit.ok);
    EXPECT_EQ(atLimit.bundle, full.bundle);
}

}  // namespace
}  // namespace libfloor
