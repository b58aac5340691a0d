// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: File > Import <format> — the import dialog, the import and its notes in the Issues panel.
#include "gui/main_window.hpp"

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

QString describeFailure(const BuildingImport& result, const QString& path, std::size_t limit = 8) {
    if (!result.error.isEmpty()) return result.error;
    QStringList lines;
    const std::string name = QFileInfo(path).fileName().toStdString();
    for (std::size_t i = 0; i < result.diagnostics.size() && i < limit; ++i)
        lines << QString::fromStdString(formatDiagnostic(result.diagnostics[i], name));
    if (result.diagnostics.size() > limit) lines << QStringLiteral("… and %1 more").arg(result.diagnostics.size() - limit);
    return lines.join('\n');
}

}  // namespace

void MainWindow::importWithDialog(ImportFormat format) {
    if (!maybeSave()) return;
    ImportDialog dialog(format, this);
    if (dialog.exec() != QDialog::Accepted) return;
    importBuilding(dialog.request());
}

bool MainWindow::importBuilding(const ImportRequest& request) {
    BuildingImport result = editor::importBuilding(request);
    if (!result.document) {
        QMessageBox::critical(this, QStringLiteral("Import failed"), describeFailure(result, request.path));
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

bool MainWindow::importGeoJsonPath(const QString& path) {
    ImportRequest request;
    request.format = QFileInfo(path).isDir() ? ImportFormat::ImdfFolder : ImportFormat::GeoJson;
    request.path = path;
    return importBuilding(request);
}

}  // namespace libfloor::editor
