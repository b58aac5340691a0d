// SPDX-License-Identifier: GPL-3.0-or-later
// Deployment planning in the editor under QT_QPA_PLATFORM=offscreen: the expected-accuracy
// overlay of a built sample against libfloor's own map and SVG colours, and Build ▸ Plan… on the
// 60 m corridor heard from its west end (tests/libfloor/plan): the proposal in the east, accepted
// and undone, dropped and undone.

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

        // Drop the access point: gone from the plan, the document untouched; undo brings it back.
        table->selectRow(1);
        QTest::mouseClick(button("planDrop"), Qt::LeftButton);
        QCOMPARE(list->proposals()[1].state, ProposalState::Dropped);
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{1});
        QVERIFY(scene->proposalOverlay()[0].beacon);
        QCOMPARE(table->item(1, 4)->text(), QStringLiteral("dropped"));
        QCOMPARE(documentText(), original);
        QVERIFY(!acceptProposal(*m_window->document(), list, 1).isEmpty());  // a dropped one cannot be accepted
        trigger("undo");
        QCOMPARE(list->proposals()[1].state, ProposalState::Pending);
        QCOMPARE(scene->proposalOverlay().size(), std::size_t{2});
        QCOMPARE(documentText(), original);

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
