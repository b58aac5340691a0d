// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The editor window: one floor view per floor (stacked, the floors panel picks one), the 3D
// view, the tools, the panels (floors, properties, issues) and the file, edit, view and build
// menus. It owns the open Document; panels and tools read it and edit it only through its
// commands.

#include "gui/draw_defaults.hpp"
#include "gui/snapping.hpp"

#include <libfloor/plan/device_placement.hpp>

#include <QMainWindow>
#include <QPolygonF>

#include <map>
#include <memory>
#include <string>
#include <vector>

class QActionGroup;
class QLabel;
class QStackedWidget;
class QTabWidget;
class QComboBox;
class QPushButton;
class QDockWidget;
class QTimer;

namespace libfloor::editor {

class Autosaver;
struct RecoveryEntry;
class BuildController;
class BuildingView3D;
class Document;
class FloorScene;
class FloorView;
class FloorsPanel;
class IssuesPanel;
class PlanController;
class PlanPanel;
class ProposalList;
struct AccuracyOverlay;
struct PlanResult;
class PropertyPanel;
class Tool;
struct BuiltMap;
struct ChangeEvent;
struct ImportRequest;
enum class ImportFormat;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // `recoveryDirectory` empty: the default (RecoveryStore::defaultDirectory()).
    explicit MainWindow(QString recoveryDirectory = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    bool openFile(const QString& path);
    void setDocument(std::unique_ptr<Document> document);
    Document* document() const { return m_document.get(); }

    // Offers the recovery files of an earlier session; true when one was restored.
    bool offerRecovery();
    // Offers the recovery file of the open document when it is newer than the document (an
    // earlier session ended without saving); true when it was restored.
    bool offerRecoveryOfOpenDocument();
    // With true, the offers above restore without asking (floor-editor --recover).
    void setRecoverWithoutAsking(bool yes) { m_recoverWithoutAsking = yes; }
    // Floor ▸ Set background without the file dialog: an image (5 cm per pixel until calibrated),
    // a PDF page, or a DXF drawn as lines where its coordinates put it, in metres. False and
    // `error` set when the file cannot be read.
    bool setBackgroundFile(const std::string& floorId, const QString& path, QString* error);
    // Saves the document to `path` (it becomes the document's file); the recovery file of its
    // previous name goes too. False and `error` set when the file cannot be written.
    bool saveTo(const QString& path, QString* error);

    FloorView* currentView() const;
    FloorScene* currentScene() const;
    std::string currentFloor() const;
    void setCurrentFloor(const std::string& floorId);
    void selectTool(const QString& name);
    Tool* tool(const QString& name) const;
    // Created when first shown: an OpenGL widget in the window needs a platform with OpenGL.
    BuildingView3D* view3d();
    BuildController* buildController() const { return m_build; }
    std::shared_ptr<const BuiltMap> builtMap() const { return m_builtMap; }

    // Writes <stem>-<floor>-2d.png for every floor, <stem>-3d.png and <stem>-<floor>-3d.png (the
    // floor isolated in 3D) into `directory`.
    bool saveScreenshots(const QString& directory, const QString& stem, QString* error);

    void startBuild();
    void applyBuiltMap(std::shared_ptr<BuiltMap> map);
    // Build ▸ Plan… after its dialog: proposes devices for the document as it is now, in the
    // background; the Plan dock then lists them to accept or drop. False while a plan or an
    // accuracy map is being computed, or when the options are out of range.
    bool startPlan(const PlacementOptions& options);
    void applyPlan(std::shared_ptr<const PlanResult> result, const Building& building);
    PlanController* planController() const { return m_plan; }
    PlanPanel* planPanel() const { return m_planPanel; }
    std::shared_ptr<ProposalList> proposals() const { return m_proposals; }
    // The expected-accuracy map of the current built map, once computed (View ▸ Expected accuracy).
    std::shared_ptr<const AccuracyOverlay> accuracyOverlay() const { return m_accuracy; }
    // Whether the document was edited after the build the current built map came from (its
    // overlays are then out of date; the accuracy overlay says so and is dimmed).
    bool builtMapIsStale() const { return m_builtMap && m_editCount != m_builtMapEdit; }
    // Build ▸ Cancel planning: stops the running accuracy map or plan; the document is untouched.
    void cancelPlanning();
    // File > Import <format> after its dialog: the file or folder becomes a new unsaved document
    // and the importer's notes go to the Issues panel, each linked to the element it concerns.
    // On failure the importer's errors are shown and nothing changes.
    // File > Import ILC walks goes the same way, but adds the walks to the open document as one
    // undoable step.
    bool importBuilding(const ImportRequest& request);
    // The same for a GeoJSON file or an IMDF folder with the importer's default options.
    bool importGeoJsonPath(const QString& path);
    IssuesPanel* issuesPanel() const { return m_issues; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createTools();
    void createDocks();
    void rebuildViews();
    void onDocumentChanged(const ChangeEvent& event);
    void onSelectionChanged();
    void refreshOverlays();
    // Starts the expected-accuracy map of the built map when the overlay is on and it is missing.
    void ensureAccuracy();
    void planDevices();
    void updateTitle();
    void update3d();
    void showStatus(const QString& message);
    void activateElement(const std::string& id);

    void discardRecoveryOfDirtyDocument();
    int askToRecover(const RecoveryEntry& entry);  // a QMessageBox::StandardButton: Yes, No or Cancel
    bool restore(const RecoveryEntry& entry);
    bool maybeSave();
    bool save();
    bool saveAs();
    void newDocument();
    void open();
    void importWithDialog(ImportFormat format);
    bool importWalks(const ImportRequest& request);
    void exportGltf();
    void exportSvg();
    void setBackground();
    void placeBackgroundByGeoreference();
    void saveBundle();

    void copySelection();
    void pasteClipboard();
    void deleteSelection();
    void rotateSelection(double degrees);
    void selectAll();

    std::unique_ptr<Document> m_document;
    std::unique_ptr<Autosaver> m_autosaver;
    QString m_recoveryDirectory;
    bool m_recoverWithoutAsking = false;
    DrawDefaults m_defaults;
    SnapSettings m_snap;
    std::map<std::string, FloorView*> m_views;
    std::map<std::string, bool> m_stale;
    QTabWidget* m_tabs;
    QStackedWidget* m_stack;
    BuildingView3D* m_view3d;
    QWidget* m_page3d;
    QComboBox* m_isolateFloor;
    bool m_3dStale = true;
    FloorsPanel* m_floors;
    PropertyPanel* m_properties;
    IssuesPanel* m_issues;
    QTimer* m_validationTimer;
    QActionGroup* m_toolActions;
    std::vector<Tool*> m_tools;
    Tool* m_currentTool = nullptr;
    BuildController* m_build;
    std::shared_ptr<BuiltMap> m_builtMap;
    bool m_showNavMesh = true;
    bool m_showNavGrid = false;
    bool m_showHeatmap = false;
    bool m_showCoverage = false;
    std::map<std::string, QPolygonF> m_routeByFloor;
    PlanController* m_plan;
    PlanPanel* m_planPanel;
    QDockWidget* m_planDock = nullptr;
    bool m_showAccuracy = false;
    std::shared_ptr<const AccuracyOverlay> m_accuracy;
    std::shared_ptr<const BuiltMap> m_accuracySource;  // the built map m_accuracy is of
    // The built map whose accuracy map was cancelled: not started again for it until the overlay
    // is switched on again.
    std::shared_ptr<const BuiltMap> m_accuracyCancelledFor;
    QAction* m_cancelPlanning = nullptr;
    QPushButton* m_cancelPlanningButton = nullptr;  // in the status bar while a job runs
    // Document changes so far, the count when the running build started and when the current
    // built map's build started.
    long m_editCount = 0;
    long m_buildStartEdit = 0;
    long m_builtMapEdit = 0;
    std::shared_ptr<ProposalList> m_proposals;
    PlacementOptions m_planOptions;
    // Counts setDocument calls: a plan that finishes after another document was opened is dropped.
    int m_documentGeneration = 0;
    int m_planGeneration = -1;
};

}  // namespace libfloor::editor
