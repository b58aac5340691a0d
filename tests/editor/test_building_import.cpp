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
        if (importer.addsToOpenBuilding) continue;  // the walks: below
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
                                                  ImportFormat::Osm, ImportFormat::IndoorGml, ImportFormat::Dxf,
                                                  ImportFormat::IlcWalks}));
    for (const ImporterInfo& importer : importers()) EXPECT_EQ(importer.addsToOpenBuilding, importer.format == ImportFormat::IlcWalks);
}

// The walk importer adds to a building: read the site's layout directly for it.
Building ilcSite() {
    const std::string site = FLOOR_SOURCE_DIR "/tests/data/ilc/site";
    ImportResult imported = importIlcLayout({site + "/F1", site + "/B1"});
    return imported.building ? std::move(*imported.building) : Building{};
}

TEST(WalkImport, AMissingPathOrAFolderWithoutWalksIsAnError) {
    const Building building = ilcSite();
    ASSERT_EQ(building.floors.size(), 2u);
    ImportRequest request;
    request.format = ImportFormat::IlcWalks;
    request.path = QStringLiteral("/nonexistent/walks");
    WalkImport result = importWalks(building, request);
    EXPECT_TRUE(result.failed());
    EXPECT_EQ(result.error, QStringLiteral("Cannot read /nonexistent/walks: no such file or folder"));
    request.path = QStringLiteral(FLOOR_SOURCE_DIR "/tests/data/ilc/site/F1");  // floor_info.json, geojson_map.json: no *.txt
    result = importWalks(building, request);
    EXPECT_TRUE(result.failed());
    EXPECT_EQ(result.error, request.path + QStringLiteral(" holds no *.txt walk files"));
    EXPECT_TRUE(result.walks.empty());
}

TEST(WalkImport, AnErrorInOneFileAddsNoWalkAtAll) {
    // walk_damaged.txt imports with a warning, walk_empty.txt is an error: as with the
    // subcommand, nothing is added.
    ImportRequest request;
    request.format = ImportFormat::IlcWalks;
    request.path = QStringLiteral(FLOOR_SOURCE_DIR "/tests/data/ilc/site/F1/path_data_files");
    const WalkImport result = importWalks(ilcSite(), request);
    EXPECT_TRUE(result.failed());
    EXPECT_TRUE(result.error.isEmpty());
    EXPECT_TRUE(result.walks.empty());
    ASSERT_EQ(result.diagnostics.size(), 3u);  // damaged: skipped lines, split lines; empty: the error
    EXPECT_EQ(result.diagnostics[2].code, "io");
    EXPECT_EQ(result.diagnostics[2].elementId, "walk-walk_empty");
}

TEST(WalkImport, TheWalksAreThoseTheImporterAppends) {
    const Building building = ilcSite();
    ImportRequest request;
    request.format = ImportFormat::IlcWalks;
    request.path = QStringLiteral(FLOOR_SOURCE_DIR "/tests/data/ilc/site/B1/path_data_files");
    request.walks.phoneHeight = 1.5;
    const WalkImport result = importWalks(building, request);
    ASSERT_FALSE(result.failed()) << (result.diagnostics.empty() ? std::string() : result.diagnostics.front().message);
    const ImportResult direct = importIlcWalks(building, {request.path.toStdString() + "/walk_b1.txt"}, request.walks);
    ASSERT_TRUE(direct.building);
    ASSERT_EQ(result.walks.size(), 1u);
    EXPECT_EQ(std::get<ReferenceWalk>(result.walks[0].value), direct.building->walks.back());
    EXPECT_EQ(std::get<ReferenceWalk>(result.walks[0].value).phoneHeight, 1.5);
    EXPECT_EQ(result.walks[0].parentId, "");
    EXPECT_EQ(result.walks[0].index, building.walks.size());
    EXPECT_EQ(result.diagnostics, direct.diagnostics);
}
