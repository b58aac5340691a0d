// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's Cancel relies on buildMapBundle stopping when asked: here at a stage's start;
// inside a running stage in tests/libfloor/bundle/test_map_build_cancel.cpp.

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <stop_token>
#include <string>
#include <vector>

using namespace libfloor;

namespace {

Building caseBuilding() {
    const std::filesystem::path input =
        std::filesystem::path(FLOOR_SOURCE_DIR) / "tests/editor/cases/set-properties/input.floorplan.json";
    LoadResult loaded = loadFloorplan(input.string());
    EXPECT_TRUE(loaded.building);
    return loaded.building.value_or(Building{});
}

}  // namespace

TEST(EditorBuildCancel, StopRequestedAtAStageStartSkipsThatStageAndTheRest) {
    std::stop_source stop;
    std::vector<std::string> reported;
    const MapBuildResult result = buildMapBundle(
        caseBuilding(), {},
        [&](const MapBuildProgress& p) {
            if (p.intermediate) return;  // only the starts and ends of the stages matter here
            reported.push_back(std::string(p.stage) + (p.done ? " done" : ""));
            // As the editor does when the user presses Cancel while this stage is announced.
            if (p.stage == "nav-mesh" && !p.done) stop.request_stop();
        },
        stop.get_token());
    EXPECT_TRUE(result.cancelled);
    EXPECT_FALSE(result.ok);
    EXPECT_TRUE(result.bundle.empty());
    EXPECT_FALSE(hasErrors(result.diagnostics));
    const std::vector<std::string> expected{"validate", "validate done", "walkable-surface", "walkable-surface done",
                                            "nav-mesh"};
    EXPECT_EQ(reported, expected);
}

TEST(EditorBuildCancel, AnUnusedStopTokenBuildsTheWholeBundle) {
    std::stop_source stop;
    const MapBuildResult result = buildMapBundle(caseBuilding(), {}, {}, stop.get_token());
    EXPECT_TRUE(result.ok);
    EXPECT_FALSE(result.cancelled);
    EXPECT_FALSE(result.bundle.empty());
}
