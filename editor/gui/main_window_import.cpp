// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: File > Import <format> — the import dialog, the import and its notes in the Issues panel.
#include "gui/main_window.hpp"

#include "core/add_elements_command.hpp"
#include "core/building_import.hpp"
#include "core/document.hpp"
#include "core/import_issues.hpp"
#include "gui/import_dialog.hpp"
#include "gui/issues_panel.hpp"

#include <QFileInfo>
#include <QMessageBox>
#include <QStringList>

namespace libfloor::editor {
namespace {

// The path's error, else the importer's errors (then its other notes), at most `limit` lines.
QString describeFailure(const QString& error, const std::vector<Diagnostic>& diagnostics, const QString& path,
                        std::size_t limit = 8) {
    if (!error.isEmpty()) return error;
    std::vector<const Diagnostic*> ordered;
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error) ordered.push_back(&d);
    for (const Diagnostic& d : diagnostics)
        if (d.severity != Severity::Error) ordered.push_back(&d);
    QStringList lines;
    const std::string name = QFileInfo(path).fileName().toStdString();
    for (std::size_t i = 0; i < ordered.size() && i < limit; ++i) lines << QString::fromStdString(formatDiagnostic(*ordered[i], name));
    if (ordered.size() > limit) lines << QStringLiteral("… and %1 more").arg(ordered.size() - limit);
    return lines.join('\n');
}

}  // namespace

void MainWindow::importWithDialog(ImportFormat format) {
    if (!importerInfo(format).addsToOpenBuilding && !maybeSave()) return;
    ImportDialog dialog(format, this);
    if (dialog.exec() != QDialog::Accepted) return;
    importBuilding(dialog.request());
}

bool MainWindow::importBuilding(const ImportRequest& request) {
    if (importerInfo(request.format).addsToOpenBuilding) return importWalks(request);
    BuildingImport result = editor::importBuilding(request);
    if (!result.document) {
        QMessageBox::critical(this, QStringLiteral("Import failed"), describeFailure(result.error, result.diagnostics, request.path));
        return false;
    }
    const std::size_t floors = result.document->building().floors.size();
    std::vector<ImportIssue> issues = importIssues(result.diagnostics, result.document->building(), request.path);
    setDocument(std::move(result.document));
    m_issues->setImportIssues(std::move(issues));
    showStatus(QStringLiteral("Imported %1 floors from %2 (%3 notes in the Issues panel); save it as a floorplan")
                   .arg(floors)
                   .arg(request.path)
                   .arg(result.diagnostics.size()));
    return true;
}

bool MainWindow::importWalks(const ImportRequest& request) {
    WalkImport result = editor::importWalks(m_document->building(), request);
    if (result.failed()) {
        QMessageBox::critical(this, QStringLiteral("Import failed"), describeFailure(result.error, result.diagnostics, request.path));
        return false;
    }
    const std::size_t added = result.walks.size();
    if (added > 0)
        m_document->undoStack()->push(new AddElementsCommand(*m_document, std::move(result.walks), QStringLiteral("Import ILC walks")));
    // After the push: the walks the notes name are elements now.
    m_issues->setImportIssues(importIssues(result.diagnostics, m_document->building(), request.path));
    showStatus(QStringLiteral("Imported %1 walks from %2 (%3 notes in the Issues panel)")
                   .arg(added)
                   .arg(request.path)
                   .arg(result.diagnostics.size()));
    return true;
}

bool MainWindow::importGeoJsonPath(const QString& path) {
    ImportRequest request;
    request.format = QFileInfo(path).isDir() ? ImportFormat::ImdfFolder : ImportFormat::GeoJson;
    request.path = path;
    return importBuilding(request);
}

}  // namespace libfloor::editor
