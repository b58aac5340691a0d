// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's widgets under QT_QPA_PLATFORM=offscreen: tools driven by simulated mouse and
// keyboard input, undo and redo through the window's actions, property edits in the panel.

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_store.hpp"
#include "core/ilc_site_import.hpp"
#include "core/recovery_store.hpp"
#include "gui/build_controller.hpp"
#include "gui/built_map.hpp"
#include "gui/camera_framing.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/floors_panel.hpp"
#include "gui/issues_panel.hpp"
#include "gui/label_placement.hpp"
#include "gui/main_window.hpp"
#include "gui/property_panel.hpp"
#include "gui/property_table.hpp"
#include "gui/scene_coordinates.hpp"

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/geometry/wall_footprints.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/validate.hpp>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QGraphicsSimpleTextItem>
#include <QInputDialog>
#include <QToolBar>
#include <QSet>
#include <QTemporaryDir>
#include <QFileInfo>
#include <QLineEdit>
#include <QMatrix4x4>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

using namespace libfloor;
using namespace libfloor::editor;

class EditorWidgetsTest : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<MainWindow> m_window;

    Document& document() { return *m_window->document(); }
    FloorView* view() { return m_window->currentView(); }
    QPoint at(Vec2 p) { return view()->mapFromScene(toScene(p)); }
    void click(Vec2 p, Qt::KeyboardModifiers modifiers = {}) { QTest::mouseClick(view()->viewport(), Qt::LeftButton, modifiers, at(p)); }
    void trigger(const char* actionName) {
        QAction* action = m_window->findChild<QAction*>(QString::fromLatin1(actionName));
        QVERIFY2(action, actionName);
        action->trigger();
    }
    const Floor& floor0() { return *findFloor(document().building(), "F0"); }

    // Answers the next message box with `button` once it is up.
    static void answerNextMessageBox(QMessageBox::StandardButton button, QString* text = nullptr) {
        QTimer::singleShot(0, [button, text] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            QVERIFY(box);
            if (text) *text = box->text();
            box->button(button)->click();
        });
    }

private slots:
    void init() {
        const std::string input = std::string(FLOOR_SOURCE_DIR) + "/tests/editor/cases/set-properties/input.floorplan.json";
        m_window = std::make_unique<MainWindow>(QString::fromLatin1(FLOOR_BINARY_DIR) + "/tests/editor/scratch/widgets-recovery");
        QVERIFY(m_window->openFile(QString::fromStdString(input)));
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QCoreApplication::processEvents();
        QVERIFY(view());
        QCOMPARE(view()->floorScene()->floorId(), std::string("F0"));
    }

    void cleanup() {
        // Nothing may ask about unsaved changes while the window closes.
        QString error;
        m_window->document()->undoStack()->clear();
        m_window.reset();
    }

    void drawWallsByClicksThenUndoAndRedo() {
        m_window->selectTool(QStringLiteral("Wall"));
        const std::size_t before = floor0().walls.size();
        // Slightly off the grid: snapping puts the points on the 0.1 m grid and at 15° steps.
        click({2.02, 2.03});
        click({6.01, 2.04});
        click({6.03, 5.98});
        QTest::keyClick(view()->viewport(), Qt::Key_Escape);
        QCOMPARE(floor0().walls.size(), before + 2);
        const Wall& first = floor0().walls[before];
        const Wall& second = floor0().walls[before + 1];
        QCOMPARE(first.start.x, 2.0);
        QCOMPARE(first.start.y, 2.0);
        QCOMPARE(first.end.y, 2.0);  // a horizontal wall stays exactly horizontal
        QCOMPARE(second.start, first.end);
        QCOMPARE(second.end.x, first.end.x);  // and a vertical one exactly vertical
        QVERIFY(document().isDirty());

        trigger("undo");
        QCOMPARE(floor0().walls.size(), before + 1);
        trigger("undo");
        QCOMPARE(floor0().walls.size(), before);
        QVERIFY(!document().isDirty());
        trigger("redo");
        trigger("redo");
        QCOMPARE(floor0().walls.size(), before + 2);
    }

    void typedLengthPlacesTheNextPoint() {
        m_window->selectTool(QStringLiteral("Wall"));
        const std::size_t before = floor0().walls.size();
        click({2, 6});
        QTest::mouseMove(view()->viewport(), at({5, 6}));
        QTest::keyClicks(view()->viewport(), QStringLiteral("3.5"));
        QTest::keyClick(view()->viewport(), Qt::Key_Return);
        QTest::keyClick(view()->viewport(), Qt::Key_Escape);
        QCOMPARE(floor0().walls.size(), before + 1);
        QCOMPARE(floor0().walls.back().end.x, 5.5);
        QCOMPARE(floor0().walls.back().end.y, 6.0);
    }

    void doorToolDropsADoorOntoTheWall() {
        m_window->selectTool(QStringLiteral("Door"));
        const std::size_t before = floor0().walls[1].doors.size();  // F0-wall-2 runs from (10, 0) to (10, 8)
        QTest::mouseMove(view()->viewport(), at({10.02, 3.0}));
        click({10.02, 3.0});
        QCOMPARE(floor0().walls[1].doors.size(), before + 1);
        const Door& door = floor0().walls[1].doors.back();
        QVERIFY(std::abs(door.offset + door.width / 2 - 3.0) < 0.05);
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{door.id});
    }

    void selectAndEditAPropertyInThePanel() {
        m_window->selectTool(QStringLiteral("Select"));
        click({10.0, 6.5});  // on F0-wall-2
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"F0-wall-2"});
        auto* panel = m_window->findChild<PropertyPanel*>();
        QVERIFY(panel);
        auto* thickness = panel->table()->findChild<QLineEdit*>(QStringLiteral("thickness"));
        QVERIFY(thickness);
        thickness->selectAll();
        QTest::keyClicks(thickness, QStringLiteral("0.45"));
        QTest::keyClick(thickness, Qt::Key_Return);
        QCOMPARE(floor0().walls[1].thickness, 0.45);
        QCOMPARE(document().undoStack()->count(), 1);

        // A bad value changes nothing and the panel shows the model's value again.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        thickness = panel->table()->findChild<QLineEdit*>(QStringLiteral("thickness"));
        thickness->selectAll();
        QTest::keyClicks(thickness, QStringLiteral("thick"));
        QTest::keyClick(thickness, Qt::Key_Return);
        QCOMPARE(floor0().walls[1].thickness, 0.45);
        QCOMPARE(document().undoStack()->count(), 1);
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // the table's old editors
        QCOMPARE(panel->table()->findChild<QLineEdit*>(QStringLiteral("thickness"))->text(), QStringLiteral("0.45"));

        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        auto* material = panel->table()->findChild<QComboBox*>(QStringLiteral("material"));
        QVERIFY(material);
        material->setCurrentText(QStringLiteral("glass"));
        emit material->textActivated(QStringLiteral("glass"));
        QCOMPARE(floor0().walls[1].material, WallMaterial::Glass);
        trigger("undo");
        QCOMPARE(floor0().walls[1].material, WallMaterial::Concrete);
    }

    void selectAWalkInThePlanAndEditAWaypointInThePanel() {
        const std::string input = std::string(FLOOR_SOURCE_DIR) + "/tests/editor/cases/edit-walk/input.floorplan.json";
        QVERIFY(m_window->openFile(QString::fromStdString(input)));
        QCoreApplication::processEvents();
        QCOMPARE(view()->floorScene()->floorId(), std::string("F0"));
        m_window->selectTool(QStringLiteral("Select"));
        click({3.0, 4.05});  // on the band of walk-1, between its first two waypoints
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"walk-1"});
        auto* panel = m_window->findChild<PropertyPanel*>();
        QVERIFY(panel);
        auto* scans = panel->table()->findChild<QLineEdit*>(QStringLiteral("scans"));
        QVERIFY(scans);
        QCOMPARE(scans->text(), QStringLiteral("3"));
        QVERIFY(scans->isReadOnly());
        auto* waypoints = panel->table()->findChild<QLineEdit*>(QStringLiteral("waypoints"));
        QVERIFY(waypoints);
        QCOMPARE(waypoints->text(), QStringLiteral("0: 1, 4; 6000: 8, 4; 9000: 8, 7"));
        const std::vector<WifiScan> scansBefore = document().building().walks[0].scans;

        waypoints->selectAll();
        QTest::keyClicks(waypoints, QStringLiteral("0: 1, 4; 6000: 8, 4.5; 9000: 8, 7"));
        QTest::keyClick(waypoints, Qt::Key_Return);
        const ReferenceWalk& walk = document().building().walks[0];
        QCOMPARE(walk.waypoints[1].position, (Vec2{8.0, 4.5}));
        QCOMPARE(walk.scans, scansBefore);
        QCOMPARE(document().undoStack()->count(), 1);

        // Times that do not ascend are refused with the reason in the status bar.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        waypoints = panel->table()->findChild<QLineEdit*>(QStringLiteral("waypoints"));
        waypoints->selectAll();
        QTest::keyClicks(waypoints, QStringLiteral("0: 1, 4; 6000: 8, 4.5; 5000: 8, 7"));
        QTest::keyClick(waypoints, Qt::Key_Return);
        QCOMPARE(document().undoStack()->count(), 1);
        QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("times must ascend")));
        QCOMPARE(document().building().walks[0].waypoints[2].timeMs, 9000);

        // Moving the walk with the mouse shifts every waypoint; undo puts it back.
        QTest::mousePress(view()->viewport(), Qt::LeftButton, {}, at({3.0, 4.05}));
        QTest::mouseMove(view()->viewport(), at({4.0, 5.05}));
        QTest::mouseRelease(view()->viewport(), Qt::LeftButton, {}, at({4.0, 5.05}));
        QCOMPARE(document().building().walks[0].waypoints[0].position, (Vec2{2.0, 5.0}));
        QCOMPARE(document().building().walks[0].waypoints[2].position, (Vec2{9.0, 8.0}));
        trigger("undo");
        QCOMPARE(document().building().walks[0].waypoints[0].position, (Vec2{1.0, 4.0}));

        // Dragging one waypoint of the selected walk moves only that one; its time stays.
        QTest::mousePress(view()->viewport(), Qt::LeftButton, {}, at({8.0, 4.5}));
        QTest::mouseMove(view()->viewport(), at({8.5, 4.0}));
        QTest::mouseRelease(view()->viewport(), Qt::LeftButton, {}, at({8.5, 4.0}));
        QCOMPARE(document().building().walks[0].waypoints[1], (Waypoint{6000, {8.5, 4.0}}));
        QCOMPARE(document().building().walks[0].waypoints[0].position, (Vec2{1.0, 4.0}));
    }

    void walkToolSpacesWaypointTimesByWalkingSpeed() {
        m_window->selectTool(QStringLiteral("walk"));
        click({2.0, 2.0});
        click({5.0, 2.0});
        click({5.0, 6.0});
        QTest::keyClick(view()->viewport(), Qt::Key_Return);
        QCOMPARE(document().building().walks.size(), std::size_t{1});
        const ReferenceWalk& walk = document().building().walks.front();
        QCOMPARE(walk.floor, std::string("F0"));
        QCOMPARE(walk.phoneHeight, 1.2);
        // 3 m and 4 m at 1.2 m/s.
        QCOMPARE(walk.waypoints, (std::vector<Waypoint>{{0, {2, 2}}, {2500, {5, 2}}, {5833, {5, 6}}}));
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{walk.id});
        trigger("undo");
        QVERIFY(document().building().walks.empty());
    }

    void renamingAFloorInTheFloorsPanelKeepsItShown() {
        m_window->setCurrentFloor("F1");
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // the table's old editors
        auto* floors = m_window->findChild<FloorsPanel*>();
        QVERIFY(floors);
        auto* id = floors->findChild<QLineEdit*>(QStringLiteral("id"));
        QVERIFY(id);
        QCOMPARE(id->text(), QStringLiteral("F1"));
        id->selectAll();
        QTest::keyClicks(id, QStringLiteral("L1"));
        QTest::keyClick(id, Qt::Key_Return);
        QVERIFY(findFloor(document().building(), "L1"));
        QCOMPARE(m_window->currentFloor(), std::string("L1"));
        QCOMPARE(floors->currentFloor(), std::string("L1"));
        QCOMPARE(document().undoStack()->count(), 1);

        // An id in use is refused and the panel shows the floor's id again.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        id = floors->findChild<QLineEdit*>(QStringLiteral("id"));
        id->selectAll();
        QTest::keyClicks(id, QStringLiteral("F0"));
        QTest::keyClick(id, Qt::Key_Return);
        QCOMPARE(document().undoStack()->count(), 1);
        QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("already used")));

        trigger("undo");
        QVERIFY(findFloor(document().building(), "F1"));
        QCOMPARE(m_window->currentFloor(), std::string("F1"));
    }

    void withNothingSelectedThePanelEditsTheBuilding() {
        auto* panel = m_window->findChild<PropertyPanel*>();
        QVERIFY(panel);
        const Building before = document().building();
        auto edit = [&](const char* key, const QString& text) {
            QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // the table's old editors
            auto* field = panel->table()->findChild<QLineEdit*>(QString::fromLatin1(key));
            QVERIFY2(field, key);
            field->selectAll();
            QTest::keyClicks(field, text);
            QTest::keyClick(field, Qt::Key_Return);
        };
        edit("name", QStringLiteral("Annex"));
        edit("northAngle", QStringLiteral("12.5"));
        edit("groundAltitude", QStringLiteral("231"));
        edit("georeference.origin.latitude", QStringLiteral("47.5"));
        edit("georeference.origin.longitude", QStringLiteral("8.25"));
        edit("georeference.origin.rotation", QStringLiteral("-30"));
        edit("georeference.origin.latitude", QStringLiteral("120"));  // refused: out of range
        const Building& building = document().building();
        QCOMPARE(building.name, std::string("Annex"));
        QCOMPARE(building.northAngleDeg, 12.5);
        QCOMPARE(building.groundAltitude, 231.0);
        QVERIFY(building.georeference.origin);
        QCOMPARE(building.georeference.origin->latitude, 47.5);
        QCOMPARE(building.georeference.origin->longitude, 8.25);
        QCOMPARE(building.georeference.origin->rotationDeg, -30.0);
        QCOMPARE(document().undoStack()->count(), 6);
        for (int i = 0; i < 6; ++i) trigger("undo");
        QVERIFY(document().building() == before);
    }

    void boxSelectThenDragIsOneUndoStep() {
        m_window->selectTool(QStringLiteral("Select"));
        // A click inside the room selects it; a box dragged from inside it selects what it encloses:
        // the access point at (5, 4) only.
        click({3.0, 5.0});
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"F0-room-1"});
        QTest::keyClick(view()->viewport(), Qt::Key_Escape);  // (dragging a selected room would move it)
        QVERIFY(view()->floorScene()->selectedIds().empty());
        QTest::mousePress(view()->viewport(), Qt::LeftButton, {}, at({4.2, 4.8}));
        QTest::mouseMove(view()->viewport(), at({5.8, 3.2}));
        QTest::mouseRelease(view()->viewport(), Qt::LeftButton, {}, at({5.8, 3.2}));
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"ap-1"});
        // Drag it 2 m to the right in several mouse moves.
        QTest::mousePress(view()->viewport(), Qt::LeftButton, {}, at({5.0, 4.0}));
        for (int i = 1; i <= 4; ++i) QTest::mouseMove(view()->viewport(), at({5.0 + 0.5 * i, 4.0}));
        QTest::mouseRelease(view()->viewport(), Qt::LeftButton, {}, at({7.0, 4.0}));
        const auto ap = std::get<AccessPoint>(findElement(document().building(), "ap-1")->value);
        QVERIFY(std::abs(ap.position->x - 7.0) < 0.11);  // within one grid step of the mouse
        QCOMPARE(ap.position->y, 4.0);
        QCOMPARE(document().undoStack()->count(), 1);
        trigger("undo");
        QCOMPARE(std::get<AccessPoint>(findElement(document().building(), "ap-1")->value).position->x, 5.0);
    }

    void backgroundDragsAndTurnsOnlyWhenUnlocked() {
        FloorBackground background;
        background.path = "plan.png";
        background.width = 10;
        background.height = 8;
        QVERIFY(setFloorBackground(document(), "F0", background).isEmpty());  // locked by default
        document().undoStack()->clear();
        m_window->selectTool(QStringLiteral("Move background"));
        auto drag = [&](Vec2 from, std::vector<Vec2> through, Qt::KeyboardModifiers modifiers = {}) {
            QTest::mousePress(view()->viewport(), Qt::LeftButton, modifiers, at(from));
            for (Vec2 p : through) QTest::mouseMove(view()->viewport(), at(p));
            QTest::mouseRelease(view()->viewport(), Qt::LeftButton, modifiers, at(through.back()));
        };
        drag({5.0, 4.0}, {{6.0, 4.0}, {7.0, 4.0}});
        QCOMPARE(floor0().background->position.x, 0.0);
        QCOMPARE(document().undoStack()->count(), 0);

        QVERIFY(setFloorProperty(document(), "F0", "background.locked", "false").isEmpty());
        document().undoStack()->clear();
        drag({5.0, 4.0}, {{5.5, 4.0}, {6.0, 4.0}, {6.5, 4.0}, {7.0, 4.0}});
        QVERIFY(std::abs(floor0().background->position.x - 2.0) < 0.05);
        QVERIFY(std::abs(floor0().background->position.y) < 0.05);
        QCOMPARE(document().undoStack()->count(), 1);
        // Alt + drag a quarter turn about the image centre (now at 7, 4).
        drag({10.0, 4.0}, {{9.0, 6.0}, {7.0, 7.0}}, Qt::AltModifier);
        QVERIFY(std::abs(floor0().background->rotationDeg - 90.0) < 1e-9);
        QCOMPARE(document().undoStack()->count(), 2);
        trigger("undo");
        QCOMPARE(floor0().background->rotationDeg, 0.0);
        trigger("undo");
        QCOMPARE(floor0().background->position.x, 0.0);
    }

    void draggingACornerOfTheSelectedWallMovesOnlyThatCorner() {
        m_window->selectTool(QStringLiteral("Select"));
        click({10.0, 6.5});
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"F0-wall-2"});
        QTest::mousePress(view()->viewport(), Qt::LeftButton, {}, at({10.0, 8.0}));
        for (int i = 1; i <= 3; ++i) QTest::mouseMove(view()->viewport(), at({10.0 + 0.3 * i, 8.0 + 0.3 * i}));
        QTest::mouseRelease(view()->viewport(), Qt::LeftButton, {}, at({10.9, 8.9}));
        const Wall& wall = floor0().walls[1];
        QCOMPARE(wall.start, (Vec2{10.0, 0.0}));
        QVERIFY(distance(wall.end, {10.9, 8.9}) < 0.08);
        QCOMPARE(floor0().walls[2].start, (Vec2{10.0, 8.0}));  // the neighbour stays
        QCOMPARE(document().undoStack()->count(), 1);
    }

    void deleteAndPasteOntoAnotherFloor() {
        m_window->selectTool(QStringLiteral("Select"));
        click({5.0, 4.0});
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"ap-1"});
        QTest::keyClick(view()->viewport(), Qt::Key_C, Qt::ControlModifier);
        m_window->setCurrentFloor("F1");
        QTest::keyClick(view()->viewport(), Qt::Key_V, Qt::ControlModifier);
        const auto pasted = findElement(document().building(), "ap-2");
        QVERIFY(pasted);
        QCOMPARE(std::get<AccessPoint>(pasted->value).floor, std::string("F1"));
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"ap-2"});
        QTest::keyClick(view()->viewport(), Qt::Key_Delete);
        QVERIFY(!findElement(document().building(), "ap-2"));
        QCOMPARE(document().undoStack()->count(), 2);
    }

    void buildInTheBackgroundThenShowMeshAndRoute() {
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);  // delivered through the event loop
        QVERIFY2(m_window->builtMap()->ok, m_window->builtMap()->summary.c_str());
        QVERIFY(!view()->floorScene()->navMeshOverlay().empty());
        // The drawn access point has no references: the empiric model predicts it all the same.
        QVERIFY2(QString::fromStdString(m_window->builtMap()->summary).contains(QStringLiteral("1 modelled access points (1 empiric)")),
                 m_window->builtMap()->summary.c_str());
        const std::vector<int> heard = m_window->builtMap()->audibleAccessPoints(-80.0);
        QVERIFY(*std::max_element(heard.begin(), heard.end()) == 1);
        m_window->selectTool(QStringLiteral("Route"));
        click({2.0, 6.0});
        click({8.0, 2.0});
        const QPolygonF& route = view()->floorScene()->routeOverlay();
        QVERIFY(route.size() >= 2);
        QVERIFY(QLineF(route.front(), toScene({2.0, 6.0})).length() < 0.5);
        QVERIFY(QLineF(route.back(), toScene({8.0, 2.0})).length() < 0.5);
        // The heatmap of the selected access point covers the floor's mesh.
        m_window->selectTool(QStringLiteral("Select"));
        trigger("heatmap");
        click({5.0, 4.0});
        QCOMPARE(view()->floorScene()->selectedIds(), std::vector<std::string>{"ap-1"});
        QCOMPARE(view()->floorScene()->heatmapCells(), view()->floorScene()->navMeshOverlay().size());
        QCOMPARE(document().undoStack()->count(), 0);  // building, routing and overlays change nothing
    }

    void importingAnImdfFolderGivesAnUnsavedDocumentShownFloorByFloor() {
        QVERIFY(m_window->importGeoJsonPath(QStringLiteral(FLOOR_SOURCE_DIR "/tests/data/geojson/imdf-venue")));
        const Building& building = document().building();
        QCOMPARE(building.floors.size(), std::size_t{2});
        QCOMPARE(building.floors[0].id, std::string("G"));
        QCOMPARE(building.elevators.size(), std::size_t{1});
        QVERIFY(document().isDirty());
        QVERIFY(m_window->windowTitle().contains(QLatin1Char('*')));
        QCOMPARE(view()->floorScene()->floorId(), std::string("G"));
        QVERIFY(!building.floors[0].walls.empty());
        m_window->setCurrentFloor("1");
        QCOMPARE(view()->floorScene()->floorId(), std::string("1"));
        QVERIFY(!hasErrors(document().diagnostics()));
    }

    void coverageOverlayCountsTheAccessPointsHeard() {
        // The office's 8 access points are fitted to its reference measurements in the build.
        QVERIFY(m_window->openFile(QStringLiteral(FLOOR_SOURCE_DIR "/samples/office/office.floorplan.json")));
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);
        QVERIFY2(m_window->builtMap()->ok, m_window->builtMap()->summary.c_str());
        QCOMPARE(view()->floorScene()->heatmapCells(), std::size_t{0});
        trigger("coverage");
        QVERIFY(!view()->floorScene()->navMeshOverlay().empty());
        QCOMPARE(view()->floorScene()->heatmapCells(), view()->floorScene()->navMeshOverlay().size());
        const std::vector<int> heard = m_window->builtMap()->audibleAccessPoints(-80.0);
        const std::vector<int> heardWeakly = m_window->builtMap()->audibleAccessPoints(-100.0);
        QCOMPARE(heard.size(), m_window->builtMap()->bundle.navMesh().vertices.size());
        // Somewhere four or more are heard (green), and a stricter threshold never hears more.
        QVERIFY(*std::max_element(heard.begin(), heard.end()) >= kGoodCoverage);
        for (std::size_t v = 0; v < heard.size(); ++v) QVERIFY(heard[v] <= heardWeakly[v]);
        QCOMPARE(coverageColour(kGoodCoverage + 3), coverageColour(kGoodCoverage));
        QVERIFY(coverageColour(0) != coverageColour(kGoodCoverage));
        trigger("coverage");
        QCOMPARE(view()->floorScene()->heatmapCells(), std::size_t{0});
    }

    void cancelEndsABuildOfALargeBuildingInsideItsStage() {
        // 3 floors of 100 m x 100 m: several seconds of walkable surface alone.
        m_window->setDocument(std::make_unique<Document>(generateBuilding(GeneratorOptions{.floors = 3})));
        const std::string before = serializeFloorplan(document().building());
        BuildController* controller = m_window->buildController();
        QSignalSpy canceled(controller, &BuildController::canceled);
        QSignalSpy finished(controller, &BuildController::finished);
        trigger("buildMap");
        QPointer<QProgressDialog> dialog = m_window->findChild<QProgressDialog*>(QStringLiteral("buildProgress"));
        QVERIFY(dialog);
        // Running: past the validation (1 of 7 stages), inside the walkable surface.
        QTRY_VERIFY_WITH_TIMEOUT(dialog && dialog->isVisible() && dialog->value() > 100 / 7 &&
                                     dialog->labelText().contains(QStringLiteral("walkable-surface")),
                                 60000);
        QPushButton* cancel = dialog->findChild<QPushButton*>();
        QVERIFY(cancel);
        QElapsedTimer sinceCancel;
        sinceCancel.start();
        QTest::mouseClick(cancel, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(canceled.count(), 1, 60000);  // a hang guard, not a speed requirement
        qInfo("build canceled %lld ms after Cancel was pressed", static_cast<long long>(sinceCancel.elapsed()));
        QVERIFY(!controller->isRunning());
        QCOMPARE(finished.count(), 0);
        QTRY_VERIFY(!dialog || !dialog->isVisible());
        QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("canceled")));
        // Nothing of the half build is shown, and the document is as it was.
        QVERIFY(m_window->builtMap() == nullptr);
        for (const Floor& floor : document().building().floors) {
            m_window->setCurrentFloor(floor.id);
            QVERIFY(view()->floorScene()->navMeshOverlay().empty());
        }
        QCOMPARE(serializeFloorplan(document().building()), before);
        QCOMPARE(document().undoStack()->count(), 0);
        QVERIFY(!document().isDirty());

        // The next build, of a small building, runs to its end.
        const std::string small = std::string(FLOOR_SOURCE_DIR) + "/tests/editor/cases/set-properties/input.floorplan.json";
        QVERIFY(m_window->openFile(QString::fromStdString(small)));
        trigger("buildMap");
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        QCOMPARE(canceled.count(), 1);
        QVERIFY(m_window->builtMap() != nullptr);
        QVERIFY2(m_window->builtMap()->ok, m_window->builtMap()->summary.c_str());
        QVERIFY(!view()->floorScene()->navMeshOverlay().empty());
    }

    // The input limits' errors (docs/limits.md) are Issues like the validator's: listed once the
    // document is validated, pointing at their element, and still listed once when a Build is
    // refused for them.
    void inputLimitErrorsAreIssuesOnValidationAndOnARefusedBuild() {
        IssuesPanel* issues = m_window->issuesPanel();
        auto rowsOf = [issues](const QString& code) {
            QList<QTreeWidgetItem*> rows;
            for (int i = 0; i < issues->topLevelItemCount(); ++i)
                if (issues->topLevelItem(i)->text(IssuesPanel::kCode) == code) rows << issues->topLevelItem(i);
            return rows;
        };
        auto clickRow = [issues](QTreeWidgetItem* row) {
            issues->scrollToItem(row);
            QTest::mouseClick(issues->viewport(), Qt::LeftButton, {}, issues->visualItemRect(row).center());
        };

        // 101 walls through one point: 5 050 overlapping pairs on F0, more than the 4 000 allowed.
        QVERIFY(m_window->openFile(QStringLiteral(
            FLOOR_SOURCE_DIR "/tests/data/limits/floor-too-many-wall-overlaps--101-walls-through-one-point.floorplan.json")));
        QList<QTreeWidgetItem*> rows = rowsOf(QStringLiteral("floor-too-many-wall-overlaps"));
        QCOMPARE(rows.size(), 1);
        QCOMPARE(rows[0]->text(IssuesPanel::kSeverity), QStringLiteral("error"));
        QCOMPARE(rows[0]->text(IssuesPanel::kElement), QStringLiteral("F0"));
        QCOMPARE(rows[0]->text(IssuesPanel::kSource), QStringLiteral("/floors/0"));
        QVERIFY2(rows[0]->text(IssuesPanel::kMessage).contains(QStringLiteral("5050 pairs of its 101 walls overlap")),
                 qPrintable(rows[0]->text(IssuesPanel::kMessage)));
        QVERIFY(hasErrors(document().diagnostics()));

        trigger("buildMap");
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);
        QVERIFY(!m_window->builtMap()->ok);
        QVERIFY(m_window->builtMap()->bytes.empty());
        QCOMPARE(rowsOf(QStringLiteral("floor-too-many-wall-overlaps")).size(), 1);  // the build's own error is the same one

        // A room of 10 001 points on F1 of a two-floor building: the row names the room, and a
        // click shows F1 with the room selected.
        Building building = generateBuilding(GeneratorOptions{.floors = 2, .width = 40.0, .depth = 20.0, .accessPoints = 0});
        Room round;
        round.id = "round-hall";
        round.name = "Round hall";
        round.walkable = true;
        for (int i = 0; i < 10001; ++i) {
            const double a = 2.0 * std::acos(-1.0) * i / 10001.0;
            round.points.push_back({20.0 + 3.0 * std::cos(a), 10.0 + 3.0 * std::sin(a)});
        }
        building.floors[1].rooms.push_back(round);
        QVERIFY(!hasErrors(validateBuilding(building)));
        m_window->setDocument(std::make_unique<Document>(std::move(building)));
        rows = rowsOf(QStringLiteral("polygon-too-many-points"));
        QCOMPARE(rows.size(), 1);
        QCOMPARE(rows[0]->text(IssuesPanel::kElement), QStringLiteral("round-hall"));
        QVERIFY2(rows[0]->text(IssuesPanel::kSource).startsWith(QStringLiteral("/floors/1/rooms/")),
                 qPrintable(rows[0]->text(IssuesPanel::kSource)));
        QVERIFY(rows[0]->text(IssuesPanel::kMessage).contains(QStringLiteral("10001 points")));
        m_window->setCurrentFloor("F0");
        clickRow(rows[0]);
        QCOMPARE(m_window->currentFloor(), std::string("F1"));
        QCOMPARE(m_window->currentScene()->selectedIds(), std::vector<std::string>{"round-hall"});

        // Removing the room (an edit) clears the issue: the limits are counted again after each
        // change (the live validation runs 300 ms after the last one).
        m_window->currentScene()->setSelectedIds({"round-hall"});
        QTest::keyClick(view()->viewport(), Qt::Key_Delete);
        QVERIFY(!findElement(document().building(), "round-hall"));
        QTRY_COMPARE(rowsOf(QStringLiteral("polygon-too-many-points")).size(), 0);
        QVERIFY(!hasErrors(document().diagnostics()));
    }

    void ilcSiteImportsOpensBuildsAndSavesByteIdentical() {
        // Real data (a five-floor mall of the Indoor Location Competition), kept beside the repository.
        const QString root = QDir::cleanPath(QString::fromLatin1(FLOOR_SOURCE_DIR) + "/../shared/data/msilc-site1");
        if (!QFileInfo::exists(root)) QSKIP(qPrintable(root + " is absent: the real ILC site is not on this machine"));
        QElapsedTimer clock;
        clock.start();
        IlcSiteImport imported = importIlcSite(root);
        const qint64 importMs = clock.elapsed();
        QVERIFY2(imported.document, qPrintable(imported.error));
        const Building& building = imported.document->building();
        QVERIFY(imported.document->isDirty());  // nothing on disk holds it yet

        // The same as the library's importer gives, element for element.
        IlcLayoutOptions options;
        options.outputDirectory = root.toStdString();
        const ImportResult direct = importIlcLayout(imported.floorFolders, options);
        QVERIFY(direct.building);
        QCOMPARE(serializeFloorplan(building), serializeFloorplan(*direct.building));
        std::size_t rooms = 0, walls = 0;
        for (const Floor& floor : building.floors) {
            QVERIFY2(floor.rooms.size() >= 50, floor.id.c_str());  // shops of a mall
            QVERIFY2(floor.walls.size() >= floor.rooms.size(), floor.id.c_str());
            rooms += floor.rooms.size();
            walls += floor.walls.size();
        }
        QCOMPARE(building.floors.size(), std::size_t{5});
        QVERIFY(!hasErrors(validateBuilding(building)));
        qInfo("ILC site: %zu floors, %zu rooms, %zu walls, imported in %lld ms", building.floors.size(), rooms, walls,
              static_cast<long long>(importMs));

        // Every floor's plan shows its rooms and walls.
        clock.restart();
        m_window->setDocument(std::move(imported.document));
        const qint64 openMs = clock.elapsed();
        for (const Floor& floor : document().building().floors) {
            m_window->setCurrentFloor(floor.id);
            QCOMPARE(view()->floorScene()->floorId(), floor.id);
            QSet<QString> shown;
            for (QGraphicsItem* item : view()->floorScene()->items()) shown.insert(item->data(FloorScene::kIdRole).toString());
            for (const Room& room : floor.rooms) QVERIFY2(shown.contains(QString::fromStdString(room.id)), room.id.c_str());
            for (const Wall& wall : floor.walls) QVERIFY2(shown.contains(QString::fromStdString(wall.id)), wall.id.c_str());
        }
        qInfo("ILC site opened in %lld ms, every floor's plan shown after %lld ms", static_cast<long long>(openMs),
              static_cast<long long>(clock.elapsed()));

        // The whole site builds (a few seconds; the bound is a hang guard).
        QSignalSpy finished(m_window->buildController(), &BuildController::finished);
        clock.restart();
        trigger("buildMap");
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 90000);
        qInfo("ILC site built in %lld ms: %s", static_cast<long long>(clock.elapsed()), m_window->builtMap()->summary.c_str());
        QVERIFY2(m_window->builtMap()->ok, m_window->builtMap()->summary.c_str());
        QVERIFY(!view()->floorScene()->navMeshOverlay().empty());

        // Saved, loaded and saved again: the same bytes.
        QTemporaryDir scratch;
        QVERIFY(scratch.isValid());
        const QString first = scratch.filePath(QStringLiteral("site1.floorplan.json"));
        const QString second = scratch.filePath(QStringLiteral("again.floorplan.json"));
        QString error;
        QVERIFY2(document().save(first, &error), qPrintable(error));
        QVERIFY(!document().isDirty());
        LoadResult loaded = loadFloorplan(first.toStdString());
        QVERIFY(loaded.building);
        QVERIFY(saveFloorplan(*loaded.building, second.toStdString()));
        QFile a(first), b(second);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QByteArray bytes = a.readAll();
        QVERIFY(!bytes.isEmpty());
        QVERIFY(bytes == b.readAll());
    }

    void closingWithUnsavedChangesAsksFirst() {
        QVERIFY(setFloorProperty(document(), "F0", "name", "Changed").isEmpty());
        QString text;
        answerNextMessageBox(QMessageBox::Cancel, &text);
        QVERIFY(!m_window->close());
        QVERIFY(text.contains("unsaved changes"));
        QVERIFY(m_window->isVisible());
        QCOMPARE(findFloor(document().building(), "F0")->name, std::string("Changed"));
    }

    void recoveryIsOfferedAndRestoresUnsavedWork() {
        const QString recovery = QString::fromLatin1(FLOOR_BINARY_DIR) + "/tests/editor/scratch/widgets-recovery";
        RecoveryStore store(recovery);
        for (const RecoveryEntry& entry : store.entries()) store.discard(entry.documentPath);
        Building building = document().building();
        building.name = "Recovered building";
        const QString path = QString::fromLatin1(FLOOR_BINARY_DIR) + "/tests/editor/scratch/lost.floorplan.json";
        QVERIFY(store.write(building, path));
        answerNextMessageBox(QMessageBox::Yes);
        QVERIFY(m_window->offerRecovery());
        QCOMPARE(document().building().name, std::string("Recovered building"));
        QCOMPARE(document().filePath(), QFileInfo(path).absoluteFilePath());
        QVERIFY(document().isDirty());  // recovered work is not saved yet
        store.discard(path);
    }

    // Issue 17 point 5: a DXF as a floor's background, drawn as lines where its coordinates put
    // it (office-r2000.dxf is in mm: 10 m x 6.05 m), then calibrated with the Calibrate tool like an
    // image: two clicks 10 m apart on the drawing, "5 m" typed, the lines come out half as large.
    void dxfBackgroundIsDrawnAsLinesAndCalibratedLikeAnImage() {
        const QString dxf = QString::fromLatin1(FLOOR_SOURCE_DIR) + "/tests/data/dxf/office-r2000.dxf";
        QString error;
        QVERIFY2(m_window->setBackgroundFile("F0", dxf, &error), qPrintable(error));
        QVERIFY(m_window->statusBar()->currentMessage().contains("mm converted to metres"));
        const FloorBackground& background = *floor0().background;
        QCOMPARE(background.position.x, 0.0);
        QCOMPARE(background.position.y, 0.0);
        QCOMPARE(background.width, 10.0);
        QVERIFY(std::abs(background.height - 6.05) < 1e-9);
        QCoreApplication::processEvents();
        // The scene's background item: the drawing's lines, one pixel wide at any zoom.
        const auto drawnLines = [&]() -> QGraphicsPathItem* {
            for (QGraphicsItem* item : view()->floorScene()->items())
                if (auto* path = qgraphicsitem_cast<QGraphicsPathItem*>(item); path && path->zValue() == -100) return path;
            return nullptr;
        };
        // Whether a vertex of the drawn lines lies at `p` (building frame), within `tolerance`.
        const auto drawnAt = [&](QGraphicsPathItem* item, Vec2 p, double tolerance) {
            const QPainterPath& path = item->path();
            for (int i = 0; i < path.elementCount(); ++i) {
                const QPointF q = item->sceneTransform().map(QPointF(path.elementAt(i).x, path.elementAt(i).y));
                if (std::hypot(q.x() - p.x, -q.y() - p.y) < tolerance) return true;
            }
            return false;
        };
        QGraphicsPathItem* lines = drawnLines();
        QVERIFY(lines);
        QVERIFY(lines->pen().isCosmetic());
        QVERIFY(drawnAt(lines, {10.0, 6.0}, 1e-9));  // the outline's far corner
        QVERIFY(drawnAt(lines, {5.1, 1.0}, 1e-9));   // the end of the door leaf turned 90°
        QVERIFY(!drawnAt(lines, {2.55, 0.5}, 0.01));

        m_window->selectTool(QStringLiteral("Calibrate background"));
        click({0.0, 0.0});
        QTimer::singleShot(0, [] {
            auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            dialog->setDoubleValue(5.0);
            dialog->accept();
        });
        click({10.0, 0.0});
        QCoreApplication::processEvents();
        // The clicks land on whole pixels, so the scale is 5 m over what they measured: about 0.5.
        QVERIFY(std::abs(floor0().background->width - 5.0) < 0.05);
        QVERIFY(std::abs(floor0().background->height - 3.025) < 0.03);
        QVERIFY(std::abs(floor0().background->width / floor0().background->height - 10.0 / 6.05) < 1e-9);
        lines = drawnLines();
        QVERIFY(lines);
        QVERIFY(drawnAt(lines, {5.0, 3.0}, 0.05));
        QVERIFY(drawnAt(lines, {2.55, 0.5}, 0.01));
        QVERIFY(!drawnAt(lines, {10.0, 6.0}, 0.5));
        trigger("undo");
        QCOMPARE(floor0().background->width, 10.0);

        // A file that is no DXF: the reader's error, nothing changes.
        const QString broken = QString::fromLatin1(FLOOR_BINARY_DIR) + "/tests/editor/scratch/broken.dxf";
        QFile file(broken);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("this is not a drawing\n");
        file.close();
        QVERIFY(!m_window->setBackgroundFile("F0", broken, &error));
        QVERIFY2(error.contains("broken.dxf"), qPrintable(error));
        QCOMPARE(floor0().background->width, 10.0);
    }

    // At the start with a file: its recovery file is offered only when newer than the file;
    // --recover (setRecoverWithoutAsking) restores without the question; No discards it. Opening
    // a file keeps an earlier session's recovery file of an unsaved building.
    void recoveryOfTheOpenedFileIsOfferedWhenNewerThanTheFile() {
        namespace fs = std::filesystem;
        const QString recovery = QString::fromLatin1(FLOOR_BINARY_DIR) + "/tests/editor/scratch/widgets-recovery";
        RecoveryStore store(recovery);
        for (const RecoveryEntry& entry : store.entries()) store.discard(entry.documentPath);
        const fs::path plan = fs::path(FLOOR_BINARY_DIR) / "tests/editor/scratch/reopened.floorplan.json";
        fs::copy_file(fs::path(FLOOR_SOURCE_DIR) / "tests/editor/cases/set-properties/input.floorplan.json", plan,
                      fs::copy_options::overwrite_existing);
        const QString path = QString::fromStdString(plan.string());
        Building autosaved = document().building();
        autosaved.name = "Autosaved";
        QVERIFY(store.write(autosaved, {}));  // an unsaved building of an earlier session
        QVERIFY(m_window->openFile(path));
        QVERIFY(QFileInfo::exists(store.recoveryFileFor({})));
        const auto recoveryAt = [&](fs::file_time_type::duration fromDocument) {
            QVERIFY(store.write(autosaved, path));
            fs::last_write_time(store.recoveryFileFor(path).toStdString(), fs::last_write_time(plan) + fromDocument);
        };

        m_window->setRecoverWithoutAsking(true);
        recoveryAt(-std::chrono::hours(1));
        QVERIFY(!m_window->offerRecoveryOfOpenDocument());
        QVERIFY(document().building().name != "Autosaved");
        QVERIFY(QFileInfo::exists(store.recoveryFileFor(path)));  // left alone: the next autosave replaces it

        m_window->setRecoverWithoutAsking(false);
        recoveryAt(std::chrono::seconds(10));
        answerNextMessageBox(QMessageBox::No);
        QVERIFY(!m_window->offerRecoveryOfOpenDocument());
        QVERIFY(!QFileInfo::exists(store.recoveryFileFor(path)));

        recoveryAt(std::chrono::seconds(10));
        m_window->setRecoverWithoutAsking(true);
        QVERIFY(m_window->offerRecoveryOfOpenDocument());
        QCOMPARE(document().building().name, std::string("Autosaved"));
        QCOMPARE(document().filePath(), QFileInfo(path).absoluteFilePath());
        QVERIFY(document().isDirty());
        store.discard(path);
        store.discard({});
    }

    void labelPlacementKeepsThePriorityOrderAndDodgesMarkers() {
        const QTransform tenPixelsPerMetre = QTransform::fromScale(10.0, 10.0);
        const QSizeF size(40.0, 14.0);
        // A point's label listed before a room's name on the same spot: the room still wins.
        const LabelRequest poi{{0.0, 0.0}, size, {{0.0, 0.0}}, 1, {}};
        const LabelRequest room{{0.5, 0.0}, size, {{0.0, 0.0}}, 0, {}};
        std::vector<LabelPlacement> placed = placeLabels({poi, room}, {}, tenPixelsPerMetre);
        QVERIFY(!placed[0].visible);
        QVERIFY(placed[1].visible);
        // Far enough apart at this zoom: both show.
        placed = placeLabels({poi, room}, {}, QTransform::fromScale(200.0, 200.0));
        QVERIFY(placed[0].visible && placed[1].visible);
        // A room's name leaves the centre for its second position when a marker sits there...
        const LabelRequest dodging{{0.0, 0.0}, size, {{0.0, 0.0}, {0.0, -14.0}}, 0, {}};
        const QRectF marker(-0.25, -0.25, 0.5, 0.5);
        placed = placeLabels({dodging}, {marker}, tenPixelsPerMetre);
        QVERIFY(placed[0].visible);
        QCOMPARE(placed[0].offset, QPointF(0.0, -14.0));
        // ...but covers the marker rather than disappearing when every position has one.
        placed = placeLabels({dodging}, {marker, QRectF(-0.25, -1.75, 0.5, 0.5)}, tenPixelsPerMetre);
        QVERIFY(placed[0].visible);
        QCOMPARE(placed[0].offset, QPointF(0.0, 0.0));
        // A room's name waits until the room (3 x 1 m) can hold it: at 10 px/m it is 10 px high.
        const LabelRequest cupboard{{0.0, 0.0}, size, {{0.0, 0.0}}, 0, QSizeF(3.0, 1.0)};
        QVERIFY(!placeLabels({cupboard}, {}, tenPixelsPerMetre)[0].visible);
        QVERIFY(placeLabels({cupboard}, {}, QTransform::fromScale(20.0, 20.0))[0].visible);
        // Thousands of labels on one spot: exactly one shows.
        std::vector<LabelRequest> crowd(5000, poi);
        placed = placeLabels(crowd, {}, tenPixelsPerMetre);
        QCOMPARE(std::count_if(placed.begin(), placed.end(), [](const LabelPlacement& p) { return p.visible; }), std::ptrdiff_t{1});
    }

    void labelsOfNearbyPointsHideUntilZoomedIn() {
        PointOfInterest first;
        first.name = "Desk A";
        first.position = {2.0, 2.0};
        PointOfInterest second = first;
        second.name = "Desk B";
        second.position = {2.1, 2.0};  // 10 cm away
        QVERIFY(addElement(document(), first, "F0").isEmpty());
        QVERIFY(addElement(document(), second, "F0").isEmpty());
        QCoreApplication::processEvents();
        FloorScene* scene = view()->floorScene();
        view()->zoomBy(20.0 / view()->zoomFactor());  // 20 pixels per metre: the labels would overlap
        QStringList shown = scene->visibleLabels();
        QVERIFY2(shown.contains("Hall"), qPrintable(shown.join(", ")));
        QVERIFY2(shown.contains("Desk A") && !shown.contains("Desk B"), qPrintable(shown.join(", ")));
        view()->zoomBy(1000.0 / view()->zoomFactor());  // 10 cm are 100 pixels
        shown = scene->visibleLabels();
        QVERIFY2(shown.contains("Desk A") && shown.contains("Desk B") && shown.contains("ap-1"), qPrintable(shown.join(", ")));
        // Zooming back out hides the second label again.
        view()->zoomBy(20.0 / view()->zoomFactor());
        QVERIFY(!scene->visibleLabels().contains("Desk B"));
    }

    void walkLabelsTakePartInTheLabelPlacement() {
        const std::string input = std::string(FLOOR_SOURCE_DIR) + "/tests/editor/cases/edit-walk/input.floorplan.json";
        QVERIFY(m_window->openFile(QString::fromStdString(input)));
        QCoreApplication::processEvents();
        FloorScene* scene = view()->floorScene();
        view()->zoomBy(20.0 / view()->zoomFactor());
        QVERIFY2(scene->visibleLabels().contains("walk-1"), qPrintable(scene->visibleLabels().join(", ")));
        const auto walkLabelRect = [&] {
            for (QGraphicsItem* item : scene->items())
                if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item); text && text->text() == "walk-1")
                    return text->deviceTransform(view()->viewportTransform()).mapRect(text->boundingRect());
            return QRectF();
        };
        const QRectF alone = walkLabelRect();
        // A point of interest whose name lies where the walk's id would go first (up and to the
        // right of the first waypoint): the id moves to a free spot instead of covering it.
        const Vec2 first = document().building().walks[0].waypoints.front().position;
        PointOfInterest kiosk;
        kiosk.name = "Information kiosk";
        kiosk.position = {first.x + 1.2, first.y + 1.3};
        QVERIFY(addElement(document(), kiosk, "F0").isEmpty());
        QCoreApplication::processEvents();
        view()->zoomBy(20.0 / view()->zoomFactor());
        const QStringList shown = scene->visibleLabels();
        QVERIFY2(shown.contains("walk-1") && shown.contains("Information kiosk"), qPrintable(shown.join(", ")));
        QVERIFY(walkLabelRect() != alone);  // moved off its first spot
        std::vector<std::pair<QString, QRectF>> rects;
        for (QGraphicsItem* item : scene->items()) {
            auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item);
            if (!text || !text->isVisible()) continue;
            rects.emplace_back(text->text(), text->deviceTransform(view()->viewportTransform()).mapRect(text->boundingRect()));
        }
        for (std::size_t a = 0; a < rects.size(); ++a)
            for (std::size_t b = a + 1; b < rects.size(); ++b)
                QVERIFY2(!rects[a].second.intersects(rects[b].second),
                         qPrintable(rects[a].first + QStringLiteral(" covers ") + rects[b].first));
    }

    void toolsAreNamedInWordsAndDrawingOptionsHaveTheirOwnRow() {
        const QList<QPair<QString, QString>> named{{"poi", "POI"},           {"access-point", "Access point"},
                                                   {"beacon", "Beacon"},     {"reference", "Reference"},
                                                   {"ground-truth", "Ground truth"}, {"walk", "Walk"}};
        auto* tools = m_window->findChild<QToolBar*>(QStringLiteral("tools"));
        QVERIFY(tools);
        for (const auto& [key, label] : named) {
            QAction* action = m_window->findChild<QAction*>(QStringLiteral("tool ") + key);
            QVERIFY2(action, qPrintable(key));
            QCOMPARE(action->text(), label);
            QVERIFY(tools->actions().contains(action));
            // The key still selects the tool, and the button shows it.
            m_window->selectTool(key);
            QVERIFY(action->isChecked());
            QCOMPARE(view()->tool()->name(), key);
        }
        for (QAction* action : tools->actions())
            QVERIFY2(action->text().isEmpty() || action->text().front().isUpper(), qPrintable(action->text()));
        auto* drawing = m_window->findChild<QToolBar*>(QStringLiteral("drawing"));
        QVERIFY(drawing);
        QVERIFY(m_window->toolBarBreak(drawing));
        // At the window's 1400 pixels every option of the row is on screen, none behind the » menu.
        m_window->resize(1400, 900);
        QCoreApplication::processEvents();
        for (const char* name : {"wallThickness", "wallMaterial"}) {
            auto* widget = drawing->findChild<QWidget*>(QString::fromLatin1(name));
            QVERIFY2(widget && widget->isVisible(), name);
            QVERIFY(drawing->rect().contains(widget->geometry()));
        }
    }

    void floorScenesAreDrawnWhenFirstShownAndShowTheirOwnFloor() {
        QVERIFY(m_window->openFile(QString::fromLatin1(FLOOR_SOURCE_DIR "/samples/museum/museum.floorplan.json")));
        QCoreApplication::processEvents();
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        const std::vector<Floor>& floors = document().building().floors;
        QVERIFY(floors.size() >= 3);
        const QList<FloorView*> views = m_window->findChildren<FloorView*>();
        QCOMPARE(static_cast<std::size_t>(views.size()), floors.size());
        QCOMPARE(std::count_if(views.begin(), views.end(), [](FloorView* v) { return v->floorScene()->isBuilt(); }), std::ptrdiff_t{1});
        QVERIFY(view()->floorScene()->isBuilt());
        // A change on a floor not shown yet is there when it is shown.
        PointOfInterest desk;
        desk.name = "Late desk";
        desk.position = {1.0, 1.0};
        QVERIFY(addElement(document(), desk, floors.back().id).isEmpty());
        for (auto floor = floors.rbegin(); floor != floors.rend(); ++floor) {
            m_window->setCurrentFloor(floor->id);
            QCoreApplication::processEvents();
            FloorScene* scene = view()->floorScene();
            QCOMPARE(scene->floorId(), floor->id);
            QVERIFY(scene->isBuilt());
            QSet<QString> ids;
            for (QGraphicsItem* item : scene->items()) ids.insert(item->data(FloorScene::kIdRole).toString());
            for (const Floor& other : floors)
                for (const Wall& wall : other.walls)
                    QCOMPARE(ids.contains(QString::fromStdString(wall.id)), other.id == floor->id);
            QCOMPARE(scene->visibleLabels().contains("Late desk"), floor->id == floors.back().id);
            // Fitted when first drawn: the whole floor is in the view.
            QVERIFY(view()->mapToScene(view()->viewport()->rect()).boundingRect().contains(scene->contentRect()));
            // ...and its lowest edge stays above the scale bar in the bottom-left corner.
            QVERIFY(view()->mapFromScene(scene->contentRect().bottomLeft()).y() <= view()->viewport()->height() - 30);
        }
    }

    void largeFloorsShowTheirWallsJoinedOnceTheWorkerIsDone() {
        Building building;
        building.id = "grid";
        Floor floor;
        floor.id = "F0";
        for (std::size_t i = 0; i < FloorScene::kWallsJoinedInBackground + 20; ++i) {
            Wall wall;
            wall.id = "w" + std::to_string(i);
            const double x = static_cast<double>(i % 20) * 3.0, y = static_cast<double>(i / 20) * 3.0;
            wall.start = {x, y};
            wall.end = {x + 3.0, y};  // chains of walls along each row, joined end to end
            floor.walls.push_back(wall);
        }
        building.floors.push_back(floor);
        m_window->setDocument(std::make_unique<Document>(building));
        FloorScene* scene = view()->floorScene();
        QVERIFY(scene->wallJoinsPending());
        QTRY_VERIFY_WITH_TIMEOUT(!scene->wallJoinsPending(), 20000);
        const FloorFootprints joined = computeWallFootprints(floor);
        QCOMPARE(joined.walls.size(), floor.walls.size());
        std::size_t checked = 0;
        for (QGraphicsItem* item : scene->items()) {
            auto* path = dynamic_cast<QGraphicsPathItem*>(item);
            if (!path || item->data(FloorScene::kIdRole).toString() != QStringLiteral("w21")) continue;
            QCOMPARE(path->path().boundingRect(), toScene(joined.walls[21].outline).boundingRect());
            ++checked;
        }
        QCOMPARE(checked, std::size_t{1});
        // A room added later reuses the joins: nothing is pending.
        Room room;
        room.name = "Hall";
        room.points = {{0, 0}, {6, 0}, {6, 3}, {0, 3}};
        QVERIFY(addElement(document(), room, "F0").isEmpty());
        QVERIFY(!view()->floorScene()->wallJoinsPending());
    }

    void cameraFramingShowsTheWholeBuildingWithATightDepthRange() {
        // A long flat building, seen from the view's default angles.
        const QVector3D low(0, 0, 0), high(40, 14, 8.5);
        const QVector3D centre = (low + high) / 2.0f;
        const float radius = (high - low).length() / 2.0f;
        const float yaw = -35.0f * 3.14159265f / 180.0f, pitch = 35.0f * 3.14159265f / 180.0f;
        const QVector3D towardsEye(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
        std::vector<QVector3D> corners;
        for (int corner = 0; corner < 8; ++corner)
            corners.emplace_back((corner & 1) ? high.x() : low.x(), (corner & 2) ? high.y() : low.y(), (corner & 4) ? high.z() : low.z());
        for (const float aspect : {0.5f, 1.0f, 1.41f, 2.5f}) {
            const CameraFrame frame = frameView(corners, towardsEye, QVector3D(0, 0, 1), 40.0f, aspect);
            QMatrix4x4 projection, view;
            projection.perspective(40.0f, aspect, 0.1f, 1000.0f);
            const QVector3D eye = frame.target + frame.distance * towardsEye;
            view.lookAt(eye, frame.target, QVector3D(0, 0, 1));
            // Every corner projects inside the picture, one comes close to its edge (no waste),
            // and the picture is balanced: as much room left as right, above as below.
            float left = 1, right = -1, bottom = 1, top = -1;
            for (const QVector3D& p : corners) {
                const QVector3D ndc = (projection * view).map(p);
                left = std::min(left, ndc.x());
                right = std::max(right, ndc.x());
                bottom = std::min(bottom, ndc.y());
                top = std::max(top, ndc.y());
            }
            const QString extent = QStringLiteral("%1 %2 %3 %4").arg(left).arg(right).arg(bottom).arg(top);
            QVERIFY2(left >= -1.0f && right <= 1.0f && bottom >= -1.0f && top <= 1.0f, qPrintable(extent));
            QVERIFY2(std::max(right - left, top - bottom) > 1.8f, qPrintable(extent));
            QVERIFY2(std::abs(left + right) < 0.05f && std::abs(bottom + top) < 0.05f, qPrintable(extent));
            const DepthRange depth = depthRange((eye - centre).length(), radius);
            QVERIFY(depth.nearPlane > 0.0f && depth.nearPlane <= (eye - centre).length() - radius);
            QVERIFY(depth.farPlane >= (eye - centre).length() + radius);
        }
        // Far outside the bounding sphere, the planes hug it: far / near stays small.
        const DepthRange outside = depthRange(3.0f * radius, radius);
        QVERIFY(outside.farPlane / outside.nearPlane < 3.0f);
        // From inside the sphere, the near plane stays positive, a thousandth of the far one.
        const DepthRange inside = depthRange(2.0f, 25.0f);
        QVERIFY(inside.nearPlane > 0.0f);
        QVERIFY(inside.farPlane >= 27.0f);
        QVERIFY(inside.farPlane / inside.nearPlane <= 1000.5f);
    }
};

QTEST_MAIN(EditorWidgetsTest)
#include "test_editor_widgets.moc"
