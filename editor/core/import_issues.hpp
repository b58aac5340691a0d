// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// An importer's warnings and notes as the Issues panel lists them: each with the element of the
// imported building it concerns, so that clicking it shows that element, and with the source
// feature it came from (the imported path, the feature's id and its JSON pointer or line).
//
// The importers name the source feature in Diagnostic::elementId (a GeoJSON "id", an OSM
// "way/101", a gml:id; an ILC floor folder) and the element they built from it, when they
// built one, in the message, quoted ("door 'F0-door-1' cuts no wall"). The element is therefore:
// elementId when it is an element of the building; else the first quoted id of the message that
// is one; else elementId, or a quoted id, when it is a floor; else none: the feature was left out.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <QString>

#include <string>
#include <vector>

namespace libfloor::editor {

struct ImportIssue {
    Diagnostic diagnostic;
    std::string elementId;  // an element or floor of the building; empty when nothing was built from the feature
    QString source;         // "office.osm · node/1000 · /node/1000", "two-storey.gml · R103 · line 1072"
};

std::vector<ImportIssue> importIssues(const std::vector<Diagnostic>& diagnostics, const Building& building,
                                      const QString& importedPath);

}  // namespace libfloor::editor
