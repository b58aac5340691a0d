// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/import/ilc_import.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const std::string kSite = FLOOR_SOURCE_DIR "/tests/data/ilc/site";

// Expected numbers computed by hand (spherical Web Mercator, R = 6378137 m) for the fixture:
// F1's origin is (120.0, 30.0), the mean latitude of its 12 outline vertices 30.000366666...
constexpr double kTolerance = 1e-6;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "import" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

const Diagnostic* findCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code) return &d;
    }
    return nullptr;
}

TEST(IlcLayoutImport, ConvertsTheFixtureSite) {
    const ImportResult r = importIlcLayout({kSite + "/F1", kSite + "/B1"});
    ASSERT_TRUE(r.building) << (r.diagnostics.empty() ? "" : r.diagnostics.front().message);
    EXPECT_FALSE(hasErrors(r.diagnostics));
    const Building& b = *r.building;
    EXPECT_EQ(b.name, "site");
    EXPECT_EQ(b.id, "site");
    EXPECT_DOUBLE_EQ(b.northAngleDeg, 90.0);
    ASSERT_TRUE(b.georeference.origin);
    EXPECT_DOUBLE_EQ(b.georeference.origin->longitude, 120.0);
    EXPECT_DOUBLE_EQ(b.georeference.origin->latitude, 30.0);
    EXPECT_EQ(b.georeference.origin->local, Vec3{});

    ASSERT_EQ(b.floors.size(), 2u);  // sorted by elevation
    EXPECT_EQ(b.floors[0].id, "B1");
    EXPECT_EQ(b.floors[0].name, "B1");
    EXPECT_DOUBLE_EQ(b.floors[0].elevation, -5.0);
    EXPECT_EQ(b.floors[1].id, "F1");
    EXPECT_DOUBLE_EQ(b.floors[1].elevation, 0.0);
    EXPECT_DOUBLE_EQ(b.floors[1].height, 5.0);

    const Floor& f1 = b.floors[1];
    ASSERT_EQ(f1.polygons.size(), 3u);
    EXPECT_EQ(f1.polygons[0].id, "F1-outline-1");
    EXPECT_EQ(f1.polygons[0].role, PolygonRole::Add);
    EXPECT_EQ(f1.polygons[1].id, "F1-outline-1-hole-1");
    EXPECT_EQ(f1.polygons[1].role, PolygonRole::Remove);
    EXPECT_EQ(f1.polygons[2].id, "F1-outline-2");
    EXPECT_EQ(f1.polygons[2].role, PolygonRole::Add);
    ASSERT_EQ(f1.polygons[0].points.size(), 4u);  // the closing repeat is dropped
    EXPECT_NEAR(f1.polygons[0].points[0].x, 0.0, kTolerance);
    EXPECT_NEAR(f1.polygons[0].points[0].y, 0.0, kTolerance);
    EXPECT_NEAR(f1.polygons[0].points[2].x, 96.405150765257957, kTolerance);
    EXPECT_NEAR(f1.polygons[0].points[2].y, 89.055622549919775, kTolerance);
    EXPECT_NEAR(f1.polygons[1].points[0].x, 38.562060305457948, kTolerance);
    EXPECT_NEAR(f1.polygons[1].points[0].y, 33.39577432666389, kTolerance);
    EXPECT_NEAR(f1.polygons[2].points[2].x, 134.9672110707159, kTolerance);
    EXPECT_NEAR(f1.polygons[2].points[2].y, 44.527721534817644, kTolerance);

    ASSERT_EQ(f1.rooms.size(), 2u);
    EXPECT_EQ(f1.rooms[0].id, "F1-unit-1");
    EXPECT_EQ(f1.rooms[0].name, "咖啡店");
    EXPECT_EQ(f1.rooms[0].category, "cat-food,cat-drink");
    EXPECT_FALSE(f1.rooms[0].walkable);
    ASSERT_EQ(f1.rooms[0].points.size(), 4u);  // the repeated point is dropped
    EXPECT_NEAR(f1.rooms[0].points[2].x, 28.921545229900005, kTolerance);
    EXPECT_NEAR(f1.rooms[0].points[2].y, 33.39577432666389, kTolerance);
    EXPECT_EQ(f1.rooms[1].id, "F1-unit-2");
    EXPECT_EQ(f1.rooms[1].name, "Shoe Shop");  // empty name: the display name

    ASSERT_EQ(f1.walls.size(), 8u);  // 4 per unit, the closing edge included
    EXPECT_EQ(f1.walls[0].id, "F1-unit-1-wall-1");
    EXPECT_EQ(f1.walls[3].id, "F1-unit-1-wall-4");
    EXPECT_EQ(f1.walls[3].end, f1.rooms[0].points[0]);  // the ring is closed
    EXPECT_EQ(f1.walls[4].id, "F1-unit-2-wall-1");
    for (const Wall& wall : f1.walls) {
        EXPECT_EQ(wall.material, WallMaterial::Glass);
        EXPECT_DOUBLE_EQ(wall.thickness, 0.1);
        EXPECT_EQ(wall.kind, WallKind::Wall);
        EXPECT_GT(distance(wall.start, wall.end), 1.0);
    }

    ASSERT_TRUE(f1.background);
    EXPECT_EQ(f1.background->position, Vec2{});
    EXPECT_DOUBLE_EQ(f1.background->width, 134.8);
    EXPECT_DOUBLE_EQ(f1.background->height, 88.9);
    EXPECT_EQ(f1.background->path, fs::path(kSite + "/F1/floor_image.png").lexically_normal().generic_string());

    // B1 has its own ILC origin (120.0002, 30.0001): it is moved into F1's frame.
    const Floor& b1 = b.floors[0];
    ASSERT_TRUE(b1.background);
    EXPECT_NEAR(b1.background->position.x, 19.281030154342066, kTolerance);
    EXPECT_NEAR(b1.background->position.y, 11.131913559456706, kTolerance);
    EXPECT_NEAR(b1.polygons[0].points[0].x, 19.281030154342066, kTolerance);
    ASSERT_EQ(b1.rooms.size(), 1u);
    EXPECT_NEAR(b1.rooms[0].points[2].x, 57.843038647064603, kTolerance);
    EXPECT_NEAR(b1.rooms[0].points[2].y, 44.527676664956473, kTolerance);
}

TEST(IlcLayoutImport, IsDeterministicAndIndependentOfTheFolderOrder) {
    const ImportResult a = importIlcLayout({kSite + "/F1", kSite + "/B1"});
    const ImportResult b = importIlcLayout({kSite + "/B1", kSite + "/F1"});
    ASSERT_TRUE(a.building && b.building);
    EXPECT_EQ(*a.building, *b.building);
    EXPECT_EQ(a.diagnostics, b.diagnostics);
}

TEST(IlcLayoutImport, OptionsSetNameWallsWalkabilityAndRelativeBackgrounds) {
    IlcLayoutOptions options;
    options.buildingName = "Fixture Mall";
    options.unitWallMaterial = WallMaterial::Drywall;
    options.unitWallThickness = 0.15;
    options.unitsWalkable = true;
    options.floorHeight = 4.0;
    options.outputDirectory = FLOOR_SOURCE_DIR "/tests/data/ilc";
    const ImportResult r = importIlcLayout({kSite + "/B1", kSite + "/F1"}, options);
    ASSERT_TRUE(r.building);
    EXPECT_EQ(r.building->name, "Fixture Mall");
    EXPECT_EQ(r.building->id, "fixture-mall");
    EXPECT_DOUBLE_EQ(r.building->floors[0].elevation, -4.0);
    EXPECT_TRUE(r.building->floors[1].rooms[0].walkable);
    EXPECT_EQ(r.building->floors[1].walls[0].material, WallMaterial::Drywall);
    EXPECT_DOUBLE_EQ(r.building->floors[1].walls[0].thickness, 0.15);
    EXPECT_EQ(r.building->floors[1].background->path, "site/F1/floor_image.png");
}

TEST(IlcLayoutImport, ElevationsComeFromTheFolderNames) {
    const fs::path dir = scratch("names");
    const std::string geojson = kSite + "/F1/geojson_map.json";
    for (const char* name : {"F3", "B2", "F1", "Mezzanine", "F10"}) {
        fs::create_directories(dir / name);
        fs::copy_file(geojson, dir / name / "geojson_map.json");
        if (std::string(name) == "Mezzanine") {  // an outline that names no floor either
            nlohmann::json map = nlohmann::json::parse(std::ifstream(geojson));
            map["features"][0]["properties"].erase("floor_num");
            map["features"][0]["properties"].erase("name");
            write(dir / name / "geojson_map.json", map.dump());
        }
        fs::copy_file(kSite + "/F1/floor_info.json", dir / name / "floor_info.json");
        fs::copy_file(kSite + "/F1/floor_image.png", dir / name / "floor_image.png");
    }
    const ImportResult r = importIlcLayout(
        {(dir / "F3").string(), (dir / "B2").string(), (dir / "F1").string(), (dir / "Mezzanine").string(), (dir / "F10").string()});
    ASSERT_TRUE(r.building);
    const auto& floors = r.building->floors;
    ASSERT_EQ(floors.size(), 5u);
    EXPECT_EQ(floors[0].id, "B2");
    EXPECT_DOUBLE_EQ(floors[0].elevation, -10.0);
    EXPECT_EQ(floors[1].id, "F1");
    EXPECT_DOUBLE_EQ(floors[1].elevation, 0.0);
    EXPECT_EQ(floors[2].id, "F3");
    EXPECT_DOUBLE_EQ(floors[2].elevation, 10.0);
    EXPECT_EQ(floors[3].id, "F10");
    EXPECT_DOUBLE_EQ(floors[3].elevation, 45.0);
    EXPECT_EQ(floors[4].id, "Mezzanine");  // above the named floors
    EXPECT_DOUBLE_EQ(floors[4].elevation, 50.0);
    const Diagnostic* odd = findCode(r.diagnostics, "ilc-floor-name");
    ASSERT_NE(odd, nullptr);
    EXPECT_EQ(odd->severity, Severity::Warning);
    EXPECT_EQ(odd->elementId, "Mezzanine");
    EXPECT_EQ(r.building->name, "names");
}

TEST(IlcLayoutImport, MissingFolderAndBrokenJsonAreErrorsNamingTheFile) {
    const fs::path dir = scratch("broken");
    write(dir / "F1" / "geojson_map.json", "{\n  \"type\": \"FeatureCollection\",\n  \"features\": [ {] \n}\n");
    const ImportResult r = importIlcLayout({(dir / "F1").string(), (dir / "F2").string()});
    EXPECT_FALSE(r.building);
    const Diagnostic* syntax = findCode(r.diagnostics, "json-syntax");
    ASSERT_NE(syntax, nullptr);
    EXPECT_EQ(syntax->severity, Severity::Error);
    EXPECT_EQ(syntax->line, 3);
    EXPECT_GT(syntax->column, 0);
    EXPECT_NE(syntax->message.find("F1/geojson_map.json"), std::string::npos);
    const Diagnostic* missing = findCode(r.diagnostics, "io");
    ASSERT_NE(missing, nullptr);
    EXPECT_EQ(missing->elementId, "F2");
    EXPECT_NE(missing->message.find("F2"), std::string::npos);

    EXPECT_TRUE(hasErrors(importIlcLayout({}).diagnostics));
    const fs::path empty = scratch("empty-geojson");
    write(empty / "F1" / "geojson_map.json", "");
    EXPECT_NE(findCode(importIlcLayout({(empty / "F1").string()}).diagnostics, "json-syntax"), nullptr);
}

// Found by fuzz_ilc_layout (tests/data/regressions/fuzz/ilc_layout/): a number literal beyond
// double (1e400) in geojson_map.json or floor_info.json escaped the reader as an exception
// (nlohmann's out_of_range 406) and ended the program. It is a json-syntax diagnostic naming
// the file, line and column now: an error in the map, a warning in floor_info.json.
TEST(IlcLayoutImport, ANumberBeyondDoubleIsADiagnosticNamingTheFile) {
    const fs::path dir = scratch("number-beyond-double");
    write(dir / "F1" / "geojson_map.json",
          "{\"type\": \"FeatureCollection\", \"features\": [\n"
          "{\"type\": \"Feature\", \"properties\": {\"type\": \"floor\"},\n"
          " \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[[120.0, 30.0], [120.0001, 1e400], [120.0, 30.0]]]}}]}\n");
    const ImportResult map = importIlcLayout({(dir / "F1").string()});
    EXPECT_FALSE(map.building);
    const Diagnostic* syntax = findCode(map.diagnostics, "json-syntax");
    ASSERT_NE(syntax, nullptr);
    EXPECT_EQ(syntax->severity, Severity::Error);
    EXPECT_NE(syntax->message.find("F1/geojson_map.json"), std::string::npos);
    EXPECT_NE(syntax->message.find("1e400"), std::string::npos);
    EXPECT_EQ(syntax->line, 3);
    EXPECT_EQ(syntax->column, 77);

    const fs::path site = scratch("floor-info-number-beyond-double");
    fs::create_directories(site / "F1");
    fs::copy_file(kSite + "/F1/geojson_map.json", site / "F1" / "geojson_map.json");
    write(site / "F1" / "floor_info.json", "{\"map_info\": {\"height\": 10, \"width\": 1e999}}\n");
    const ImportResult info = importIlcLayout({(site / "F1").string()});
    ASSERT_TRUE(info.building);
    const Diagnostic* warning = findCode(info.diagnostics, "json-syntax");
    ASSERT_NE(warning, nullptr);
    EXPECT_EQ(warning->severity, Severity::Warning);
    EXPECT_NE(warning->message.find("floor_info.json"), std::string::npos);
    EXPECT_EQ(warning->line, 1);
    EXPECT_EQ(warning->column, 38);

    // The fuzzer's own reproducers: no exception, an error or warning naming the file.
    const std::string kRegressions = FLOOR_SOURCE_DIR "/tests/data/regressions/fuzz/ilc_layout/";
    for (const std::string name : {"map-number-beyond-double.ilc", "floor-info-number-beyond-double.ilc"}) {
        std::ifstream in(kRegressions + name, std::ios::binary);
        const std::string input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_FALSE(input.empty()) << name;
        const std::size_t separator = input.find('\x1e');
        const fs::path folder = scratch("regression-" + name) / "F1";
        write(folder / "geojson_map.json", input.substr(0, separator));
        if (separator != std::string::npos) write(folder / "floor_info.json", input.substr(separator + 1));
        const ImportResult r = importIlcLayout({folder.string()});
        EXPECT_NE(findCode(r.diagnostics, "json-syntax"), nullptr) << name;
    }
}

TEST(IlcLayoutImport, BadShapesNameTheFeatureAndItsPointer) {
    const fs::path dir = scratch("shapes");
    write(dir / "F1" / "geojson_map.json", R"({"type":"FeatureCollection","features":[
        {"type":"Feature","properties":{"type":"floor"},"geometry":{"type":"MultiPolygon","coordinates":[[[[120,30],[120.001,30],[120.001,30.001],[120,30]]]]}},
        {"type":"Feature","properties":{"name":"bad"},"geometry":{"type":"Polygon","coordinates":[[[120,30],["x",30],[120.001,30.001]]]}}]})");
    const ImportResult r = importIlcLayout({(dir / "F1").string()});
    EXPECT_FALSE(r.building);
    const Diagnostic* shape = findCode(r.diagnostics, "geojson-shape");
    ASSERT_NE(shape, nullptr);
    EXPECT_EQ(shape->elementId, "F1-unit-1");
    EXPECT_EQ(shape->pointer, "/features/1/geometry/coordinates/0/1");

    const fs::path noOutline = scratch("no-outline");
    write(noOutline / "F1" / "geojson_map.json", R"({"type":"FeatureCollection","features":[]})");
    const ImportResult none = importIlcLayout({(noOutline / "F1").string()});
    EXPECT_FALSE(none.building);
    ASSERT_NE(findCode(none.diagnostics, "ilc-no-outline"), nullptr);
    EXPECT_EQ(findCode(none.diagnostics, "ilc-no-outline")->elementId, "F1");
}

TEST(IlcLayoutImport, MissingFloorInfoAndImageAreWarnings) {
    const fs::path dir = scratch("no-info");
    fs::create_directories(dir / "F1");
    fs::copy_file(kSite + "/F1/geojson_map.json", dir / "F1" / "geojson_map.json");
    const ImportResult r = importIlcLayout({(dir / "F1").string()});
    ASSERT_TRUE(r.building);
    EXPECT_NE(findCode(r.diagnostics, "ilc-missing-image"), nullptr);
    EXPECT_NE(findCode(r.diagnostics, "io"), nullptr);
    EXPECT_FALSE(hasErrors(r.diagnostics));
    const FloorBackground& background = *r.building->floors[0].background;
    EXPECT_NEAR(background.width, 134.9672110707159, kTolerance);  // the outline's extent
    EXPECT_NEAR(background.height, 89.055622549919775, kTolerance);
}

}  // namespace
}  // namespace libfloor
