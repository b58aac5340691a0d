// SPDX-License-Identifier: GPL-3.0-or-later
// How long the editor takes to show a real site and to react to edits on it: imports an ILC
// site folder (default: /work/shared/data/msilc-site1, or the first argument), then times
// MainWindow::setDocument (until the event queue is drained), switching to every floor, a
// property edit and a wall move on the current floor, and their undo; after each, the time
// until the walls' joins (computed in the background on large floors) are drawn. Prints figures; no
// pass/fail. Runs on any Qt platform (QT_QPA_PLATFORM=offscreen is set when none is given).
#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/ilc_site_import.hpp"
#include "gui/floor_scene.hpp"
#include "gui/main_window.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QTemporaryDir>
#include <QUndoStack>

#include <cstdio>
#include <cstdlib>

using namespace libfloor;
using namespace libfloor::editor;

namespace {

double drainedMs(QElapsedTimer& timer) {
    QApplication::processEvents();
    return static_cast<double>(timer.nsecsElapsed()) / 1e6;
}

// Waits (running the event loop) until the current floor's walls are joined (large floors
// join them in a worker thread and draw plain quads until then); returns the time waited.
double joinsMs(MainWindow& window) {
    QElapsedTimer timer;
    timer.start();
    while (window.currentScene() && window.currentScene()->wallJoinsPending()) {
        QEventLoop loop;
        QTimer::singleShot(1, &loop, &QEventLoop::quit);
        loop.exec();
    }
    QApplication::processEvents();
    return static_cast<double>(timer.nsecsElapsed()) / 1e6;
}

// The Issues panel refreshes 300 ms after the last change: runs the event loop past that and
// returns the time the loop spent beyond it (the refresh blocks the loop while it runs).
double validationRefreshMs() {
    constexpr int kDebounceMs = 300, kSlackMs = 20;
    QElapsedTimer timer;
    timer.start();
    QEventLoop loop;
    QTimer::singleShot(kDebounceMs + kSlackMs, &loop, &QEventLoop::quit);
    loop.exec();
    return static_cast<double>(timer.nsecsElapsed()) / 1e6 - (kDebounceMs + kSlackMs);
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const QString root = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral("/work/shared/data/msilc-site1");

    QElapsedTimer timer;
    timer.start();
    IlcSiteImport imported = importIlcSite(root);
    if (!imported.document) {
        std::fprintf(stderr, "bench_editor_open: cannot import %s: %s\n", qPrintable(root), qPrintable(imported.error));
        return EXIT_FAILURE;
    }
    const double importMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    const Building& building = imported.document->building();
    std::size_t rooms = 0, walls = 0;
    for (const Floor& floor : building.floors) {
        rooms += floor.rooms.size();
        walls += floor.walls.size();
    }
    std::printf("site: %s (%zu floors, %zu rooms, %zu walls)\n", qPrintable(root), building.floors.size(), rooms, walls);
    std::printf("import (importIlcSite):        %8.1f ms\n", importMs);

    QTemporaryDir recovery;
    MainWindow window(recovery.path());
    window.show();
    QApplication::processEvents();

    timer.restart();
    window.setDocument(std::move(imported.document));
    std::printf("open (setDocument + events):   %8.1f ms\n", drainedMs(timer));
    std::printf("  then the joined walls        %8.1f ms\n", joinsMs(window));

    for (const Floor& floor : window.document()->building().floors) {
        timer.restart();
        window.setCurrentFloor(floor.id);
        std::printf("switch to floor %-12s   %8.1f ms\n", floor.id.c_str(), drainedMs(timer));
        std::printf("  then the joined walls        %8.1f ms\n", joinsMs(window));
    }

    const std::string floorId = window.currentFloor();
    const Floor* floor = findFloor(window.document()->building(), floorId);
    if (floor && !floor->rooms.empty()) {
        timer.restart();
        const QString error = setProperty(*window.document(), {floor->rooms.front().id}, "name", "Renamed room");
        std::printf("room rename on %-12s    %8.1f ms%s\n", floorId.c_str(), drainedMs(timer), error.isEmpty() ? "" : " (refused)");
        std::printf("  then the joined walls        %8.1f ms\n", joinsMs(window));
        std::printf("  then the Issues refresh      %8.1f ms\n", validationRefreshMs());
    }
    floor = findFloor(window.document()->building(), floorId);
    if (floor && !floor->walls.empty()) {
        timer.restart();
        const QString error = moveElements(*window.document(), {floor->walls.front().id}, Vec2{0.5, 0.0});
        std::printf("wall move on %-12s      %8.1f ms%s\n", floorId.c_str(), drainedMs(timer), error.isEmpty() ? "" : " (refused)");
        std::printf("  then the joined walls        %8.1f ms\n", joinsMs(window));
        std::printf("  then the Issues refresh      %8.1f ms\n", validationRefreshMs());
    }
    timer.restart();
    window.document()->undoStack()->undo();
    std::printf("undo                           %8.1f ms\n", drainedMs(timer));
    std::printf("  then the joined walls        %8.1f ms\n", joinsMs(window));
    return EXIT_SUCCESS;
}
