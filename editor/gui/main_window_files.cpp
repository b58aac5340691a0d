// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: files (open, save, recovery, export), the clipboard and screenshots; imports are in
// main_window_import.cpp.
#include "gui/main_window.hpp"

#include "core/background_calibration.hpp"
#include "core/clipboard_json.hpp"
#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_store.hpp"
#include "core/recovery_store.hpp"
#include "gui/background_image.hpp"
#include "gui/build_controller.hpp"
#include "gui/building_view_3d.hpp"
#include "gui/built_map.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/georeference_background_dialog.hpp"
#include "gui/scene_coordinates.hpp"

#include <libfloor/export/floor_svg.hpp>
#include <libfloor/export/mesh_export.hpp>
#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/model/georeference.hpp>

#include <QApplication>
#include <QClipboard>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>

namespace libfloor::editor {
namespace {

constexpr const char* kFloorplanFilter = "Floorplans (*.floorplan.json);;JSON (*.json)";

QString describe(const std::vector<Diagnostic>& diagnostics, const QString& file, std::size_t limit = 8) {
    QStringList lines;
    for (std::size_t i = 0; i < diagnostics.size() && i < limit; ++i)
        lines << QString::fromStdString(formatDiagnostic(diagnostics[i], QFileInfo(file).fileName().toStdString()));
    if (diagnostics.size() > limit) lines << QStringLiteral("… and %1 more").arg(diagnostics.size() - limit);
    return lines.join('\n');
}

}  // namespace

bool MainWindow::maybeSave() {
    if (!m_document || !m_document->isDirty()) return true;
    const auto answer = QMessageBox::warning(this, QStringLiteral("Unsaved changes"),
                                             QStringLiteral("The building has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

bool MainWindow::saveTo(const QString& path, QString* error) {
    const QString previous = m_document->filePath();
    if (!m_document->save(path, error)) return false;
    if (previous != m_document->filePath()) RecoveryStore(m_recoveryDirectory).discard(previous);
    return true;
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty()) return saveAs();
    QString error;
    if (!saveTo(m_document->filePath(), &error)) {
        QMessageBox::critical(this, QStringLiteral("Save failed"), error);
        return false;
    }
    showStatus(QStringLiteral("Saved %1").arg(m_document->filePath()));
    return true;
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save floorplan"), m_document->filePath(),
                                                QString::fromLatin1(kFloorplanFilter));
    if (path.isEmpty()) return false;
    if (!path.endsWith(QLatin1String(".json"))) path += QStringLiteral(".floorplan.json");
    QString error;
    if (!saveTo(path, &error)) {
        QMessageBox::critical(this, QStringLiteral("Save failed"), error);
        return false;
    }
    showStatus(QStringLiteral("Saved %1").arg(path));
    return true;
}

void MainWindow::newDocument() {
    if (!maybeSave()) return;
    discardRecoveryOfDirtyDocument();
    Building building;
    building.id = "building";
    building.name = "New building";
    Floor floor;
    floor.id = "F0";
    floor.name = "Ground floor";
    building.floors.push_back(floor);
    setDocument(std::make_unique<Document>(std::move(building)));
}

void MainWindow::open() {
    if (!maybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(this, QStringLiteral("Open floorplan"), QString(),
                                                      QString::fromLatin1(kFloorplanFilter));
    if (!path.isEmpty()) openFile(path);
}

bool MainWindow::openFile(const QString& path) {
    std::vector<Diagnostic> diagnostics;
    auto document = Document::open(path, &diagnostics);
    if (!document) {
        QMessageBox::critical(this, QStringLiteral("Cannot open %1").arg(QFileInfo(path).fileName()), describe(diagnostics, path));
        return false;
    }
    discardRecoveryOfDirtyDocument();
    setDocument(std::move(document));
    showStatus(QStringLiteral("Opened %1").arg(path));
    return true;
}

void MainWindow::discardRecoveryOfDirtyDocument() {
    // Only a document with unsaved changes (the user chose to discard them) has a recovery file
    // of this session. A clean one, such as the empty building of a fresh start, must not take
    // an earlier session's recovery file with it.
    if (m_document && m_document->isDirty()) RecoveryStore(m_recoveryDirectory).discard(m_document->filePath());
}

int MainWindow::askToRecover(const RecoveryEntry& entry) {
    if (m_recoverWithoutAsking) return QMessageBox::Yes;
    const QString when = QFileInfo(entry.recoveryFile).lastModified().toString(Qt::ISODate);
    const QString what = entry.documentPath.isEmpty() ? QStringLiteral("an unsaved building") : entry.documentPath;
    const auto answer = QMessageBox::question(
        this, QStringLiteral("Recover unsaved work?"),
        QStringLiteral("The editor found unsaved work on %1 from %2.\nRecover it? (No discards it.)").arg(what, when),
        QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel);
    return answer;  // Cancel: ask again at the next start
}

bool MainWindow::restore(const RecoveryEntry& entry) {
    const LoadResult loaded = loadFloorplan(entry.recoveryFile.toStdString());
    if (!loaded.building) {
        QMessageBox::critical(this, QStringLiteral("Recovery failed"), describe(loaded.diagnostics, entry.recoveryFile));
        return false;
    }
    auto document = std::make_unique<Document>(*loaded.building, entry.documentPath);
    document->markUnsaved();
    setDocument(std::move(document));
    showStatus(QStringLiteral("Recovered unsaved work; save it to keep it"));
    return true;
}

bool MainWindow::offerRecovery() {
    const RecoveryStore store(m_recoveryDirectory);
    for (const RecoveryEntry& entry : store.entries()) {
        const int answer = askToRecover(entry);
        if (answer == QMessageBox::Cancel) return false;
        if (answer == QMessageBox::No) {
            store.discard(entry.documentPath);
            continue;
        }
        if (restore(entry)) return true;
    }
    return false;
}

bool MainWindow::offerRecoveryOfOpenDocument() {
    const QString path = m_document->filePath();
    if (path.isEmpty()) return false;
    const RecoveryStore store(m_recoveryDirectory);
    const RecoveryEntry entry{store.recoveryFileFor(path), QFileInfo(path).absoluteFilePath()};
    const QFileInfo recovery(entry.recoveryFile);
    // An older recovery file lost against a later save of the document (by another program,
    // say): it is left alone and replaced by this session's first autosave.
    if (!recovery.exists() || recovery.lastModified() <= QFileInfo(path).lastModified()) return false;
    const int answer = askToRecover(entry);
    if (answer == QMessageBox::No) store.discard(path);
    return answer == QMessageBox::Yes && restore(entry);
}

void MainWindow::exportGltf() {
    QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Export 3D model"), QString(),
                                                QStringLiteral("glTF binary (*.glb);;glTF (*.gltf);;Wavefront OBJ (*.obj)"));
    if (path.isEmpty()) return;
    const auto format = meshFormatFromPath(path.toStdString());
    if (!format) {
        QMessageBox::critical(this, QStringLiteral("Export failed"), QStringLiteral("Use the extension .glb, .gltf or .obj."));
        return;
    }
    const BuildingMesh mesh = buildBuildingMesh(m_document->building());
    std::string error;
    if (!exportMesh(mesh, m_document->building(), *format, path.toStdString(), {}, &error)) {
        QMessageBox::critical(this, QStringLiteral("Export failed"), QString::fromStdString(error));
        return;
    }
    showStatus(QStringLiteral("Exported %1").arg(path));
}

void MainWindow::exportSvg() {
    const std::string floor = currentFloor();
    QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Export plan of %1").arg(QString::fromStdString(floor)),
                                                QString::fromStdString(floor) + QStringLiteral(".svg"), QStringLiteral("SVG (*.svg)"));
    if (path.isEmpty()) return;
    std::vector<Diagnostic> diagnostics;
    // The walls the scene has joined are drawn as they are, not joined again.
    const Building& building = m_document->building();
    const Floor* shown = findFloor(building, floor);
    const FloorFootprints* joined = shown && currentScene() ? currentScene()->joinedWalls(*shown) : nullptr;
    const std::string svg = joined ? renderFloorSvg(building, floor, *joined, {}, &diagnostics)
                                   : renderFloorSvg(building, floor, {}, &diagnostics);
    std::string error;
    if (svg.empty() || !writeFileAtomically(path.toStdString(), svg, &error)) {
        QMessageBox::critical(this, QStringLiteral("Export failed"), svg.empty() ? describe(diagnostics, path) : QString::fromStdString(error));
        return;
    }
    showStatus(QStringLiteral("Exported %1").arg(path));
}

void MainWindow::setBackground() {
    const std::string floorId = currentFloor();
    if (floorId.empty()) return;
    const QString path = QFileDialog::getOpenFileName(this, QStringLiteral("Background of %1").arg(QString::fromStdString(floorId)),
                                                      QString(), backgroundFileFilter());
    if (path.isEmpty()) return;
    QString error;
    if (!setBackgroundFile(floorId, path, &error)) QMessageBox::critical(this, QStringLiteral("Background"), error);
}

bool MainWindow::setBackgroundFile(const std::string& floorId, const QString& path, QString* error) {
    FloorBackground background;
    QString status;
    if (isDrawingBackground(path)) {
        const std::optional<BackgroundDrawing> drawing = loadBackgroundDrawing(path, error);
        if (!drawing) return false;
        // Where the drawing's own coordinates put it, in metres by its units: a plan drawn in the
        // building's frame lines up at once, any other is dragged, turned and calibrated.
        background.position = drawing->origin;
        background.width = drawing->width;
        background.height = drawing->height;
        background.opacity = 1.0;  // thin lines: full strength, the elements are drawn over them
        status = drawing->units.isEmpty()
                     ? QStringLiteral("DXF background set (%1 lines); it names no unit, so drawing units are taken as metres: "
                                      "calibrate it with two points of known distance").arg(drawing->polylines)
                     : QStringLiteral("DXF background set (%1 lines, %2 converted to metres); calibrate it if it is off")
                           .arg(drawing->polylines).arg(drawing->units);
    } else {
        const QImage image = loadBackgroundImage(path, 0, error);
        if (image.isNull()) return false;
        // 5 cm per pixel until calibrated: a typical scanned plan then comes out building-sized.
        background.width = image.width() * 0.05;
        background.height = image.height() * 0.05;
        status = QStringLiteral("Background set; calibrate it with two points of known distance");
    }
    // Stored relative to the floorplan once it has a file, so the two can move together.
    const QString base = m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
    background.path = (base.isEmpty() ? path : QDir(base).relativeFilePath(path)).toStdString();
    background.locked = false;
    if (const QString refused = setFloorBackground(*m_document, floorId, background); !refused.isEmpty()) {
        if (error) *error = refused;
        return false;
    }
    showStatus(status);
    return true;
}

void MainWindow::placeBackgroundByGeoreference() {
    const std::string floorId = currentFloor();
    const Floor* floor = findFloor(m_document->building(), floorId);
    if (!floor || !floor->background) {
        QMessageBox::information(this, QStringLiteral("Background"), QStringLiteral("Set a background for this floor first."));
        return;
    }
    const std::optional<GeoOrigin> origin = effectiveGeoOrigin(m_document->building().georeference);
    if (!origin) {
        QMessageBox::information(this, QStringLiteral("Background"),
                                 QStringLiteral("The building is not georeferenced. Select nothing and set its "
                                                "georeference origin in the property panel first."));
        return;
    }
    // Start from where the background lies now, so small corrections are small edits.
    GeoreferenceBackgroundDialog dialog(geoPositionOf(*origin, backgroundPoint(*floor->background, 0.0, 0.0)),
                                        geoPositionOf(*origin, backgroundPoint(*floor->background, 1.0, 1.0)), this);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString error = placeFloorBackgroundByGeoreference(*m_document, floorId, dialog.southWest(), dialog.northEast());
    if (!error.isEmpty()) QMessageBox::critical(this, QStringLiteral("Background"), error);
    else showStatus(QStringLiteral("Background placed by its corner coordinates"));
}

void MainWindow::saveBundle() {
    if (!m_builtMap || !m_builtMap->ok) {
        QMessageBox::information(this, QStringLiteral("Map bundle"), QStringLiteral("Build the map first (Build ▸ Build map)."));
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save map bundle"), QString(), QStringLiteral("Map bundles (*.fmap);;All files (*)"));
    if (path.isEmpty()) return;
    std::string error;
    const std::string_view bytes(reinterpret_cast<const char*>(m_builtMap->bytes.data()), m_builtMap->bytes.size());
    if (!writeFileAtomically(path.toStdString(), bytes, &error)) QMessageBox::critical(this, QStringLiteral("Save failed"), QString::fromStdString(error));
    else showStatus(QStringLiteral("Saved %1").arg(path));
}

void MainWindow::copySelection() {
    FloorScene* scene = currentScene();
    if (!scene || scene->selectedIds().empty()) return;
    const std::string text = copyElements(m_document->building(), scene->floorId(), scene->selectedIds());
    QApplication::clipboard()->setText(QString::fromStdString(text));
    showStatus(QStringLiteral("Copied %1 elements").arg(scene->selectedIds().size()));
}

void MainWindow::pasteClipboard() {
    FloorScene* scene = currentScene();
    if (!scene) return;
    std::vector<std::string> ids;
    const std::string text = QApplication::clipboard()->text().toStdString();
    // Pasting onto the floor it came from puts the copy beside the original; onto another floor, in place.
    const bool sameFloor = copiedFromFloor(text) == scene->floorId();
    const QString error = pasteElements(*m_document, text, scene->floorId(), sameFloor ? Vec2{1, -1} : Vec2{}, &ids);
    if (!error.isEmpty()) {
        showStatus(error);
        return;
    }
    scene->setSelectedIds(ids);
}

void MainWindow::deleteSelection() {
    FloorScene* scene = currentScene();
    if (!scene || scene->selectedIds().empty()) return;
    showStatus(removeElements(*m_document, scene->selectedIds()));
}

void MainWindow::rotateSelection(double degrees) {
    FloorScene* scene = currentScene();
    if (!scene || scene->selectedIds().empty()) return;
    showStatus(rotateElements(*m_document, scene->selectedIds(), degrees));
}

void MainWindow::selectAll() {
    if (FloorScene* scene = currentScene()) scene->setSelectedIds(elementsOnFloor(m_document->building(), scene->floorId()));
}

bool MainWindow::saveScreenshots(const QString& directory, const QString& stem, QString* error) {
    if (!QDir().mkpath(directory)) {
        if (error) *error = QStringLiteral("Cannot create %1").arg(directory);
        return false;
    }
    m_tabs->setCurrentIndex(0);
    for (const Floor& floor : m_document->building().floors) {
        setCurrentFloor(floor.id);
        QApplication::processEvents();
        currentView()->zoomToFit();
        QApplication::processEvents();
        const QString file = QDir(directory).filePath(QStringLiteral("%1-%2-2d.png").arg(stem, QString::fromStdString(floor.id)));
        if (!grab().save(file)) {
            if (error) *error = QStringLiteral("Cannot write %1").arg(file);
            return false;
        }
    }
    m_tabs->setCurrentIndex(1);
    QApplication::processEvents();
    const QString file = QDir(directory).filePath(QStringLiteral("%1-3d.png").arg(stem));
    if (!view3d()->grabFramebuffer().save(file)) {
        if (error) *error = QStringLiteral("Cannot write %1").arg(file);
        return false;
    }
    // Each floor on its own, as the floor isolation shows it.
    for (const Floor& floor : m_document->building().floors) {
        view3d()->setIsolatedFloor(floor.id);
        const QString isolated = QDir(directory).filePath(QStringLiteral("%1-%2-3d.png").arg(stem, QString::fromStdString(floor.id)));
        if (!view3d()->grabFramebuffer().save(isolated)) {
            if (error) *error = QStringLiteral("Cannot write %1").arg(isolated);
            return false;
        }
    }
    view3d()->setIsolatedFloor({});
    m_tabs->setCurrentIndex(0);
    return true;
}

}  // namespace libfloor::editor
