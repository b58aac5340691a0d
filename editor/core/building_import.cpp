// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/building_import.hpp"

#include "core/ilc_site_import.hpp"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <array>

namespace libfloor::editor {
namespace {

constexpr std::array<ImporterInfo, 7> kImporters{{
    {ImportFormat::IlcLayout, "ILC layout", "import-ilc", true, false, "", "import ilc"},
    {ImportFormat::GeoJson, "GeoJSON / IMDF file", "import-geojson", false, false, "GeoJSON (*.geojson *.json)", "import geojson"},
    {ImportFormat::ImdfFolder, "IMDF folder", "import-imdf-folder", true, false, "", "import geojson"},
    {ImportFormat::Osm, "OpenStreetMap indoor", "import-osm", false, false, "OpenStreetMap (*.osm *.osm.pbf)", "import osm"},
    {ImportFormat::IndoorGml, "IndoorGML", "import-indoorgml", false, false, "IndoorGML (*.gml *.xml)", "import indoorgml"},
    {ImportFormat::Dxf, "DXF plan", "import-dxf", false, false, "DXF (*.dxf)", "import dxf"},
    {ImportFormat::IlcWalks, "ILC walks", "import-ilc-walks", true, true, "", "import ilc-walks"},
}};

BuildingImport fromResult(ImportResult imported) {
    BuildingImport result;
    result.diagnostics = std::move(imported.diagnostics);
    if (!imported.building) return result;
    result.document = std::make_unique<Document>(std::move(*imported.building));
    result.document->markUnsaved();  // nothing on disk holds it yet
    return result;
}

}  // namespace

std::span<const ImporterInfo> importers() { return kImporters; }

const ImporterInfo& importerInfo(ImportFormat format) {
    for (const ImporterInfo& info : kImporters)
        if (info.format == format) return info;
    return kImporters.front();  // unreachable: the table lists every format
}

BuildingImport importBuilding(const ImportRequest& request) {
    const ImporterInfo& info = importerInfo(request.format);
    const QFileInfo path(request.path);
    if (request.path.isEmpty() || !path.exists() || path.isDir() != info.pathIsFolder) {
        BuildingImport missing;
        const QString problem = !path.exists()       ? QStringLiteral("no such %1").arg(info.pathIsFolder ? "folder" : "file")
                                : info.pathIsFolder ? QStringLiteral("not a folder")
                                                    : QStringLiteral("a folder, not a file");
        missing.error = QStringLiteral("Cannot read %1: %2").arg(request.path, problem);
        return missing;
    }
    const std::string file = request.path.toStdString();
    switch (request.format) {
    case ImportFormat::IlcLayout: {
        IlcSiteImport site = importIlcSite(request.path, request.ilc);
        BuildingImport result;
        result.document = std::move(site.document);
        result.diagnostics = std::move(site.diagnostics);
        result.error = site.error;
        return result;
    }
    case ImportFormat::GeoJson:
    case ImportFormat::ImdfFolder: return fromResult(importGeoJson(file, request.geoJson));
    case ImportFormat::Osm: return fromResult(importOsm(file, request.osm));
    case ImportFormat::IndoorGml: return fromResult(importIndoorGml(file, request.indoorGml));
    case ImportFormat::Dxf: return fromResult(importDxf(file, request.dxf));
    case ImportFormat::IlcWalks: {
        BuildingImport walks;
        walks.error = QStringLiteral("ILC walks are added to the open building, not imported as one");
        return walks;
    }
    }
    return {};
}

bool WalkImport::failed() const {
    return !error.isEmpty() ||
           std::any_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

WalkImport importWalks(const Building& building, const ImportRequest& request) {
    WalkImport result;
    const QFileInfo path(request.path);
    if (request.path.isEmpty() || !path.exists()) {
        result.error = QStringLiteral("Cannot read %1: no such file or folder").arg(request.path);
        return result;
    }
    std::vector<std::string> files;
    if (path.isDir()) {
        for (const QFileInfo& entry : QDir(request.path).entryInfoList({QStringLiteral("*.txt")}, QDir::Files | QDir::CaseSensitive))
            files.push_back(entry.filePath().toStdString());
        std::sort(files.begin(), files.end());  // byte order, as the subcommand takes them
        if (files.empty()) {
            result.error = QStringLiteral("%1 holds no *.txt walk files").arg(request.path);
            return result;
        }
    } else {
        files.push_back(request.path.toStdString());
    }
    ImportResult imported = importIlcWalks(building, files, request.walks);
    result.diagnostics = std::move(imported.diagnostics);
    if (result.failed() || !imported.building) return result;
    // The importer appends the walks it made to the building's own.
    for (std::size_t i = building.walks.size(); i < imported.building->walks.size(); ++i)
        result.walks.push_back({std::move(imported.building->walks[i]), std::string(), i});
    return result;
}

}  // namespace libfloor::editor
