// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// File > Import ILC layout without the dialogs: an Indoor Location Competition site folder
// (one folder per floor, each with a geojson_map.json) becomes a new, unsaved Document.

#include "core/document.hpp"

#include <libfloor/diagnostics.hpp>
#include <libfloor/import/ilc_import.hpp>

#include <QString>

#include <memory>
#include <string>
#include <vector>

namespace libfloor::editor {

struct IlcSiteImport {
    std::unique_ptr<Document> document;    // null when the import failed
    std::vector<std::string> floorFolders; // the floor folders found, by name
    std::vector<Diagnostic> diagnostics;   // of importIlcLayout: warnings, or the errors when it failed
    QString error;                         // when the folder holds no floor folders at all
};

// Background images are referenced relative to `root`, where the editor offers to save
// (options.outputDirectory is replaced by it).
IlcSiteImport importIlcSite(const QString& root, IlcLayoutOptions options = {});

}  // namespace libfloor::editor
