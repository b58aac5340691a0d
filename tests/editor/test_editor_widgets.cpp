// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's widgets under QT_QPA_PLATFORM=offscreen: tools driven by simulated mouse and
// keyboard input, undo and redo through the window's actions, property edits in the panel.

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_store.hpp"
#include "core/recovery_store.hpp"
#include "gui/build_controller.hpp"
#include "gui/built_map.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/main_window.hpp"
#include "gui/property_panel.hpp"
#include "gui/property_table.hpp"
#include "gui/scene_coordinates.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QComboBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QTest>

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
};

QTEST_MAIN(EditorWidgetsTest)
#include "test_editor_widgets.moc"
