// SPDX-License-Identifier: GPL-3.0-or-later
// Autosave to the recovery folder and what the next start finds there.

#include "core/autosaver.hpp"
#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/recovery_store.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <QCoreApplication>

#include <filesystem>

namespace fs = std::filesystem;
using namespace libfloor;
using namespace libfloor::editor;

namespace {

QString scratch(const std::string& name) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "tests/editor/scratch" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return QString::fromStdString(dir.string());
}

Building small() {
    Building building;
    building.id = "b";
    building.name = "Small";
    Floor floor;
    floor.id = "F0";
    floor.name = "Ground";
    building.floors.push_back(floor);
    return building;
}

TEST(Recovery, StoreWritesListsAndDiscards) {
    const QString dir = scratch("recovery-store");
    RecoveryStore store(dir + "/recovery");
    EXPECT_TRUE(store.entries().empty());
    const QString document = dir + "/plan.floorplan.json";
    ASSERT_TRUE(store.write(small(), document));
    ASSERT_TRUE(store.write(small(), {}));
    const auto entries = store.entries();
    ASSERT_EQ(entries.size(), 2u);
    bool foundDocument = false;
    for (const RecoveryEntry& entry : entries) {
        if (entry.documentPath == document) foundDocument = true;
        const LoadResult loaded = loadFloorplan(entry.recoveryFile.toStdString());
        ASSERT_TRUE(loaded.building);
        EXPECT_EQ(*loaded.building, small());
    }
    EXPECT_TRUE(foundDocument);
    store.discard(document);
    store.discard({});
    EXPECT_TRUE(store.entries().empty());
}

TEST(Recovery, AutosaverWritesUnsavedWorkAndForgetsItAfterSaving) {
    int argc = 0;
    QCoreApplication app(argc, nullptr);  // the autosave timer needs an application
    const QString dir = scratch("autosaver");
    const QString path = dir + "/plan.floorplan.json";
    Document document(small(), path);
    RecoveryStore store(dir + "/recovery");
    Autosaver autosaver(document, store, 60'000);
    ASSERT_TRUE(autosaver.saveNow());
    EXPECT_TRUE(store.entries().empty()) << "a clean document needs no recovery file";

    ASSERT_TRUE(setFloorProperty(document, "F0", "name", "Renamed").isEmpty());
    ASSERT_TRUE(autosaver.saveNow()) << autosaver.lastError().toStdString();
    ASSERT_EQ(store.entries().size(), 1u);
    const LoadResult recovered = loadFloorplan(store.entries().front().recoveryFile.toStdString());
    ASSERT_TRUE(recovered.building);
    EXPECT_EQ(recovered.building->floors[0].name, "Renamed");

    QString error;
    ASSERT_TRUE(document.save(path, &error)) << error.toStdString();
    EXPECT_TRUE(store.entries().empty());
}

}  // namespace
