// SPDX-License-Identifier: GPL-3.0-or-later
// File > Import ILC layout without its dialog: importIlcSite. The real site is opened, built and
// saved through the window in test_editor_widgets; here the import itself and its errors.

#include "core/ilc_site_import.hpp"

#include <libfloor/import/ilc_import.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/validate.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::editor;

TEST(IlcSiteImport, AFolderWithoutFloorFoldersIsAnErrorNamingIt) {
    QTemporaryDir root;
    ASSERT_TRUE(root.isValid());
    ASSERT_TRUE(QDir(root.path()).mkdir(QStringLiteral("F1")));  // a folder, but no geojson_map.json in it
    const IlcSiteImport result = importIlcSite(root.path());
    EXPECT_FALSE(result.document);
    EXPECT_TRUE(result.floorFolders.empty());
    EXPECT_TRUE(result.error.contains(root.path()));
}

TEST(IlcSiteImport, AnUnreadableFloorMapGivesTheImportersErrors) {
    QTemporaryDir root;
    ASSERT_TRUE(root.isValid());
    ASSERT_TRUE(QDir(root.path()).mkdir(QStringLiteral("F1")));
    QFile map(root.filePath(QStringLiteral("F1/geojson_map.json")));
    ASSERT_TRUE(map.open(QIODevice::WriteOnly));
    map.write("{ not json");
    map.close();
    const IlcSiteImport result = importIlcSite(root.path());
    EXPECT_FALSE(result.document);
    ASSERT_EQ(result.floorFolders.size(), 1u);
    EXPECT_TRUE(result.error.isEmpty());
    EXPECT_TRUE(hasErrors(result.diagnostics));
}

TEST(IlcSiteImport, TheRealSiteGivesTheLibraryImportersBuilding) {
    const QString root = QDir::cleanPath(QString::fromLatin1(FLOOR_SOURCE_DIR) + "/../shared/data/msilc-site1");
    if (!QFileInfo::exists(root)) GTEST_SKIP() << root.toStdString() << " is absent: the real ILC site is not on this machine";
    const IlcSiteImport result = importIlcSite(root);
    ASSERT_TRUE(result.document) << result.error.toStdString();
    EXPECT_TRUE(result.document->isDirty());
    const Building& building = result.document->building();
    ASSERT_EQ(building.floors.size(), 5u);  // B1, F1 ... F4
    IlcLayoutOptions options;
    options.outputDirectory = root.toStdString();
    const ImportResult direct = importIlcLayout(result.floorFolders, options);
    ASSERT_TRUE(direct.building);
    EXPECT_EQ(serializeFloorplan(building), serializeFloorplan(*direct.building));
    for (const Floor& floor : building.floors) {
        EXPECT_GE(floor.rooms.size(), 50u) << floor.id;
        EXPECT_GE(floor.walls.size(), floor.rooms.size()) << floor.id;
    }
    EXPECT_FALSE(hasErrors(validateBuilding(building)));
}
