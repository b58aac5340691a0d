// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// File > Import without its dialogs: the importers of libfloor (the ones the mapcompiler's
// `import` subcommands run), each with the options of its subcommand. The building importers
// turn a file or folder into a new, unsaved Document; the ILC walk importer adds survey walks to
// the open building. The table of importers drives the menu and the import dialog.

#include "core/document.hpp"
#include "core/element_value.hpp"

#include <libfloor/diagnostics.hpp>
#include <libfloor/import/dxf_import.hpp>
#include <libfloor/import/geojson_import.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/import/indoorgml_import.hpp>
#include <libfloor/import/osm_import.hpp>

#include <QString>

#include <memory>
#include <span>
#include <vector>

namespace libfloor::editor {

enum class ImportFormat {
    IlcLayout,   // importIlcLayout: a site folder holding one folder per floor (mapcompiler import ilc)
    GeoJson,     // importGeoJson: one GeoJSON or IMDF file (mapcompiler import geojson)
    ImdfFolder,  // importGeoJson: an IMDF folder of level.geojson, unit.geojson, ... (import geojson)
    Osm,         // importOsm: .osm or .osm.pbf (mapcompiler import osm)
    IndoorGml,   // importIndoorGml: an IndoorGML 1.0 document (mapcompiler import indoorgml)
    Dxf,         // importDxf: an ASCII DXF plan through a layers mapping (mapcompiler import dxf)
    IlcWalks,    // importIlcWalks: walk files added to the open building (mapcompiler import ilc-walks)
};

struct ImporterInfo {
    ImportFormat format;
    const char* name;        // in the menu: File > Import <name>…
    const char* objectName;  // of the menu action, for tests and scripts: "import-osm"
    bool pathIsFolder;       // ILC walks: a folder of *.txt walk files, or one walk file
    bool addsToOpenBuilding; // false: the import makes a new building
    const char* fileFilter;  // for a file: the open dialog's filter
    const char* command;     // the mapcompiler subcommand with the same options
};

// Every importer, in menu order.
std::span<const ImporterInfo> importers();
const ImporterInfo& importerInfo(ImportFormat format);

// What to import and how; only the options of `format` are read.
struct ImportRequest {
    ImportFormat format = ImportFormat::GeoJson;
    QString path;
    IlcLayoutOptions ilc;           // outputDirectory is set to the site folder
    GeoJsonImportOptions geoJson;   // GeoJson and ImdfFolder
    OsmImportOptions osm;
    IndoorGmlImportOptions indoorGml;
    DxfImportOptions dxf;           // layersFile: the layers mapping
    IlcWalkOptions walks;
};

struct BuildingImport {
    std::unique_ptr<Document> document;   // null when the import failed
    std::vector<Diagnostic> diagnostics;  // the importer's warnings and notes, or its errors
    QString error;                        // when the path is missing or holds nothing to import
};

// A building importer (not IlcWalks) on request.path.
BuildingImport importBuilding(const ImportRequest& request);

struct WalkImport {
    std::vector<PlacedElement> walks;     // the walks to add, in file order; empty when the import failed
    std::vector<Diagnostic> diagnostics;  // the importer's warnings and notes, or its errors
    QString error;                        // when the path is missing or holds no walk files
    bool failed() const;                  // an error, or an error among the diagnostics: nothing is added
};

// ILC walks (request.format IlcWalks) for `building`: request.path is a walk file or a folder of
// *.txt walk files (taken in name order, as mapcompiler import ilc-walks does). As with the
// subcommand, one error in any file fails the whole import; walks left out with a warning (no
// waypoints, no Wi-Fi) do not.
WalkImport importWalks(const Building& building, const ImportRequest& request);

}  // namespace libfloor::editor
