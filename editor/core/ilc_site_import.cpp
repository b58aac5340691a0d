// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/ilc_site_import.hpp"

#include <libfloor/import/ilc_import.hpp>

#include <QDir>
#include <QFileInfo>

namespace libfloor::editor {

IlcSiteImport importIlcSite(const QString& root, IlcLayoutOptions options) {
    IlcSiteImport result;
    for (const QFileInfo& info : QDir(root).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name))
        if (QFileInfo::exists(info.filePath() + QStringLiteral("/geojson_map.json")))
            result.floorFolders.push_back(info.filePath().toStdString());
    if (result.floorFolders.empty()) {
        result.error = QStringLiteral("%1 holds no floor folders with a geojson_map.json.").arg(root);
        return result;
    }
    options.outputDirectory = root.toStdString();
    ImportResult imported = importIlcLayout(result.floorFolders, options);
    result.diagnostics = std::move(imported.diagnostics);
    if (!imported.building) return result;
    result.document = std::make_unique<Document>(std::move(*imported.building));
    result.document->markUnsaved();  // nothing on disk holds it yet
    return result;
}

}  // namespace libfloor::editor
