// SPDX-License-Identifier: GPL-3.0-or-later
// The import without its dialog (importBuilding): the table of importers, and the errors of a
// path that is not there or is of the wrong kind. The imports themselves are checked through the
// window in test_editor_import.

#include "core/building_import.hpp"

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::editor;

TEST(BuildingImport, AMissingPathIsAnErrorNamingIt) {
    for (const ImporterInfo& importer : importers()) {
        ImportRequest request;
        request.format = importer.format;
        request.path = QStringLiteral("/nonexistent/plan");
        const BuildingImport result = importBuilding(request);
        EXPECT_FALSE(result.document) << importer.name;
        EXPECT_EQ(result.error, QStringLiteral("Cannot read /nonexistent/plan: no such %1").arg(importer.pathIsFolder ? "folder" : "file"))
            << importer.name;
    }
}

TEST(BuildingImport, AFileWhereAFolderIsExpectedIsRefused) {
    ImportRequest request;
    request.format = ImportFormat::ImdfFolder;
    request.path = QStringLiteral(FLOOR_SOURCE_DIR "/tests/data/geojson/imdf-venue/level.geojson");
    const BuildingImport result = importBuilding(request);
    EXPECT_FALSE(result.document);
    EXPECT_TRUE(result.error.endsWith(QStringLiteral("level.geojson: not a folder"))) << result.error.toStdString();
}

TEST(BuildingImport, TheImporterTableNamesEachFormatOnce) {
    std::vector<ImportFormat> formats;
    for (const ImporterInfo& importer : importers()) {
        EXPECT_EQ(&importerInfo(importer.format), &importer);
        formats.push_back(importer.format);
    }
    EXPECT_EQ(formats, (std::vector<ImportFormat>{ImportFormat::IlcLayout, ImportFormat::GeoJson, ImportFormat::ImdfFolder,
                                                  ImportFormat::Osm, ImportFormat::IndoorGml}));
}
