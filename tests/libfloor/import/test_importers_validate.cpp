// SPDX-License-Identifier: GPL-3.0-or-later
// No importer emits a building that fails validation: every importer fixture of the repository
// (and the real ILC site 1 when it is beside the checkout) goes through validateBuilding. The
// OSM .pbf path is checked against the XML one in test_osm_import.
#include <libfloor/import/dxf_import.hpp>
#include <libfloor/import/geojson_import.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/import/indoorgml_import.hpp>
#include <libfloor/import/osm_import.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const std::string kData = FLOOR_SOURCE_DIR "/tests/data";

std::string errorsOf(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) {
        if (d.severity == Severity::Error) text += d.code + " " + d.elementId + " " + d.pointer + ": " + d.message + "\n";
    }
    return text;
}

void expectValid(const ImportResult& imported, const std::string& what) {
    ASSERT_TRUE(imported.building) << what << ":\n" << errorsOf(imported.diagnostics);
    EXPECT_FALSE(hasErrors(imported.diagnostics)) << what;
    const std::vector<Diagnostic> validation = validateBuilding(*imported.building);
    EXPECT_FALSE(hasErrors(validation)) << what << ":\n" << errorsOf(validation);
}

std::vector<std::string> floorFolders(const fs::path& site) {
    std::vector<std::string> folders;
    for (const auto& entry : fs::directory_iterator(site)) {
        if (entry.is_directory()) folders.push_back(entry.path().string());
    }
    std::sort(folders.begin(), folders.end());
    return folders;
}

TEST(ImportersValidate, EveryIlcFixture) {
    for (const char* site : {"site", "mall-floor-property", "mall-category", "mall-unlabelled"}) {
        const fs::path path = fs::path(kData) / "ilc" / site;
        expectValid(importIlcLayout(floorFolders(path)), path.string());
        IlcLayoutOptions unsnapped;
        unsnapped.snapTolerance = 0.0;
        expectValid(importIlcLayout(floorFolders(path), unsnapped), path.string() + " without snapping");
    }
}

TEST(ImportersValidate, IlcLayoutWithWalks) {
    const std::string site = kData + "/ilc/site";
    ImportResult layout = importIlcLayout({site + "/F1", site + "/B1"});
    ASSERT_TRUE(layout.building);
    std::vector<std::string> walks;
    for (const char* floor : {"F1", "B1"}) {
        for (const auto& entry : fs::directory_iterator(site + "/" + floor + "/path_data_files")) walks.push_back(entry.path().string());
    }
    std::sort(walks.begin(), walks.end());
    const ImportResult withWalks = importIlcWalks(*layout.building, walks);
    ASSERT_TRUE(withWalks.building);
    const std::vector<Diagnostic> validation = validateBuilding(*withWalks.building);
    EXPECT_FALSE(hasErrors(validation)) << errorsOf(validation);
}

TEST(ImportersValidate, RealIlcSite1) {
    const fs::path site1 = FLOOR_SHARED_DIR "/data/msilc-site1";
    if (!fs::exists(site1 / "F1" / "geojson_map.json")) GTEST_SKIP() << "real data not present: " << site1;
    expectValid(importIlcLayout(floorFolders(site1)), site1.string());
}

TEST(ImportersValidate, EveryGeoJsonFixture) {
    expectValid(importGeoJson(kData + "/geojson/generic-two-floors.geojson"), "generic-two-floors.geojson");
    expectValid(importGeoJson(kData + "/geojson/imdf-venue"), "imdf-venue");
    GeoJsonImportOptions mapped;
    mapped.mappingFile = kData + "/geojson/utm32n-mapping.json";
    expectValid(importGeoJson(kData + "/geojson/utm32n-office.geojson", mapped), "utm32n-office.geojson with its mapping");
    GeoJsonImportOptions unsnapped = mapped;
    unsnapped.snapTolerance = 0.0;
    expectValid(importGeoJson(kData + "/geojson/utm32n-office.geojson", unsnapped), "utm32n-office.geojson without snapping");
    GeoJsonImportOptions plain;  // without the mapping: every polygon a room, as before
    expectValid(importGeoJson(kData + "/geojson/utm32n-office.geojson", plain), "utm32n-office.geojson without mapping");
}

TEST(ImportersValidate, EveryOsmFixture) {
    expectValid(importOsm(kData + "/osm/two-level-office.osm"), "two-level-office.osm");
    OsmImportOptions unsnapped;
    unsnapped.snapTolerance = 0.0;
    expectValid(importOsm(kData + "/osm/two-level-office.osm", unsnapped), "two-level-office.osm without snapping");
}

TEST(ImportersValidate, EveryDxfFixture) {
    for (const char* plan : {"office-r2000", "plan-r12"}) {
        DxfImportOptions options;
        options.layersFile = kData + "/dxf/" + plan + "-layers.json";
        expectValid(importDxf(kData + "/dxf/" + plan + ".dxf", options), plan);
        options.snapTolerance = 0.0;
        expectValid(importDxf(kData + "/dxf/" + plan + ".dxf", options), std::string(plan) + " without snapping");
    }
}

TEST(ImportersValidate, EveryIndoorGmlFixture) {
    expectValid(importIndoorGml(kData + "/indoorgml/two-storey.gml"), "two-storey.gml");
}

}  // namespace
}  // namespace libfloor
