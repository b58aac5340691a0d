// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/building_import.hpp"

#include "core/ilc_site_import.hpp"

#include <QFileInfo>

#include <array>

namespace libfloor::editor {
namespace {

constexpr std::array<ImporterInfo, 5> kImporters{{
    {ImportFormat::IlcLayout, "ILC layout", "import-ilc", true, "", "import ilc"},
    {ImportFormat::GeoJson, "GeoJSON / IMDF file", "import-geojson", false, "GeoJSON (*.geojson *.json)", "import geojson"},
    {ImportFormat::ImdfFolder, "IMDF folder", "import-imdf-folder", true, "", "import geojson"},
    {ImportFormat::Osm, "OpenStreetMap indoor", "import-osm", false, "OpenStreetMap (*.osm *.osm.pbf)", "import osm"},
    {ImportFormat::IndoorGml, "IndoorGML", "import-indoorgml", false, "IndoorGML (*.gml *.xml)", "import indoorgml"},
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
    }
    return {};
}

}  // namespace libfloor::editor
