// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/floorplan_reader.hpp"
#include "io/migrations.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

namespace libfloor {
namespace {

// A pretend history: version 0 called the wall endpoints "from" and "to".
MigrationTable testTable() {
    MigrationStep renameWallEnds;
    renameWallEnds.fromVersion = 0;
    renameWallEnds.description = "walls[].from/to become start/end";
    renameWallEnds.apply = [](JsonDocument& document) {
        for (auto& floor : document.at("floors")) {
            if (!floor.contains("walls")) continue;
            for (auto& wall : floor.at("walls")) {
                wall["start"] = wall.at("from");
                wall["end"] = wall.at("to");
                wall.erase("from");
                wall.erase("to");
            }
        }
    };
    return {renameWallEnds};
}

const char* kVersion0 = R"({"formatVersion": 0, "id": "old",
    "floors": [{"id": "f0", "walls": [{"id": "w1", "from": [0, 0], "to": [4, 0.5]}]}]})";

TEST(Migrations, ShippedTableIsEmptyAtVersionOne) {
    EXPECT_EQ(kFloorplanFormatVersion, 1);
    EXPECT_TRUE(shippedMigrations().empty());
    // So version 0 is unknown to the shipped build.
    const LoadResult result = parseFloorplan(kVersion0);
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].code, "unsupported-version");
}

TEST(Migrations, OldDocumentIsMigratedThenRead) {
    const LoadResult result = parseFloorplanWithMigrations(kVersion0, testTable());
    for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d, "<v0>");
    ASSERT_TRUE(result.building.has_value());
    const Wall& wall = result.building->floors.at(0).walls.at(0);
    EXPECT_EQ(wall.id, "w1");
    EXPECT_EQ(wall.start, (Vec2{0, 0}));
    EXPECT_EQ(wall.end, (Vec2{4, 0.5}));
    // Saved at the current version, with the current key names.
    const std::string saved = serializeFloorplan(*result.building);
    EXPECT_EQ(saved.rfind("{\n  \"formatVersion\": 1,\n", 0), 0u) << saved;
    EXPECT_NE(saved.find("\"start\""), std::string::npos);
    EXPECT_EQ(saved.find("\"from\""), std::string::npos);
    EXPECT_EQ(parseFloorplan(saved).building, result.building);
}

TEST(Migrations, RunnerSetsVersionAndLeavesCurrentDocumentsAlone) {
    JsonDocument old = JsonDocument::parse(kVersion0);
    EXPECT_TRUE(migrateDocument(old, testTable(), 1).empty());
    EXPECT_EQ(old.at("formatVersion"), 1);
    EXPECT_FALSE(old.at("floors")[0].at("walls")[0].contains("from"));

    JsonDocument current = JsonDocument::parse(R"({"formatVersion": 1, "id": "b"})");
    const JsonDocument before = current;
    EXPECT_TRUE(migrateDocument(current, testTable(), 1).empty());
    EXPECT_EQ(current, before);
}

TEST(Migrations, FailingStepIsADiagnostic) {
    // Version 0 document without "floors": the step's at() throws.
    const LoadResult result = parseFloorplanWithMigrations(R"({"formatVersion": 0, "id": "old"})", testTable());
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].code, "migration-failed");
    EXPECT_NE(result.diagnostics[0].message.find("walls[].from/to"), std::string::npos);
}

TEST(Migrations, MissingStepIsReported) {
    MigrationTable table = testTable();
    table[0].fromVersion = -1;  // a gap: nothing upgrades version 0
    const LoadResult result = parseFloorplanWithMigrations(kVersion0, table);
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].code, "unsupported-version");
}

TEST(Migrations, StepThatBreaksTheDocumentShapeIsCaught) {
    MigrationTable table = testTable();
    table[0].apply = [](JsonDocument& document) { document = JsonDocument::array(); };
    const LoadResult result = parseFloorplanWithMigrations(kVersion0, table);
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].code, "migration-failed");
}

}  // namespace
}  // namespace libfloor
