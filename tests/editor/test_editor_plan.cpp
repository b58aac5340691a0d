// SPDX-License-Identifier: GPL-3.0-or-later
// Deployment planning in the editor under QT_QPA_PLATFORM=offscreen: the expected-accuracy
// overlay of a built sample against libfloor's own map and SVG colours, and Build ▸ Plan… on the
// 60 m corridor heard from its west end (tests/libfloor/plan): the proposal in the east, accepted
// and undone, dropped and restored (the document stays saved); cancelling a plan or an accuracy
// map, and the overlay marked out of date after an edit.

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_store.hpp"
#include "core/proposed_devices.hpp"
#include "gui/build_controller.hpp"
#include "gui/built_map.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/main_window.hpp"
#include "gui/plan_controller.hpp"
#include "gui/plan_dialog.hpp"
#include "gui/plan_panel.hpp"

#include "plan_test_support.hpp"

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/io/number_format.hpp>
#include <libfloor/plan/accuracy_svg.hpp>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QElapsedTimer>
#include <QGraphicsPathItem>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cmath>

using namespace libfloor;
using namespace libfloor::editor;

class EditorPlanTest : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<MainWindow> m_window;

    void trigger(const char* actionName) {
        QAction* action = m_window->findChild<QAction*>(QString::fromLatin1(actionName));
        QVERIFY2(action, actionName);
        action->trigger();
    }
    QPushButton* button(const char* name) { return m_window->findChild<QPushButton*>(QString::fromLatin1(name)); }
    std::string documentText() { return serializeFloorplan(m_window->document()->building()); }

private slots:
    void init() {
        m_window = std::make_unique<MainWindow>(QDir::temp().filePath(QStringLiteral("floor-editor-plan-test-recovery")));
        m_window->show();
    }
    void cleanup() { m_window.reset(); }

    void accuracyOverlayIsTheMapOfTheBuiltBundleWithItsLegend() {
        QVERIFY(m_window->openFile(QStringLiteral(FLOOR_SOURCE_DIR "/samples/office/office.floorplan.json")));
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);
        QVERIFY2(m_window->builtMap()->ok, m_window->builtMap()->summary.c_str());
        FloorScene* scene = m_window->currentScene();
        QVERIFY(!scene->accuracyLegend());
        trigger("accuracy");
        QVERIFY(!m_window->accuracyOverlay());  // computed off the GUI thread, delivered through the event loop
        QElapsedTimer clock;
        clock.start();
        m_window->planController()->waitForFinished();
        qInfo("accuracy map of the office: %lld ms", static_cast<long long>(clock.elapsed()));
        QTRY_VERIFY(m_window->accuracyOverlay() != nullptr);

        // The same numbers as libfloor computes from the bundle itself.
        const rt::MapBundle& bundle = m_window->builtMap()->bundle;
        const AccuracyModel model = prepareAccuracyModel(bundle, {});
        const AccuracyMap map = evaluateAccuracy(model);
        const AccuracyOverlay& overlay = *m_window->accuracyOverlay();
        QCOMPARE(overlay.map.boundM, map.boundM);
        const std::string floorId = m_window->currentFloor();
        const auto floor = static_cast<std::uint16_t>(bundle.floorIndex(floorId));
        QCOMPARE(model.floorIds[floor], floorId);

        // Every triangle of the floor coloured as `mapcompiler plan --accuracy-svg` colours it, in
        // the same order.
        const std::string svg = accuracySvg(bundle, model, map, floor);
        QStringList svgFills;
        const QRegularExpression fill(QStringLiteral("<polygon points=\"[^\"]*\" fill=\"(#[0-9a-f]{6})\""));
        for (auto it = fill.globalMatch(QString::fromStdString(svg)); it.hasNext();) svgFills << it.next().captured(1);
        const auto& cells = scene->heatmapOverlay();
        QCOMPARE(static_cast<qsizetype>(cells.size()), svgFills.size());
        QVERIFY(cells.size() > 100);
        for (std::size_t i = 0; i < cells.size(); ++i) QCOMPARE(cells[i].second.name(), svgFills[static_cast<qsizetype>(i)]);
        double lowest = 1e9, highest = 0.0;
        for (std::size_t t = 0, i = 0; t < model.floor.size(); ++t)
            if (model.floor[t] == floor) {
                QCOMPARE(cells[i].second, accuracyColour(map.boundM[t]));
                lowest = std::min(lowest, map.boundM[t]);
                highest = std::max(highest, map.boundM[t]);
                ++i;
            }
        qInfo("floor %s: %zu triangles, bounds %.2f .. %.2f m", floorId.c_str(), cells.size(), lowest, highest);

        // The legend: the scale 0 .. 10 m in the same colours, and the floor's figures.
        const auto& legend = scene->accuracyLegend();
        QVERIFY(legend);
        QCOMPARE(legend->scaleMaxM, 10.0);
        QCOMPARE(legend->ticksM, (std::vector<double>{0.0, 2.5, 5.0, 7.5, 10.0}));
        QCOMPARE(legend->bar.front(), accuracyColour(0.25));
        QCOMPARE(legend->bar.back(), accuracyColour(9.75));
        QCOMPARE(accuracyColour(0.0), QColor(26, 150, 65));     // the SVG's first stop, #1a9641
        QCOMPARE(accuracyColour(25.0), QColor(215, 25, 28));    // at and beyond 10 m its last, #d7191c
        const FloorAccuracy& figures = map.floors[floor];
        const QString expected = QStringLiteral("%1: median %2 m, p90 %3 m, %4 % within 3.00 m")
                                     .arg(QString::fromStdString(floorId), QString::fromStdString(formatNumber(figures.medianM, 2)),
                                          QString::fromStdString(formatNumber(figures.p90M, 2)),
                                          QString::fromStdString(formatNumber(100.0 * figures.shareUnderTarget, 1)));
        QCOMPARE(legend->figures, expected);
        qInfo("legend: %s", qPrintable(legend->figures));

        const QString shot = QStringLiteral(FLOOR_BINARY_DIR "/tests/editor/editor-accuracy-overlay.png");
        QVERIFY(m_window->grab().save(shot));
        qInfo("screenshot: %s", qPrintable(shot));

        // Off again: the layer and the legend go.
        trigger("accuracy");
        QVERIFY(scene->heatmapOverlay().empty());
        QVERIFY(!scene->accuracyLegend());
        QCOMPARE(m_window->document()->undoStack()->count(), 0);
    }

    void planOnTheCorridorProposesTheEastEndAcceptUndoAndDrop() {
        m_window->setDocument(std::make_unique<Document>(test::corridorBuilding()));
        const std::string original = documentText();
        PlacementOptions options;
        options.beacons = 1;
        options.accessPoints = 1;
        QVERIFY(m_window->startPlan(options));
        QVERIFY(!m_window->proposals());  // delivered through the event loop
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->proposals() != nullptr);
        const std::shared_ptr<ProposalList> list = m_window->proposals();
        QCOMPARE(list->size(), std::size_t{2});
        for (const Proposal& p : list->proposals()) {
            qInfo("%s at (%.2f, %.2f, %.2f): p90 %.2f -> %.2f m", p.device.id.c_str(), p.device.position.x, p.device.position.y,
                  p.device.position.z, p.device.p90BeforeM, p.device.p90AfterM);
            QVERIFY(p.device.p90AfterM < p.device.p90BeforeM);
            QCOMPARE(p.state, ProposalState::Pending);
        }
        QCOMPARE(list->proposals()[0].device.id, std::string("proposed-beacon-1"));
        QCOMPARE(list->proposals()[1].device.id, std::string("proposed-ap-1"));
        // The beacon, chosen first, in the east end's last quarter, away from the APs at x = 2;
        // the access point after it with the beacon in place (its "before" is the beacon's "after").
        QVERIFY(list->proposals()[0].device.position.x > 0.75 * test::kCorridorLengthM);
        QCOMPARE(list->proposals()[1].device.p90BeforeM, list->proposals()[0].device.p90AfterM);
        QVERIFY(list->proposals()[1].device.position.x > 0.5 * test::kCorridorLengthM);
        FloorScene* scene = m_window->currentScene();
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{2});
        QVERIFY(scene->proposalOverlay()[0].beacon);
        QCOMPARE(scene->proposalOverlay()[0].label, QStringLiteral("proposed-beacon-1\np90 9.02 → 4.41 m"));
        QCOMPARE(documentText(), original);  // proposing changes nothing yet
        QCOMPARE(m_window->document()->undoStack()->count(), 0);
        QTableWidget* table = m_window->planPanel()->table();
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->item(0, 3)->text(), QStringLiteral("9.02 → 4.41"));

        // Accept the beacon: the document gains it as `mapcompiler plan -o` writes it.
        table->selectRow(0);
        QVERIFY(button("planAccept")->isEnabled());
        QTest::mouseClick(button("planAccept"), Qt::LeftButton);
        QCOMPARE(list->proposals()[0].state, ProposalState::Accepted);
        const auto added = findElement(m_window->document()->building(), "proposed-beacon-1");
        QVERIFY(added);
        const Beacon& beacon = std::get<Beacon>(added->value);
        QVERIFY(beacon.proposed);
        const Building cli = withProposedDevices(test::corridorBuilding(), {list->proposals()[0].device}, options);
        QCOMPARE(documentText(), serializeFloorplan(cli));
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{1});  // the accepted one is a document element now
        bool outlined = false;  // and drawn with the proposed devices' magenta outline
        for (QGraphicsItem* item : scene->items())
            if (auto* path = dynamic_cast<QGraphicsPathItem*>(item);
                path && item->data(FloorScene::kIdRole).toString() == QStringLiteral("proposed-beacon-1"))
                outlined = path->pen().color() == QColor(212, 0, 212);
        QVERIFY(outlined);
        QCOMPARE(table->item(0, 4)->text(), QStringLiteral("accepted"));
        QVERIFY(!button("planAccept")->isEnabled());
        QCOMPARE(m_window->document()->undoStack()->count(), 1);

        // Undo: the document is exactly the original again and the proposal pending.
        trigger("undo");
        QCOMPARE(documentText(), original);
        QCOMPARE(list->proposals()[0].state, ProposalState::Pending);
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{2});
        trigger("redo");
        QCOMPARE(documentText(), serializeFloorplan(cli));
        trigger("undo");
        QCOMPARE(documentText(), original);

        // Drop the access point: gone from the plan, the document untouched and not unsaved (the
        // proposals are not in the file), no undo step; Restore brings it back.
        QVERIFY(!m_window->document()->isDirty());
        const int steps = m_window->document()->undoStack()->count();
        const int stepIndex = m_window->document()->undoStack()->index();
        table->selectRow(1);
        QVERIFY(!button("planRestore")->isEnabled());
        QTest::mouseClick(button("planDrop"), Qt::LeftButton);
        QCOMPARE(list->proposals()[1].state, ProposalState::Dropped);
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{1});
        QVERIFY(scene->proposalOverlay()[0].beacon);
        QCOMPARE(table->item(1, 4)->text(), QStringLiteral("dropped"));
        QCOMPARE(documentText(), original);
        QVERIFY(!m_window->document()->isDirty());
        QVERIFY(!m_window->windowTitle().contains(QStringLiteral(" *")));
        QCOMPARE(m_window->document()->undoStack()->count(), steps);
        QCOMPARE(m_window->document()->undoStack()->index(), stepIndex);
        QVERIFY(!acceptProposal(*m_window->document(), list, 1).isEmpty());  // a dropped one cannot be accepted
        QVERIFY(!button("planDrop")->isEnabled());
        QVERIFY(button("planRestore")->isEnabled());
        QTest::mouseClick(button("planRestore"), Qt::LeftButton);
        QCOMPARE(list->proposals()[1].state, ProposalState::Pending);
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{2});
        QCOMPARE(documentText(), original);
        QVERIFY(!m_window->document()->isDirty());
        QVERIFY(!restoreProposal(list, 1).isEmpty());  // only a dropped one can be restored
        QCOMPARE(m_window->document()->undoStack()->count(), steps);

        // The picture: the corridor's map (red in the east) under the two pending proposals.
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);
        trigger("accuracy");
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->accuracyOverlay() != nullptr);
        QVERIFY(m_window->accuracyOverlay()->figures("f0"));
        QCOMPARE(m_window->accuracyOverlay()->figures("f0")->p90M, list->proposals()[0].device.p90BeforeM);
        const QString shot = QStringLiteral(FLOOR_BINARY_DIR "/tests/editor/editor-plan-corridor.png");
        QVERIFY(m_window->grab().save(shot));
        qInfo("screenshot: %s", qPrintable(shot));
    }

    void planDialogAsksForTheCountsAndTheMount() {
        m_window->setDocument(std::make_unique<Document>(test::corridorBuilding()));
        bool answered = false;
        QTimer::singleShot(0, [&] {
            auto* dialog = qobject_cast<PlanDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            auto* beacons = dialog->findChild<QSpinBox*>(QStringLiteral("planBeacons"));
            auto* accessPoints = dialog->findChild<QSpinBox*>(QStringLiteral("planAccessPoints"));
            auto* mount = dialog->findChild<QComboBox*>(QStringLiteral("planMount"));
            QVERIFY(beacons && accessPoints && mount);
            beacons->setValue(0);
            auto* ok = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
            QVERIFY(!ok->isEnabled());  // nothing to propose
            accessPoints->setValue(1);
            mount->setCurrentText(QStringLiteral("ceiling"));
            QVERIFY(ok->isEnabled());
            answered = true;
            ok->click();
        });
        trigger("planDevices");
        QVERIFY(answered);
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->proposals() != nullptr);
        QCOMPARE(m_window->proposals()->size(), std::size_t{1});
        const ProposedDevice& d = m_window->proposals()->proposals()[0].device;
        QCOMPARE(d.id, std::string("proposed-ap-1"));
        QVERIFY(!d.beacon);
        QCOMPARE(d.position.z, 3.0 - 0.3);  // under the ceiling: the storey's height less 0.3 m
        QVERIFY(d.position.x > 0.75 * test::kCorridorLengthM);
        qInfo("ceiling %s at (%.2f, %.2f, %.2f): p90 %.2f -> %.2f m", d.id.c_str(), d.position.x, d.position.y, d.position.z,
              d.p90BeforeM, d.p90AfterM);
    }

    void aPlanFinishingAfterAnotherDocumentOpenedIsDropped() {
        m_window->setDocument(std::make_unique<Document>(test::corridorBuilding()));
        PlacementOptions options;
        options.beacons = 1;
        QVERIFY(m_window->startPlan(options));
        m_window->setDocument(std::make_unique<Document>(test::symmetricBuilding()));
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(!m_window->planController()->isRunning());
        QCoreApplication::processEvents();
        QVERIFY(!m_window->proposals());
        QCOMPARE(m_window->currentScene()->proposalOverlay().size(), std::size_t{0});
    }

    // Build ▸ Cancel planning (and the status bar's button) stops a running plan: no proposals,
    // the document untouched, and the controller free again well before the whole search.
    void cancellingAPlanLeavesTheDocumentUntouched() {
        m_window->setDocument(std::make_unique<Document>(test::symmetricBuilding()));
        const std::string original = documentText();
        PlacementOptions options;
        options.beacons = 6;
        options.accessPoints = 6;
        options.mount = DeviceMount::Ceiling;
        QAction* cancel = m_window->findChild<QAction*>(QStringLiteral("cancelPlanning"));
        QVERIFY(cancel);
        QVERIFY(!cancel->isEnabled());
        QVERIFY(button("planCancel")->isHidden());

        // The whole search first, for its time.
        QElapsedTimer clock;
        clock.start();
        QVERIFY(m_window->startPlan(options));
        m_window->planController()->waitForFinished();
        const qint64 wholeMs = clock.elapsed();
        QTRY_VERIFY(m_window->proposals() != nullptr);
        QCOMPARE(documentText(), original);
        m_window->setDocument(std::make_unique<Document>(test::symmetricBuilding()));

        QSignalSpy cancelled(m_window->planController(), &PlanController::cancelled);
        QVERIFY(m_window->startPlan(options));
        QVERIFY(cancel->isEnabled());
        QVERIFY(!button("planCancel")->isHidden());
        QTest::qWait(static_cast<int>(wholeMs / 4));  // into the search (the build takes less)
        clock.restart();
        cancel->trigger();
        m_window->planController()->waitForFinished();
        const qint64 stopMs = clock.elapsed();
        QTRY_COMPARE(cancelled.count(), 1);
        QCOMPARE(cancelled.front().front().toBool(), true);
        qInfo("the whole plan: %lld ms; stopped %lld ms after Cancel (asked %lld ms in)", static_cast<long long>(wholeMs),
              static_cast<long long>(stopMs), static_cast<long long>(wholeMs / 4));
        QVERIFY(stopMs < wholeMs / 4);
        QVERIFY(!m_window->proposals());
        QCOMPARE(m_window->currentScene()->proposalOverlay().size(), std::size_t{0});
        QCOMPARE(documentText(), original);
        QCOMPARE(m_window->document()->undoStack()->count(), 0);
        QVERIFY(!m_window->document()->isDirty());
        QVERIFY(!cancel->isEnabled());
        QVERIFY(button("planCancel")->isHidden());

        // Closing the document (opening another) cancels the running plan too.
        QVERIFY(m_window->startPlan(options));
        m_window->setDocument(std::make_unique<Document>(test::corridorBuilding()));
        m_window->planController()->waitForFinished();
        QTRY_COMPARE(cancelled.count(), 2);
        QVERIFY(!m_window->proposals());
    }

    // The accuracy map's job is cancelled by Build ▸ Cancel planning (and not started again for
    // the same build), and a new build cancels it and computes the new build's map instead.
    void cancellingTheAccuracyMapAndANewBuildCancelsIt() {
        QVERIFY(m_window->openFile(QStringLiteral(FLOOR_SOURCE_DIR "/samples/office/office.floorplan.json")));
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);
        QSignalSpy cancelled(m_window->planController(), &PlanController::cancelled);
        trigger("accuracy");
        QVERIFY(m_window->planController()->isRunning());
        trigger("cancelPlanning");
        m_window->planController()->waitForFinished();
        QTRY_COMPARE(cancelled.count(), 1);
        QCOMPARE(cancelled.front().front().toBool(), false);
        QVERIFY(!m_window->accuracyOverlay());
        QVERIFY(!m_window->currentScene()->accuracyLegend());
        QVERIFY(!m_window->planController()->isRunning());  // not restarted for the same build
        QCOMPARE(m_window->document()->undoStack()->count(), 0);

        // On again: computed; then a build while it runs cancels it, and the new build's map follows.
        trigger("accuracy");
        trigger("accuracy");
        QVERIFY(m_window->planController()->isRunning());
        const std::shared_ptr<const BuiltMap> first = m_window->builtMap();
        m_window->startBuild();
        m_window->planController()->waitForFinished();
        QTRY_COMPARE(cancelled.count(), 2);
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != first);
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->accuracyOverlay() != nullptr);
        QVERIFY(m_window->currentScene()->accuracyLegend());
    }

    // After an edit the overlay is of a build the document has left: dimmed, the legend says
    // "out of date: rebuild"; the next build's map clears it.
    void theOverlayIsMarkedOutOfDateAfterAnEditUntilTheNextBuild() {
        m_window->setDocument(std::make_unique<Document>(test::corridorBuilding()));
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(m_window->builtMap() != nullptr);
        trigger("accuracy");
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->accuracyOverlay() != nullptr);
        FloorScene* scene = m_window->currentScene();
        const AccuracyOverlay& overlay = *m_window->accuracyOverlay();
        const auto fresh = overlay.cells("f0");
        QVERIFY(!fresh.empty());
        QVERIFY(scene->accuracyLegend());
        QVERIFY(!scene->accuracyLegend()->stale);
        QCOMPARE(scene->accuracyLegend()->title(), QStringLiteral("Expected accuracy (RMS error bound)"));
        QCOMPARE(scene->heatmapOverlay().size(), fresh.size());
        for (std::size_t i = 0; i < fresh.size(); ++i) QCOMPARE(scene->heatmapOverlay()[i].second, fresh[i].second);
        QVERIFY(!m_window->builtMapIsStale());

        Beacon added;
        added.id = "b-east";
        added.floor = "f0";
        added.position = Vec3{50.0, 1.5, 2.5};
        QVERIFY(addElement(*m_window->document(), added, "f0").isEmpty());
        QVERIFY(m_window->builtMapIsStale());
        QVERIFY(scene->accuracyLegend());
        QVERIFY(scene->accuracyLegend()->stale);
        QCOMPARE(scene->accuracyLegend()->title(), QStringLiteral("Expected accuracy (out of date: rebuild)"));
        QCOMPARE(scene->heatmapOverlay().size(), fresh.size());
        for (std::size_t i = 0; i < fresh.size(); ++i) {
            QCOMPARE(scene->heatmapOverlay()[i].second, staleOverlayColour(fresh[i].second));
            QVERIFY(scene->heatmapOverlay()[i].second != fresh[i].second);
        }
        QCOMPARE(staleOverlayColour(QColor(26, 150, 65)), QColor(113, 175, 132));
        const QString shot = QStringLiteral(FLOOR_BINARY_DIR "/tests/editor/editor-accuracy-stale.png");
        QVERIFY(m_window->grab().save(shot));
        qInfo("screenshot: %s", qPrintable(shot));
        // Undo is an edit too: the map is still of the build before both.
        trigger("undo");
        QVERIFY(m_window->builtMapIsStale());

        // The next build: the overlay follows it (computed again by itself) and is current.
        m_window->startBuild();
        m_window->buildController()->waitForFinished();
        QTRY_VERIFY(!m_window->builtMapIsStale());
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->accuracyOverlay() != nullptr && scene->accuracyLegend());
        QVERIFY(!scene->accuracyLegend()->stale);
        for (std::size_t i = 0; i < fresh.size(); ++i) QCOMPARE(scene->heatmapOverlay()[i].second, fresh[i].second);
    }

    void acceptRefusesAnIdTakenSinceThePlan() {
        m_window->setDocument(std::make_unique<Document>(test::corridorBuilding()));
        PlacementOptions options;
        options.beacons = 1;
        QVERIFY(m_window->startPlan(options));
        m_window->planController()->waitForFinished();
        QTRY_VERIFY(m_window->proposals() != nullptr);
        Beacon taken;
        taken.id = "proposed-beacon-1";
        taken.floor = "f0";
        QVERIFY(addElement(*m_window->document(), taken, "f0").isEmpty());
        const std::string before = documentText();
        const QString error = acceptProposal(*m_window->document(), m_window->proposals(), 0);
        QVERIFY2(error.contains(QStringLiteral("'proposed-beacon-1'")), qPrintable(error));
        QCOMPARE(documentText(), before);
        QCOMPARE(m_window->document()->undoStack()->count(), 1);
        QCOMPARE(m_window->proposals()->proposals()[0].state, ProposalState::Pending);
    }
};

QTEST_MAIN(EditorPlanTest)
#include "test_editor_plan.moc"
