// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/main_window.hpp"

#include "core/autosaver.hpp"
#include "core/building_import.hpp"
#include "core/document.hpp"
#include "core/element_store.hpp"
#include "core/proposed_devices.hpp"
#include "core/recovery_store.hpp"
#include "gui/build_controller.hpp"
#include "gui/building_view_3d.hpp"
#include "gui/built_map.hpp"
#include "gui/background_tool.hpp"
#include "gui/calibrate_tool.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/floors_panel.hpp"
#include "gui/issues_panel.hpp"
#include "gui/opening_tool.hpp"
#include "gui/plan_controller.hpp"
#include "gui/plan_dialog.hpp"
#include "gui/plan_panel.hpp"
#include "gui/point_tool.hpp"
#include "gui/polygon_tool.hpp"
#include "gui/property_panel.hpp"
#include "gui/route_tool.hpp"
#include "gui/select_tool.hpp"
#include "gui/stair_tool.hpp"
#include "gui/walk_tool.hpp"
#include "gui/wall_tool.hpp"

#include <libfloor/io/number_format.hpp>
#include <libfloor/model/enum_names.hpp>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileInfo>
#include <QGraphicsItem>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

namespace libfloor::editor {

MainWindow::MainWindow(QString recoveryDirectory, QWidget* parent)
    : QMainWindow(parent),
      m_recoveryDirectory(recoveryDirectory.isEmpty() ? RecoveryStore::defaultDirectory() : std::move(recoveryDirectory)),
      m_tabs(new QTabWidget(this)), m_stack(new QStackedWidget), m_view3d(nullptr), m_page3d(new QWidget),
      m_isolateFloor(new QComboBox), m_floors(new FloorsPanel), m_properties(new PropertyPanel),
      m_issues(new IssuesPanel), m_validationTimer(new QTimer(this)), m_toolActions(new QActionGroup(this)),
      m_build(new BuildController(this)), m_plan(new PlanController(this)), m_planPanel(new PlanPanel) {
    auto* layout3d = new QVBoxLayout(m_page3d);
    layout3d->setContentsMargins(0, 0, 0, 0);
    layout3d->addWidget(m_isolateFloor);
    m_tabs->addTab(m_stack, QStringLiteral("Plan"));
    m_tabs->addTab(m_page3d, QStringLiteral("3D"));
    setCentralWidget(m_tabs);
    connect(m_tabs, &QTabWidget::currentChanged, this, [this](int index) {
        if (index == 1) update3d();
    });
    connect(m_isolateFloor, &QComboBox::activated, this, [this](int index) {
        view3d()->setIsolatedFloor(m_isolateFloor->itemData(index).toString().toStdString());
    });

    m_validationTimer->setSingleShot(true);
    m_validationTimer->setInterval(300);
    connect(m_validationTimer, &QTimer::timeout, this, [this] {
        if (m_document) m_issues->setDiagnostics(m_document->diagnostics());
    });

    createTools();
    createActions();
    createDocks();
    connect(m_build, &BuildController::finished, this, [this](std::shared_ptr<BuiltMap> map) { applyBuiltMap(std::move(map)); });
    connect(m_build, &BuildController::canceled, this, [this] { showStatus(QStringLiteral("Build canceled")); });
    connect(m_plan, &PlanController::accuracyFinished, this,
            [this](std::shared_ptr<const AccuracyOverlay> overlay, std::shared_ptr<const BuiltMap> source) {
                if (source == m_builtMap) {
                    m_accuracy = std::move(overlay);
                    m_accuracySource = std::move(source);
                    refreshOverlays();
                    showStatus(QStringLiteral("Expected-accuracy map computed"));
                }
                ensureAccuracy();  // a newer build came in meanwhile
            });
    connect(m_plan, &PlanController::cancelled, this, [this](bool plan) {
        showStatus(plan ? QStringLiteral("Plan cancelled; the document is unchanged")
                        : QStringLiteral("Expected-accuracy map cancelled"));
        ensureAccuracy();  // for a newer build, if one came in meanwhile
    });
    // The status bar holds the button only while a job runs: a button in it, even hidden, makes
    // the bar taller and the plan smaller.
    m_cancelPlanningButton = new QPushButton(QStringLiteral("Cancel planning"), statusBar());
    m_cancelPlanningButton->setObjectName(QStringLiteral("planCancel"));
    m_cancelPlanningButton->setToolTip(QStringLiteral("Stop the expected-accuracy map or Build ▸ Plan… that is running"));
    m_cancelPlanningButton->hide();
    connect(m_cancelPlanningButton, &QPushButton::clicked, this, &MainWindow::cancelPlanning);
    connect(m_plan, &PlanController::runningChanged, this, [this](bool running) {
        m_cancelPlanning->setEnabled(running);
        if (running) {
            statusBar()->addPermanentWidget(m_cancelPlanningButton);
            m_cancelPlanningButton->show();
        } else {
            statusBar()->removeWidget(m_cancelPlanningButton);  // and hides it
        }
    });
    connect(m_plan, &PlanController::planFinished, this,
            [this](std::shared_ptr<const PlanResult> result, const Building& building) {
                if (m_planGeneration == m_documentGeneration) applyPlan(std::move(result), building);
                else showStatus(QStringLiteral("Plan dropped: it was made for a document that is no longer open"));
                ensureAccuracy();
            });
    resize(1400, 900);
    setDocument(std::make_unique<Document>());
}

MainWindow::~MainWindow() {
    for (Tool* t : m_tools) t->deactivate();
    // Views and panels refer to the document: take them down first.
    m_properties->setDocument(nullptr);
    m_floors->setDocument(nullptr);
    for (auto& [id, view] : m_views) delete view;
    m_views.clear();
}

void MainWindow::createTools() {
    auto add = [&](Tool* t) {
        t->setParent(this);
        m_tools.push_back(t);
        connect(t, &Tool::status, this, &MainWindow::showStatus);
    };
    add(new SelectTool);
    add(new WallTool(m_defaults));
    add(new OpeningTool(true, m_defaults));
    add(new OpeningTool(false, m_defaults));
    add(new PolygonTool(PolygonTool::Target::FloorArea));
    add(new PolygonTool(PolygonTool::Target::FloorCutout));
    add(new PolygonTool(PolygonTool::Target::Room));
    add(new StairTool(m_defaults));
    add(new PolygonTool(PolygonTool::Target::Elevator));
    add(new PointTool(ElementKind::Poi, m_defaults));
    add(new PointTool(ElementKind::AccessPoint, m_defaults));
    add(new PointTool(ElementKind::Beacon, m_defaults));
    add(new PointTool(ElementKind::Reference, m_defaults));
    add(new PointTool(ElementKind::GroundTruth, m_defaults));
    add(new WalkTool(m_defaults));
    add(new CalibrateTool);
    add(new BackgroundTool);
    auto* route = new RouteTool([this] { return std::shared_ptr<const BuiltMap>(m_builtMap); });
    add(route);
    connect(route, &RouteTool::routeFound, this, [this](const rt::RouteResult& result, std::shared_ptr<const BuiltMap> map) {
        m_routeByFloor.clear();
        if (result.ok()) {
            const auto& floors = map->bundle.metadata().floors;
            for (const rt::RoutePoint& p : result.points)
                if (p.floor < floors.size()) m_routeByFloor[floors[p.floor].id] << QPointF(p.x, -p.y);
        }
        refreshOverlays();
    });
}

Tool* MainWindow::tool(const QString& name) const {
    for (Tool* t : m_tools)
        if (t->name() == name) return t;
    return nullptr;
}

void MainWindow::selectTool(const QString& name) {
    Tool* next = tool(name);
    if (!next) return;
    m_currentTool = next;
    for (QAction* action : m_toolActions->actions())
        if (action->data().toString() == name) action->setChecked(true);
    for (auto& [id, view] : m_views) view->setTool(nullptr);
    if (FloorView* view = currentView()) view->setTool(next);
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
    file->addAction(QStringLiteral("&New"), QKeySequence::New, this, &MainWindow::newDocument);
    file->addAction(QStringLiteral("&Open…"), QKeySequence::Open, this, &MainWindow::open);
    file->addAction(QStringLiteral("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(QStringLiteral("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addSeparator();
    for (const ImporterInfo& importer : importers()) {
        QAction* action = file->addAction(QStringLiteral("Import %1…").arg(QString::fromLatin1(importer.name)), this,
                                          [this, format = importer.format] { importWithDialog(format); });
        action->setObjectName(QString::fromLatin1(importer.objectName));
    }
    file->addAction(QStringLiteral("Export &glTF…"), this, &MainWindow::exportGltf);
    file->addAction(QStringLiteral("Export &SVG of this floor…"), this, &MainWindow::exportSvg);
    file->addSeparator();
    file->addAction(QStringLiteral("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(QStringLiteral("&Edit"));
    QAction* undo = edit->addAction(QStringLiteral("&Undo"), QKeySequence::Undo, this, [this] { m_document->undoStack()->undo(); });
    QAction* redo = edit->addAction(QStringLiteral("&Redo"), QKeySequence::Redo, this, [this] { m_document->undoStack()->redo(); });
    undo->setObjectName(QStringLiteral("undo"));
    redo->setObjectName(QStringLiteral("redo"));
    edit->addSeparator();
    edit->addAction(QStringLiteral("&Copy"), QKeySequence::Copy, this, &MainWindow::copySelection);
    edit->addAction(QStringLiteral("&Paste onto this floor"), QKeySequence::Paste, this, &MainWindow::pasteClipboard);
    edit->addAction(QStringLiteral("&Delete"), QKeySequence::Delete, this, &MainWindow::deleteSelection);
    edit->addAction(QStringLiteral("Select &all on this floor"), QKeySequence::SelectAll, this, &MainWindow::selectAll);
    edit->addSeparator();
    edit->addAction(QStringLiteral("Rotate 90° left"), QKeySequence(Qt::CTRL | Qt::Key_L), this, [this] { rotateSelection(90); });
    edit->addAction(QStringLiteral("Rotate 90° right"), QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] { rotateSelection(-90); });
    edit->addAction(QStringLiteral("Rotate 15° left"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L), this, [this] { rotateSelection(15); });

    QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
    view->addAction(QStringLiteral("Zoom &in"), QKeySequence::ZoomIn, this, [this] { if (currentView()) currentView()->zoomBy(1.25); });
    view->addAction(QStringLiteral("Zoom &out"), QKeySequence::ZoomOut, this, [this] { if (currentView()) currentView()->zoomBy(0.8); });
    view->addAction(QStringLiteral("Zoom to &fit"), QKeySequence(Qt::CTRL | Qt::Key_0), this, [this] { if (currentView()) currentView()->zoomToFit(); });
    auto toggle = [&](const QString& text, bool* flag) {
        QAction* action = view->addAction(text);
        action->setCheckable(true);
        action->setChecked(*flag);
        connect(action, &QAction::toggled, this, [this, flag](bool on) {
            *flag = on;
            refreshOverlays();
        });
    };
    QAction* faint = view->addAction(QStringLiteral("Floors below and above"));
    faint->setCheckable(true);
    faint->setChecked(true);
    connect(faint, &QAction::toggled, this, [this](bool on) {
        for (auto& [id, v] : m_views) v->floorScene()->setShowFaintFloors(on);
    });
    toggle(QStringLiteral("Navigation &mesh"), &m_showNavMesh);
    toggle(QStringLiteral("Navigation &grid"), &m_showNavGrid);
    toggle(QStringLiteral("Wi-Fi &heatmap of the selected access point"), &m_showHeatmap);
    view->actions().back()->setObjectName(QStringLiteral("heatmap"));
    toggle(QStringLiteral("Wi-Fi &coverage (access points above -80 dBm)"), &m_showCoverage);
    view->actions().back()->setObjectName(QStringLiteral("coverage"));
    QAction* accuracy = view->addAction(QStringLiteral("Expected &accuracy (deployment planning)"));
    accuracy->setObjectName(QStringLiteral("accuracy"));
    accuracy->setCheckable(true);
    connect(accuracy, &QAction::toggled, this, [this](bool on) {
        m_showAccuracy = on;
        if (on) m_accuracyCancelledFor.reset();
        ensureAccuracy();
        refreshOverlays();
    });

    QMenu* build = menuBar()->addMenu(QStringLiteral("&Build"));
    build->addAction(QStringLiteral("&Build map"), QKeySequence(Qt::CTRL | Qt::Key_B), this, &MainWindow::startBuild)
        ->setObjectName(QStringLiteral("buildMap"));
    build->addAction(QStringLiteral("&Save map bundle…"), this, &MainWindow::saveBundle);
    build->addSeparator();
    build->addAction(QStringLiteral("&Plan…"), this, &MainWindow::planDevices)->setObjectName(QStringLiteral("planDevices"));
    m_cancelPlanning = build->addAction(QStringLiteral("&Cancel planning"), this, &MainWindow::cancelPlanning);
    m_cancelPlanning->setObjectName(QStringLiteral("cancelPlanning"));
    m_cancelPlanning->setEnabled(false);  // while an accuracy map or a plan is computed

    QToolBar* tools = addToolBar(QStringLiteral("Tools"));
    tools->setObjectName(QStringLiteral("tools"));
    // The tool's name (its key for selectTool; the point tools are named by their element kind)
    // and the words the toolbar shows.
    struct ToolButton {
        QString name;
        QString label;
        QKeySequence key;
    };
    const QList<ToolButton> buttons{
        {QStringLiteral("Select"), QStringLiteral("Select"), Qt::Key_S},
        {QStringLiteral("Wall"), QStringLiteral("Wall"), Qt::Key_W},
        {QStringLiteral("Door"), QStringLiteral("Door"), Qt::Key_D},
        {QStringLiteral("Window"), QStringLiteral("Window"), Qt::Key_N},
        {QStringLiteral("Floor area"), QStringLiteral("Floor area"), Qt::Key_F},
        {QStringLiteral("Floor cut-out"), QStringLiteral("Floor cut-out"), Qt::Key_X},
        {QStringLiteral("Room"), QStringLiteral("Room"), Qt::Key_R},
        {QStringLiteral("Stair"), QStringLiteral("Stair"), Qt::Key_T},
        {QStringLiteral("Elevator"), QStringLiteral("Elevator"), Qt::Key_E},
        {QStringLiteral("poi"), QStringLiteral("POI"), Qt::Key_I},
        {QStringLiteral("access-point"), QStringLiteral("Access point"), Qt::Key_A},
        {QStringLiteral("beacon"), QStringLiteral("Beacon"), Qt::Key_B},
        {QStringLiteral("reference"), QStringLiteral("Reference"), Qt::Key_M},
        {QStringLiteral("ground-truth"), QStringLiteral("Ground truth"), Qt::Key_G},
        {QStringLiteral("walk"), QStringLiteral("Walk"), Qt::Key_K},
        {QStringLiteral("Calibrate background"), QStringLiteral("Calibrate background"), QKeySequence()},
        {QStringLiteral("Move background"), QStringLiteral("Move background"), QKeySequence()},
        {QStringLiteral("Route"), QStringLiteral("Route"), Qt::Key_U}};
    for (const ToolButton& button : buttons) {
        QAction* action = tools->addAction(button.label);
        action->setObjectName(QStringLiteral("tool ") + button.name);
        action->setCheckable(true);
        action->setData(button.name);
        action->setShortcut(button.key);
        action->setToolTip(button.key.isEmpty() ? button.label : QStringLiteral("%1 (%2)").arg(button.label, button.key.toString()));
        m_toolActions->addAction(action);
        connect(action, &QAction::triggered, this, [this, name = button.name] { selectTool(name); });
    }

    // The drawing options get a row of their own: next to the tools they would not fit 1400 pixels.
    addToolBarBreak();
    QToolBar* draw = addToolBar(QStringLiteral("Drawing"));
    draw->setObjectName(QStringLiteral("drawing"));
    auto* thickness = new QDoubleSpinBox;
    thickness->setObjectName(QStringLiteral("wallThickness"));
    thickness->setRange(0.01, 2.0);
    thickness->setSingleStep(0.05);
    thickness->setDecimals(2);
    thickness->setSuffix(QStringLiteral(" m"));
    thickness->setValue(m_defaults.wallThickness);
    connect(thickness, &QDoubleSpinBox::valueChanged, this, [this](double v) { m_defaults.wallThickness = v; });
    draw->addWidget(new QLabel(QStringLiteral(" Wall ")));
    draw->addWidget(thickness);
    auto* material = new QComboBox;
    material->setObjectName(QStringLiteral("wallMaterial"));
    for (std::string_view name : enumNames<WallMaterial>()) material->addItem(QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())));
    connect(material, &QComboBox::currentTextChanged, this, [this](const QString& text) {
        if (auto m = enumFromString<WallMaterial>(text.toStdString())) m_defaults.wallMaterial = *m;
    });
    draw->addWidget(material);
    auto* stairKind = new QComboBox;
    for (std::string_view name : enumNames<StairKind>()) stairKind->addItem(QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())));
    connect(stairKind, &QComboBox::currentTextChanged, this, [this](const QString& text) {
        if (auto k = enumFromString<StairKind>(text.toStdString())) m_defaults.stairKind = *k;
    });
    draw->addWidget(new QLabel(QStringLiteral(" Stair ")));
    draw->addWidget(stairKind);
    draw->addSeparator();
    QAction* snap = draw->addAction(QStringLiteral("Snap"));
    snap->setCheckable(true);
    snap->setChecked(true);
    snap->setToolTip(QStringLiteral("Snap to corners, midpoints, walls, 15° steps and the grid (hold Ctrl to place freely)"));
    connect(snap, &QAction::toggled, this, [this](bool on) { m_snap.enabled = on; });
    auto* grid = new QComboBox;
    for (const char* step : {"0.01", "0.05", "0.1", "0.25", "0.5", "1"}) grid->addItem(QString::fromLatin1(step));
    grid->setCurrentText(QStringLiteral("0.1"));
    grid->setToolTip(QStringLiteral("Grid step for snapping (m)"));
    connect(grid, &QComboBox::currentTextChanged, this, [this](const QString& text) { m_snap.gridStep = text.toDouble(); });
    draw->addWidget(grid);
}

void MainWindow::createDocks() {
    auto dock = [&](const QString& title, QWidget* widget, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(title);
        d->setWidget(widget);
        addDockWidget(area, d);
        return d;
    };
    dock(QStringLiteral("Floors"), m_floors, Qt::LeftDockWidgetArea);
    QDockWidget* properties = dock(QStringLiteral("Properties"), m_properties, Qt::RightDockWidgetArea);
    dock(QStringLiteral("Issues"), m_issues, Qt::BottomDockWidgetArea);
    m_planDock = dock(QStringLiteral("Plan"), m_planPanel, Qt::RightDockWidgetArea);
    tabifyDockWidget(properties, m_planDock);  // the table needs the dock's full height and width
    m_planDock->hide();  // until Build ▸ Plan… has proposals
    connect(m_planPanel, &PlanPanel::acceptRequested, this, [this](std::size_t index) {
        const QString error = acceptProposal(*m_document, m_proposals, index);
        showStatus(error.isEmpty() ? QStringLiteral("Accepted %1").arg(QString::fromStdString(m_proposals->proposals()[index].device.id))
                                   : error);
    });
    connect(m_planPanel, &PlanPanel::dropRequested, this, [this](std::size_t index) {
        const QString error = dropProposal(m_proposals, index);
        showStatus(error.isEmpty() ? QStringLiteral("Dropped %1").arg(QString::fromStdString(m_proposals->proposals()[index].device.id))
                                   : error);
    });
    connect(m_planPanel, &PlanPanel::restoreRequested, this, [this](std::size_t index) {
        const QString error = restoreProposal(m_proposals, index);
        showStatus(error.isEmpty() ? QStringLiteral("Restored %1").arg(QString::fromStdString(m_proposals->proposals()[index].device.id))
                                   : error);
    });
    connect(m_planPanel, &PlanPanel::proposalActivated, this, [this](std::size_t index) {
        if (m_proposals && index < m_proposals->size()) setCurrentFloor(m_proposals->proposals()[index].floorId);
    });
    connect(m_floors, &FloorsPanel::currentFloorChanged, this, [this](const std::string& id) { setCurrentFloor(id); });
    connect(m_floors, &FloorsPanel::status, this, &MainWindow::showStatus);
    connect(m_floors, &FloorsPanel::backgroundRequested, this, &MainWindow::setBackground);
    connect(m_floors, &FloorsPanel::calibrationRequested, this, [this] { selectTool(QStringLiteral("Calibrate background")); });
    connect(m_floors, &FloorsPanel::georeferencePlacementRequested, this, &MainWindow::placeBackgroundByGeoreference);
    connect(m_properties, &PropertyPanel::status, this, &MainWindow::showStatus);
    connect(m_issues, &IssuesPanel::elementActivated, this, &MainWindow::activateElement);
}

void MainWindow::setDocument(std::unique_ptr<Document> document) {
    m_plan->cancel();  // its result would be dropped (m_planGeneration, m_accuracySource)
    for (Tool* t : m_tools) t->deactivate();
    m_autosaver.reset();
    m_properties->setDocument(nullptr);
    m_floors->setDocument(nullptr);
    for (auto& [id, view] : m_views) delete view;
    m_views.clear();
    m_builtMap.reset();
    m_routeByFloor.clear();
    m_accuracy.reset();
    m_accuracySource.reset();
    m_accuracyCancelledFor.reset();
    m_proposals.reset();  // undo commands of the old document keep their list
    ++m_documentGeneration;
    m_planPanel->setProposals(nullptr, QStringLiteral("Build ▸ Plan… proposes beacons and access points here."));
    m_document = std::move(document);
    connect(m_document.get(), &Document::changed, this, &MainWindow::onDocumentChanged);
    connect(m_document.get(), &Document::dirtyChanged, this, &MainWindow::updateTitle);
    connect(m_document.get(), &Document::filePathChanged, this, &MainWindow::updateTitle);
    m_autosaver = std::make_unique<Autosaver>(*m_document, RecoveryStore(m_recoveryDirectory));
    connect(m_autosaver.get(), &Autosaver::saveFailed, this,
            [this](const QString& error) { showStatus(QStringLiteral("Autosave failed: %1").arg(error)); });
    m_properties->setDocument(m_document.get());
    m_floors->setDocument(m_document.get());
    rebuildViews();
    m_3dStale = true;
    if (m_view3d) m_view3d->frameNextBuilding();
    if (m_tabs->currentIndex() == 1) update3d();
    m_issues->setImportIssues({});  // an import sets its own after this
    m_issues->setDiagnostics(m_document->diagnostics());
    if (!m_currentTool) selectTool(QStringLiteral("Select"));
    else selectTool(m_currentTool->name());
    updateTitle();
}

void MainWindow::rebuildViews() {
    const std::string current = m_floors->currentFloor();
    for (Tool* t : m_tools) t->deactivate();
    // Later: a floor change may come from an undo shortcut delivered to one of these views.
    for (auto& [id, view] : m_views) {
        m_stack->removeWidget(view);
        view->deleteLater();
    }
    m_views.clear();
    m_stale.clear();
    // Scenes are drawn when their floor is first shown (setCurrentFloor): a site of many floors
    // opens at the cost of one.
    for (const Floor& floor : m_document->building().floors) {
        auto* scene = new FloorScene(*m_document, floor.id);
        auto* view = new FloorView(scene, &m_snap);
        scene->setParent(view);
        connect(scene, &FloorScene::selectionIdsChanged, this, &MainWindow::onSelectionChanged);
        m_stack->addWidget(view);
        m_views[floor.id] = view;
        m_stale[floor.id] = true;
    }
    m_isolateFloor->clear();
    m_isolateFloor->addItem(QStringLiteral("All floors"), QString());
    for (const Floor& floor : m_document->building().floors)
        m_isolateFloor->addItem(QStringLiteral("Only %1 (%2)").arg(QString::fromStdString(floor.name), QString::fromStdString(floor.id)),
                                QString::fromStdString(floor.id));
    if (m_view3d) m_view3d->setIsolatedFloor({});
    refreshOverlays();
    setCurrentFloor(current.empty() && !m_document->building().floors.empty() ? m_document->building().floors.front().id : current);
}

FloorView* MainWindow::currentView() const {
    return qobject_cast<FloorView*>(m_stack->currentWidget());
}

FloorScene* MainWindow::currentScene() const {
    FloorView* view = currentView();
    return view ? view->floorScene() : nullptr;
}

std::string MainWindow::currentFloor() const {
    FloorScene* scene = currentScene();
    return scene ? scene->floorId() : std::string{};
}

void MainWindow::setCurrentFloor(const std::string& floorId) {
    const auto it = m_views.find(floorId);
    if (it == m_views.end()) return;
    if (m_stale[floorId]) {
        const bool first = !it->second->floorScene()->isBuilt();
        it->second->floorScene()->rebuild();
        m_stale[floorId] = false;
        // Fitted once drawn, and again as the window settles until the user zooms or pans.
        if (first) it->second->fitUntilUserZooms();
    }
    if (FloorView* old = currentView(); old && old != it->second) old->setTool(nullptr);
    m_stack->setCurrentWidget(it->second);
    if (m_currentTool) it->second->setTool(m_currentTool);
    m_floors->setCurrentFloor(floorId);
    onSelectionChanged();
}

void MainWindow::onDocumentChanged(const ChangeEvent& event) {
    const bool wasStale = builtMapIsStale();
    ++m_editCount;
    // A renamed floor stays the one shown (the views are rebuilt under the new id just below).
    if (!event.renamedFloor.empty() && !event.floorIds.empty() && event.floorIds.front() == m_floors->currentFloor())
        m_floors->setCurrentFloor(event.renamedFloor);
    if (event.type != ChangeEvent::Type::Elements) {
        // Floors were added, removed or reordered, or their properties changed.
        bool sameFloors = m_views.size() == m_document->building().floors.size();
        for (const Floor& floor : m_document->building().floors) sameFloors = sameFloors && m_views.count(floor.id);
        if (!sameFloors) rebuildViews();
    }
    // Every floor's drawing can show a neighbour (faint floors), so all go stale; the visible one redraws now.
    for (auto& [id, view] : m_views) m_stale[id] = true;
    if (FloorScene* scene = currentScene()) {
        // Drop selected ids that no longer exist (deleted, undone).
        std::vector<std::string> kept;
        for (const std::string& id : scene->selectedIds())
            if (findElement(m_document->building(), id)) kept.push_back(id);
        scene->rebuild();
        scene->setSelectedIds(kept);
        m_stale[scene->floorId()] = false;
    }
    m_properties->refresh();
    m_floors->refresh();
    m_validationTimer->start();
    m_3dStale = true;
    if (m_tabs->currentIndex() == 1) update3d();
    if (!wasStale && builtMapIsStale() && m_showAccuracy && m_accuracy) refreshOverlays();  // dim the overlay, once
}

BuildingView3D* MainWindow::view3d() {
    if (!m_view3d) {
        m_view3d = new BuildingView3D;
        m_page3d->layout()->addWidget(m_view3d);
    }
    return m_view3d;
}

void MainWindow::update3d() {
    if (!m_3dStale || !m_document) return;
    view3d()->setBuilding(m_document->building());
    m_3dStale = false;
}

void MainWindow::onSelectionChanged() {
    FloorScene* scene = currentScene();
    m_properties->setSelection(scene ? scene->selectedIds() : std::vector<std::string>{});
    if (m_showHeatmap) refreshOverlays();
}

void MainWindow::refreshOverlays() {
    std::string heatmapAp;
    if (FloorScene* scene = currentScene())
        for (const std::string& id : scene->selectedIds())
            if (const auto placed = findElement(m_document->building(), id); placed && kindOf(placed->value) == ElementKind::AccessPoint)
                heatmapAp = id;
    for (auto& [id, view] : m_views) {
        FloorScene* scene = view->floorScene();
        const bool built = m_builtMap && m_builtMap->ok;
        scene->setNavMeshOverlay(built && m_showNavMesh ? m_builtMap->navTriangles(id) : std::vector<QPolygonF>{});
        scene->setNavGridOverlay(built && m_showNavGrid ? m_builtMap->gridPoints(id) : std::vector<QPointF>{});
        // One colour layer: the selected access point's heatmap when asked for, else the coverage.
        // One colour layer: the selected access point's heatmap when asked for, else the expected
        // accuracy, else the coverage.
        std::vector<std::pair<QPolygonF, QColor>> cells;
        std::optional<FloorScene::AccuracyLegend> legend;
        const bool accuracy = built && m_showAccuracy && m_accuracy && m_accuracySource == m_builtMap;
        if (built && m_showHeatmap && !heatmapAp.empty()) cells = m_builtMap->heatmap(id, heatmapAp);
        else if (accuracy && m_accuracy->figures(id)) {
            cells = m_accuracy->cells(id);
            const bool stale = builtMapIsStale();
            if (stale)
                for (auto& cell : cells) cell.second = staleOverlayColour(cell.second);
            const FloorAccuracy& f = *m_accuracy->figures(id);
            FloorScene::AccuracyLegend l;
            l.stale = stale;
            l.scaleMaxM = kAccuracyScaleMaxM;
            for (int i = 0; i < 20; ++i) l.bar.push_back(accuracyColour(kAccuracyScaleMaxM * (i + 0.5) / 20));
            for (int i = 0; i <= 4; ++i) l.ticksM.push_back(kAccuracyScaleMaxM * i / 4);
            l.figures = QStringLiteral("%1: median %2 m, p90 %3 m, %4 % within %5 m")
                            .arg(QString::fromStdString(id), QString::fromStdString(libfloor::formatNumber(f.medianM, 2)),
                                 QString::fromStdString(libfloor::formatNumber(f.p90M, 2)),
                                 QString::fromStdString(libfloor::formatNumber(100.0 * f.shareUnderTarget, 1)),
                                 QString::fromStdString(libfloor::formatNumber(m_accuracy->map.targetM, 2)));
            legend = std::move(l);
        } else if (built && m_showCoverage) cells = m_builtMap->coverage(id);
        scene->setHeatmapOverlay(std::move(cells));
        scene->setAccuracyLegend(std::move(legend));
        std::vector<FloorScene::ProposalMarker> markers;
        if (m_proposals)
            for (const Proposal& p : m_proposals->proposals())
                if (p.state == ProposalState::Pending && p.floorId == id)
                    markers.push_back({QPointF(p.device.position.x, -p.device.position.y), p.device.beacon,
                                       QStringLiteral("%1\np90 %2 → %3 m")
                                           .arg(QString::fromStdString(p.device.id),
                                                QString::fromStdString(libfloor::formatNumber(p.device.p90BeforeM, 2)),
                                                QString::fromStdString(libfloor::formatNumber(p.device.p90AfterM, 2)))});
        scene->setProposalOverlay(std::move(markers));
        const auto route = m_routeByFloor.find(id);
        scene->setRouteOverlay(route == m_routeByFloor.end() ? QPolygonF() : route->second);
    }
}

void MainWindow::startBuild() {
    if (m_build->isRunning()) return;
    // A plan or accuracy map of the document as it was: the new build's map replaces it (and
    // the overlay, when on, is computed for that one).
    if (m_plan->isRunning() && !m_plan->isPlanRunning()) m_accuracyCancelledFor = m_builtMap;
    m_plan->cancel();
    m_buildStartEdit = m_editCount;
    auto* dialog = new QProgressDialog(QStringLiteral("Building the map…"), QStringLiteral("Cancel"), 0, 100, this);
    dialog->setObjectName(QStringLiteral("buildProgress"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setMinimumDuration(300);
    dialog->setValue(0);
    connect(m_build, &BuildController::progress, dialog, [dialog](int percent, const QString& stage) {
        dialog->setValue(percent);
        dialog->setLabelText(QStringLiteral("Building the map: %1").arg(stage));
    });
    connect(dialog, &QProgressDialog::canceled, m_build, &BuildController::cancel);
    connect(m_build, &BuildController::finished, dialog, &QProgressDialog::close);
    connect(m_build, &BuildController::canceled, dialog, &QProgressDialog::close);
    showStatus(QStringLiteral("Building the map…"));
    m_build->start(m_document->building());
}

void MainWindow::applyBuiltMap(std::shared_ptr<BuiltMap> map) {
    m_builtMap = std::move(map);
    m_builtMapEdit = m_buildStartEdit;
    m_routeByFloor.clear();
    std::vector<Diagnostic> diagnostics = m_document->diagnostics();
    for (const Diagnostic& d : m_builtMap->diagnostics)
        if (std::find(diagnostics.begin(), diagnostics.end(), d) == diagnostics.end()) diagnostics.push_back(d);
    m_issues->setDiagnostics(diagnostics);
    refreshOverlays();
    showStatus(QString::fromStdString(m_builtMap->summary));
    ensureAccuracy();  // the overlay, when on, follows the new build
}

void MainWindow::ensureAccuracy() {
    if (!m_showAccuracy || !m_builtMap || !m_builtMap->ok || m_accuracySource == m_builtMap || m_plan->isRunning() ||
        m_accuracyCancelledFor == m_builtMap)
        return;
    if (m_plan->startAccuracy(m_builtMap)) showStatus(QStringLiteral("Computing the expected-accuracy map…"));
}

void MainWindow::cancelPlanning() {
    if (!m_plan->isRunning()) return;
    if (!m_plan->isPlanRunning()) m_accuracyCancelledFor = m_builtMap;
    m_plan->cancel();
    showStatus(QStringLiteral("Cancelling…"));
}

void MainWindow::planDevices() {
    if (m_plan->isRunning()) {
        showStatus(QStringLiteral("Planning is busy; try again when it is done."));
        return;
    }
    PlanDialog dialog(this);
    dialog.setOptions(m_planOptions);
    if (dialog.exec() != QDialog::Accepted) return;
    startPlan(dialog.options());
}

bool MainWindow::startPlan(const PlacementOptions& options) {
    if (const std::string problem = checkPlacementOptions(options); !problem.empty()) {
        showStatus(QString::fromStdString("Plan: " + problem));
        return false;
    }
    if (!m_plan->startPlan(m_document->building(), options)) return false;
    m_planOptions = options;
    m_planGeneration = m_documentGeneration;
    showStatus(QStringLiteral("Planning: building the map and searching for places…"));
    return true;
}

void MainWindow::applyPlan(std::shared_ptr<const PlanResult> result, const Building& building) {
    std::vector<Diagnostic> diagnostics = m_document->diagnostics();
    for (const Diagnostic& d : result->diagnostics)
        if (std::find(diagnostics.begin(), diagnostics.end(), d) == diagnostics.end()) diagnostics.push_back(d);
    m_issues->setDiagnostics(diagnostics);
    if (!result->ok) {
        showStatus(QString::fromStdString(result->message));
        return;
    }
    if (m_proposals) disconnect(m_proposals.get(), nullptr, this, nullptr);
    m_proposals = std::make_shared<ProposalList>(building, result->devices, result->options);
    connect(m_proposals.get(), &ProposalList::changed, this, &MainWindow::refreshOverlays);
    QStringList floors;
    for (std::size_t f = 0; f < result->before.map.floors.size() && f < result->after.map.floors.size(); ++f) {
        const FloorAccuracy& before = result->before.map.floors[f];
        const FloorAccuracy& after = result->after.map.floors[f];
        floors << QStringLiteral("%1: p90 %2 → %3 m").arg(QString::fromStdString(before.floorId),
                                                         QString::fromStdString(libfloor::formatNumber(before.p90M, 2)),
                                                         QString::fromStdString(libfloor::formatNumber(after.p90M, 2)));
    }
    m_planPanel->setProposals(m_proposals, QStringLiteral("%1 proposed devices; with all of them, %2")
                                               .arg(result->devices.size())
                                               .arg(floors.join(QStringLiteral(", "))));
    m_planDock->show();
    m_planDock->raise();
    refreshOverlays();
    showStatus(QString::fromStdString(result->message));
}

void MainWindow::activateElement(const std::string& id) {
    const auto placed = findElement(m_document->building(), id);
    std::string floor;
    if (placed) floor = floorOfElement(m_document->building(), placed->value);
    else if (findFloor(m_document->building(), id)) floor = id;
    if (placed && kindOf(placed->value) == ElementKind::Elevator) {
        const auto& floors = std::get<Elevator>(placed->value).floors;
        if (!floors.empty()) floor = floors.front();
    }
    if (!floor.empty()) setCurrentFloor(floor);
    m_tabs->setCurrentIndex(0);
    if (FloorScene* scene = currentScene(); scene && placed) {
        scene->setSelectedIds({id});
        for (QGraphicsItem* item : scene->items())
            if (item->data(FloorScene::kIdRole).toString().toStdString() == id) currentView()->ensureVisible(item);
    }
    const QString name = QString::fromStdString(id);
    showStatus(placed           ? QStringLiteral("Selected %1").arg(name)
               : floor == id    ? QStringLiteral("Showing floor %1").arg(name)
                                : QStringLiteral("'%1' is not an element of the building").arg(name));
}

void MainWindow::showStatus(const QString& message) {
    if (!message.isEmpty()) statusBar()->showMessage(message, 8000);
}

void MainWindow::updateTitle() {
    const QString path = m_document->filePath();
    const QString name = path.isEmpty() ? QStringLiteral("untitled") : QFileInfo(path).fileName();
    setWindowTitle(QStringLiteral("%1%2 — floor-editor").arg(name, m_document->isDirty() ? QStringLiteral(" *") : QString()));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    // A deliberate close: the recovery file of this document is no longer needed.
    RecoveryStore(m_recoveryDirectory).discard(m_document->filePath());
    event->accept();
}

}  // namespace libfloor::editor
