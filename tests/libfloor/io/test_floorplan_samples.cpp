// SPDX-License-Identifier: GPL-3.0-or-later
// Every sample floorplan in the source tree loads, survives a save/load cycle unchanged, and is
// stored in canonical form (so that saving it from the editor gives a clean diff).
#include "full_building.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> sampleFiles() {
    std::vector<fs::path> files;
    const fs::path samples = fs::path(FLOOR_SOURCE_DIR) / "samples";
    if (!fs::exists(samples)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(samples)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name.size() > 15 && name.ends_with(".floorplan.json")) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(FloorplanSamples, LoadSaveLoadIsLossless) {
    const std::vector<fs::path> files = sampleFiles();
    if (files.empty()) GTEST_SKIP() << "no samples/**/*.floorplan.json in the source tree yet";
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        const LoadResult first = loadFloorplan(file.string());
        for (const Diagnostic& d : first.diagnostics)
            if (d.severity == Severity::Error) ADD_FAILURE() << formatDiagnostic(d, file.string());
        ASSERT_TRUE(first.building.has_value());
        const std::string saved = serializeFloorplan(*first.building);
        const LoadResult second = parseFloorplan(saved);
        ASSERT_TRUE(second.building.has_value());
        EXPECT_EQ(*second.building, *first.building);
        EXPECT_EQ(serializeFloorplan(*second.building), saved);
    }
}

TEST(FloorplanSamples, SamplesAreCanonical) {
    const std::vector<fs::path> files = sampleFiles();
    if (files.empty()) GTEST_SKIP() << "no samples/**/*.floorplan.json in the source tree yet";
    for (const fs::path& file : files) {
        const std::optional<std::string> text = readFile(file.string());
        ASSERT_TRUE(text.has_value()) << file;
        const LoadResult loaded = parseFloorplan(*text);
        ASSERT_TRUE(loaded.building.has_value()) << file;
        EXPECT_TRUE(serializeFloorplan(*loaded.building) == *text)
            << file << " is not in canonical form; rewrite it with `mapcompiler format FILE`";
    }
}

}  // namespace
}  // namespace libfloor

namespace libfloor {
namespace {

// The example in docs/floorplan-format.md is promised to be in canonical form.
TEST(FloorplanDocs, ExampleIsCanonical) {
    const std::string example = test::docsExample();
    ASSERT_FALSE(example.empty()) << "no ```json block in docs/floorplan-format.md";
    const LoadResult loaded = parseFloorplan(example);
    for (const Diagnostic& d : loaded.diagnostics) ADD_FAILURE() << formatDiagnostic(d, "docs example");
    ASSERT_TRUE(loaded.building.has_value());
    EXPECT_EQ(serializeFloorplan(*loaded.building), example);
    EXPECT_EQ(loaded.building->floors.size(), 2u);
    EXPECT_EQ(loaded.building->floors[0].walls.at(0).doors.size(), 1u);
}

}  // namespace
}  // namespace libfloor
