// SPDX-License-Identifier: GPL-3.0-or-later
// Autosave to the recovery folder and what the next start finds there.

#include "core/autosaver.hpp"
#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/recovery_store.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QThread>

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
    Autosaver autosaver(document, store, AutosaveTiming{60'000, 60'000});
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

// Runs the event loop until `done()` or `limitMs`; the elapsed milliseconds.
template <class Done>
qint64 spinUntil(const QElapsedTimer& clock, qint64 limitMs, Done done) {
    while (!done() && clock.elapsed() < limitMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(2);
    }
    return clock.elapsed();
}

// With the quiet period at 200 ms and the latest write at 1 s: edits every 20 ms never leave a
// quiet period, yet the work is written 1 s after the first of them; once the edits stop it is
// written 200 ms after the last; (the upper bounds leave room for a busy machine) undoing back to the saved state removes the file.
TEST(Recovery, AutosaverWritesAfterAPauseAndAtTheLatestWhileTheEditsGoOn) {
    int argc = 0;
    QCoreApplication app(argc, nullptr);
    const QString dir = scratch("autosaver-timing");
    const QString path = dir + "/plan.floorplan.json";
    Document document(small(), path);
    RecoveryStore store(dir + "/recovery");
    Autosaver autosaver(document, store, AutosaveTiming{200, 1000});
    const QString recoveryFile = store.recoveryFileFor(path);
    const auto written = [&] { return QFileInfo::exists(recoveryFile); };

    QElapsedTimer clock;
    clock.start();
    int edits = 0;
    qint64 firstWrite = -1;
    while (clock.elapsed() < 1600) {  // an edit every 20 ms for 1.6 s
        ASSERT_TRUE(setFloorProperty(document, "F0", "name", QString("edit-%1").arg(++edits).toStdString()).isEmpty());
        const qint64 next = clock.elapsed() + 20;
        spinUntil(clock, next, [] { return false; });
        if (firstWrite < 0 && written()) firstWrite = clock.elapsed();
    }
    ASSERT_GE(firstWrite, 0) << "nothing written in 1.6 s of edits every 20 ms";
    EXPECT_GE(firstWrite, 980);  // not by the quiet period: there was none
    EXPECT_LE(firstWrite, 1500);
    const LoadResult during = loadFloorplan(recoveryFile.toStdString());
    ASSERT_TRUE(during.building);
    EXPECT_NE(during.building->floors[0].name, "edit-1");

    // The edits stop: the last one is written after the quiet period.
    QFile::remove(recoveryFile);
    clock.restart();
    const qint64 afterPause = spinUntil(clock, 2000, written);
    EXPECT_GE(afterPause, 160);  // < 200 ms: the last edit was up to 20 ms before the restart
    EXPECT_LE(afterPause, 700);
    const LoadResult last = loadFloorplan(recoveryFile.toStdString());
    ASSERT_TRUE(last.building);
    EXPECT_EQ(last.building->floors[0].name, QString("edit-%1").arg(edits).toStdString());

    // An undo is a change like any other; undoing everything makes the document clean again.
    QFile::remove(recoveryFile);
    document.undoStack()->undo();
    clock.restart();
    spinUntil(clock, 2000, written);
    const LoadResult undone = loadFloorplan(recoveryFile.toStdString());
    ASSERT_TRUE(undone.building);
    EXPECT_EQ(undone.building->floors[0].name, QString("edit-%1").arg(edits - 1).toStdString());
    document.undoStack()->setIndex(0);
    EXPECT_FALSE(document.isDirty());
    EXPECT_FALSE(written()) << "a clean document keeps no recovery file";
}

}  // namespace
