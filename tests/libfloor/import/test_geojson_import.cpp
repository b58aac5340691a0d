// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/import/geojson_import.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/model/georeference.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

namespace libfloor {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kData = FLOOR_SOURCE_DIR "/tests/data/geojson";
const std::string kVenue = kData + "/imdf-venue";

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "geojson-import" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

// A generic FeatureCollection with these features.
std::string writeCollection(const std::string& name, const json& features) {
    return write(scratch(name) / (name + ".geojson"), json{{"type", "FeatureCollection"}, {"features", features}}.dump(1));
}

json feature(const json& geometry, const json& properties, const std::string& id = {}) {
    json f{{"type", "Feature"}, {"geometry", geometry}, {"properties", properties}};
    if (!id.empty()) f["id"] = id;
    return f;
}

json polygon(const std::vector<std::pair<double, double>>& points) {
    json ring = json::array();
    for (const auto& [x, y] : points) ring.push_back({x, y});
    ring.push_back(ring.front());
    return {{"type", "Polygon"}, {"coordinates", json::array({ring})}};
}

const Diagnostic* findCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code) return &d;
    }
    return nullptr;
}

std::string describeAll(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += formatDiagnostic(d, "import") + "\n";
    return text;
}

void expectNoValidationErrors(const Building& building) {
    const std::vector<Diagnostic> issues = validateBuilding(building);
    EXPECT_FALSE(hasErrors(issues)) << describeAll(issues);
}

const Wall* wallWithDoor(const Floor& floor, const std::string& doorId) {
    for (const Wall& wall : floor.walls) {
        for (const Door& door : wall.doors) {
            if (door.id == doorId) return &wall;
        }
    }
    return nullptr;
}

// WGS-84 radii at a latitude: metres per radian north and east, to write test squares.
struct Radii {
    double north;
    double east;
};
Radii radiiAt(double latitudeDeg) {
    constexpr double a = 6378137.0;
    constexpr double e2 = 6.69437999014e-3;
    const double phi = latitudeDeg * std::numbers::pi / 180.0;
    const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
    return {a * (1.0 - e2) / (w * std::sqrt(w)), a / std::sqrt(w) * std::cos(phi)};
}

constexpr double kDegree = 180.0 / std::numbers::pi;

TEST(GeoJsonImport, MapsTheImdfVenue) {
    const ImportResult r = importGeoJson(kVenue);
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Building& b = *r.building;
    EXPECT_EQ(b.name, "Test Venue");
    EXPECT_EQ(b.id, "test-venue");
    EXPECT_DOUBLE_EQ(b.northAngleDeg, 90.0);

    ASSERT_EQ(b.floors.size(), 2u);  // sorted by ordinal, not file order
    const Floor& g = b.floors[0];
    const Floor& first = b.floors[1];
    EXPECT_EQ(g.id, "G");
    EXPECT_EQ(g.name, "Ground floor");
    EXPECT_DOUBLE_EQ(g.elevation, 0.0);
    EXPECT_EQ(first.id, "1");
    EXPECT_EQ(first.name, "First floor");
    EXPECT_DOUBLE_EQ(first.elevation, 4.0);
    EXPECT_DOUBLE_EQ(first.height, 4.0);

    // The level outline, with its hole (an atrium) on the first floor.
    ASSERT_EQ(g.polygons.size(), 1u);
    EXPECT_EQ(g.polygons[0].id, "G-outline-1");
    ASSERT_EQ(first.polygons.size(), 2u);
    EXPECT_EQ(first.polygons[1].id, "1-outline-1-hole-1");
    EXPECT_EQ(first.polygons[1].role, PolygonRole::Remove);
    EXPECT_NEAR(first.polygons[1].points[0].x, 15.0, 1e-3);
    EXPECT_NEAR(first.polygons[1].points[0].y, 4.0, 1e-3);

    // Units: rooms in file order; the elevator units became a shaft instead.
    ASSERT_EQ(g.rooms.size(), 3u);
    EXPECT_EQ(g.rooms[0].id, "G-unit-1");
    EXPECT_EQ(g.rooms[0].name, "Office 1");
    EXPECT_EQ(g.rooms[0].category, "office");
    EXPECT_EQ(g.rooms[1].category, "restroom");
    EXPECT_EQ(g.rooms[2].id, "G-unit-4");
    EXPECT_EQ(g.rooms[2].category, "walkway");
    EXPECT_TRUE(g.rooms[2].walkable);
    ASSERT_EQ(first.rooms.size(), 2u);
    EXPECT_EQ(first.rooms[0].category, "nonpublic");
    EXPECT_TRUE(first.rooms[0].walkable);
    EXPECT_TRUE(first.rooms[0].access.restricted);

    ASSERT_EQ(b.elevators.size(), 1u);
    EXPECT_EQ(b.elevators[0].id, "elevator-1");
    EXPECT_EQ(b.elevators[0].name, "Lift A");
    EXPECT_EQ(b.elevators[0].floors, (std::vector<std::string>{"G", "1"}));
    ASSERT_EQ(b.elevators[0].shaft.size(), 4u);
    EXPECT_NEAR(b.elevators[0].shaft[2].x, 14.0, 1e-3);
    EXPECT_NEAR(b.elevators[0].shaft[2].y, 2.0, 1e-3);

    // Amenity and occupant (through its anchor) → points of interest.
    ASSERT_EQ(g.pois.size(), 2u);
    EXPECT_EQ(g.pois[0].id, "G-amenity-1");
    EXPECT_EQ(g.pois[0].name, "Info desk");
    EXPECT_EQ(g.pois[0].category, "information");
    EXPECT_NEAR(g.pois[0].position.x, 17.0, 1e-3);
    EXPECT_EQ(g.pois[1].id, "G-occupant-1");
    EXPECT_EQ(g.pois[1].name, "Acme Ltd.");
    EXPECT_NEAR(g.pois[1].position.y, 3.0, 1e-3);

    // The footprint has no counterpart and says so.
    const Diagnostic* ignored = findCode(r.diagnostics, "imdf-not-imported");
    ASSERT_NE(ignored, nullptr);
    EXPECT_NE(ignored->message.find("footprint"), std::string::npos);
    expectNoValidationErrors(b);
}

TEST(GeoJsonImport, PutsEachOpeningOnTheWallItLiesOn) {
    const ImportResult r = importGeoJson(kVenue);
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Floor& g = r.building->floors[0];
    // Opening 1 runs from (3, 6) to (4, 6), on the office's top edge, walked from (8, 6) to (0, 6).
    const Wall* wall = wallWithDoor(g, "G-door-1");
    ASSERT_NE(wall, nullptr);
    EXPECT_NEAR(wall->start.x, 8.0, 1e-3);
    EXPECT_NEAR(wall->start.y, 6.0, 1e-3);
    EXPECT_NEAR(wall->end.x, 0.0, 1e-3);
    EXPECT_NEAR(wall->doors[0].offset, 4.0, 1e-3);
    EXPECT_NEAR(wall->doors[0].width, 1.0, 1e-3);
    EXPECT_EQ(wall->doors[0].kind, DoorKind::Swing);
    // The main entrance on the walkway's west edge (x = 0 from y = 10 down to 6): 7.5 to 9.
    const Wall* entrance = wallWithDoor(g, "G-door-4");
    ASSERT_NE(entrance, nullptr);
    EXPECT_NEAR(entrance->start.x, 0.0, 1e-3);
    EXPECT_NEAR(entrance->start.y, 10.0, 1e-3);
    EXPECT_NEAR(entrance->doors[0].offset, 1.0, 1e-3);
    EXPECT_NEAR(entrance->doors[0].width, 1.5, 1e-3);
    EXPECT_EQ(entrance->doors[0].kind, DoorKind::Sliding);
    // The staff door upstairs is a service opening: restricted.
    const Wall* staff = wallWithDoor(r.building->floors[1], "1-door-1");
    ASSERT_NE(staff, nullptr);
    EXPECT_TRUE(staff->doors[0].access.restricted);
    EXPECT_EQ(findCode(r.diagnostics, "imdf-opening-not-on-wall"), nullptr) << describeAll(r.diagnostics);
}

TEST(GeoJsonImport, SharedBoundariesMakeOneWall) {
    const ImportResult r = importGeoJson(kVenue);
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    for (const Floor& floor : r.building->floors) {
        std::set<std::vector<long long>> pieces;
        for (const Wall& w : floor.walls) {
            std::vector<long long> a{std::llround(w.start.x * 1000), std::llround(w.start.y * 1000)};
            std::vector<long long> b{std::llround(w.end.x * 1000), std::llround(w.end.y * 1000)};
            if (b < a) std::swap(a, b);
            a.insert(a.end(), b.begin(), b.end());
            EXPECT_TRUE(pieces.insert(a).second) << "wall " << w.id << " lies on another wall";
        }
    }
    // Ground floor: 4 office + 4 restroom + 3 elevator + 4 walkway pieces; the restroom's east
    // edge is split where the elevator's corner touches it, the walkway's south edge at x = 8.
    EXPECT_EQ(r.building->floors[0].walls.size(), 15u);
    // First floor: 5 staff area + 3 elevator + 4 walkway + 4 around the atrium hole.
    EXPECT_EQ(r.building->floors[1].walls.size(), 16u);
}

TEST(GeoJsonImport, ASingleImdfFileGivesTheSameBuildingAsTheFolder) {
    json features = json::array();
    for (const char* type : {"venue", "level", "unit", "opening", "amenity", "anchor", "occupant"}) {
        std::ifstream in(kVenue + "/" + type + ".geojson");
        const json document = json::parse(in);
        for (const json& f : document["features"]) features.push_back(f);
    }
    const std::string path = writeCollection("single-imdf", features);
    const ImportResult folder = importGeoJson(kVenue);
    const ImportResult file = importGeoJson(path);
    ASSERT_TRUE(folder.building && file.building) << describeAll(file.diagnostics);
    EXPECT_EQ(folder.building->floors, file.building->floors);
    EXPECT_EQ(folder.building->elevators, file.building->elevators);
}

TEST(GeoJsonImport, IsDeterministic) {
    const ImportResult a = importGeoJson(kVenue);
    const ImportResult b = importGeoJson(kVenue);
    ASSERT_TRUE(a.building && b.building);
    EXPECT_EQ(serializeFloorplan(*a.building), serializeFloorplan(*b.building));
    EXPECT_EQ(a.diagnostics, b.diagnostics);
    const ImportResult c = importGeoJson(kData + "/generic-two-floors.geojson");
    const ImportResult d = importGeoJson(kData + "/generic-two-floors.geojson");
    ASSERT_TRUE(c.building && d.building);
    EXPECT_EQ(serializeFloorplan(*c.building), serializeFloorplan(*d.building));
}

TEST(GeoJsonImport, MapsAGenericFeatureCollection) {
    const ImportResult r = importGeoJson(kData + "/generic-two-floors.geojson");
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Building& b = *r.building;
    ASSERT_EQ(b.floors.size(), 2u);
    const Floor& f0 = b.floors[0];
    EXPECT_EQ(f0.id, "F0");
    EXPECT_EQ(b.floors[1].id, "F1");  // "level": "1" is a storey number too
    EXPECT_DOUBLE_EQ(b.floors[1].elevation, 4.0);
    ASSERT_EQ(f0.polygons.size(), 1u);  // "type": "floor" → the outline
    EXPECT_EQ(f0.polygons[0].id, "F0-outline-1");
    EXPECT_EQ(f0.polygons[0].name, "Ground");
    ASSERT_EQ(f0.rooms.size(), 2u);
    EXPECT_EQ(f0.rooms[0].id, "F0-room-1");
    EXPECT_EQ(f0.rooms[0].category, "meeting");
    EXPECT_EQ(f0.rooms[1].name, "Kitchen");
    // 4 meeting-room walls, 3 more for the kitchen (the shared edge once), 1 from the LineString.
    ASSERT_EQ(f0.walls.size(), 8u);
    EXPECT_EQ(f0.walls[4].material, WallMaterial::Concrete);
    EXPECT_EQ(f0.walls[7].material, WallMaterial::Glass);
    EXPECT_NEAR(distance(f0.walls[7].start, f0.walls[7].end), 8.0, 1e-3);
    ASSERT_EQ(f0.pois.size(), 1u);
    EXPECT_EQ(f0.pois[0].id, "F0-poi-1");
    EXPECT_EQ(f0.pois[0].name, "Printer");
    // F1 has no outline feature: its bounding box stands in, and the import says so.
    ASSERT_EQ(b.floors[1].polygons.size(), 1u);
    EXPECT_EQ(b.floors[1].polygons[0].id, "F1-bounds");
    EXPECT_NE(findCode(r.diagnostics, "geojson-floor-bounds"), nullptr);
    expectNoValidationErrors(b);
}

TEST(GeoJsonImport, ATenMetreSquareStaysTenMetres) {
    for (const double lat : {0.0, 47.0, 65.0}) {
        const double lon = 11.0;
        const Radii r = radiiAt(lat);
        const double dLat = 10.0 / r.north * kDegree;
        const double dLon = 10.0 / r.east * kDegree;
        // One kilometre east of the square, so the tangent plane's centre is half a kilometre off.
        const double farLon = lon + 1000.0 / r.east * kDegree;
        const json features{
            feature(polygon({{lon, lat}, {lon + dLon, lat}, {lon + dLon, lat + dLat}, {lon, lat + dLat}}), {{"level", 0}}),
            feature({{"type", "Point"}, {"coordinates", {farLon, lat}}}, {{"level", 0}})};
        const ImportResult result = importGeoJson(writeCollection("square", features));
        ASSERT_TRUE(result.building) << describeAll(result.diagnostics);
        const Room& room = result.building->floors[0].rooms.at(0);
        ASSERT_EQ(room.points.size(), 4u);
        for (std::size_t i = 0; i < 4; ++i) {
            EXPECT_NEAR(distance(room.points[i], room.points[(i + 1) % 4]), 10.0, 0.01) << "latitude " << lat << " edge " << i;
        }
        EXPECT_NEAR(distance(room.points[0], room.points[2]), 10.0 * std::sqrt(2.0), 0.01);
        // The south-west corner of the data's box is the origin (parallels bend north on the
        // tangent plane, so the lowest point is the corner nearest the centre).
        double minX = room.points[0].x;
        double minY = room.points[0].y;
        for (const Vec2 p : room.points) {
            minX = std::min(minX, p.x);
            minY = std::min(minY, p.y);
        }
        EXPECT_NEAR(minX, 0.0, 2e-6);
        EXPECT_NEAR(minY, 0.0, 2e-6);
        EXPECT_NEAR(result.building->floors[0].pois.at(0).position.x, 1000.0, 0.01);
        // The recorded georeference puts the square back where it is. libfloor's georeference maps
        // with the radii at its origin, which parts from the tangent plane by d²·tan(lat)/(2R)
        // at a distance d from it (here d ≈ 500 m: up to 4 cm at 65°).
        ASSERT_TRUE(result.building->georeference.origin);
        const Vec2 corner = planPointOf(*result.building->georeference.origin, {lat + dLat, lon + dLon});
        const double bound = 0.01 + 510.0 * 510.0 * std::tan(lat / kDegree) / (2.0 * 6378137.0);
        EXPECT_NEAR(distance(corner, room.points[2]), 0.0, bound) << "latitude " << lat;
    }
}

TEST(GeoJsonImport, TakesLocalMetresAsTheyAre) {
    const json features{feature(polygon({{100, 50}, {110, 50}, {110, 60}, {100, 60}}), {{"floor", "2"}})};
    GeoJsonImportOptions options;
    options.crs = GeoJsonCrs::Local;
    const ImportResult r = importGeoJson(writeCollection("local", features), options);
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    EXPECT_FALSE(r.building->georeference.origin);
    EXPECT_EQ(r.building->floors[0].id, "F2");
    EXPECT_DOUBLE_EQ(r.building->floors[0].elevation, 8.0);
    EXPECT_EQ(r.building->floors[0].rooms[0].points[0], (Vec2{100, 50}));
}

TEST(GeoJsonImport, UsesTheNamedFloorPropertyAndSkipsWallsOnRequest) {
    const json features{feature(polygon({{0, 0}, {5, 0}, {5, 5}, {0, 5}}), {{"storey", -1}, {"level", 3}}),
                        feature(polygon({{5, 0}, {9, 0}, {9, 5}, {5, 5}}), {{"storey", -1}})};
    GeoJsonImportOptions options;
    options.crs = GeoJsonCrs::Local;
    options.floorProperty = "storey";
    options.makeWalls = false;
    const ImportResult r = importGeoJson(writeCollection("storey", features), options);
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    ASSERT_EQ(r.building->floors.size(), 1u);
    EXPECT_EQ(r.building->floors[0].id, "B1");
    EXPECT_DOUBLE_EQ(r.building->floors[0].elevation, -4.0);
    EXPECT_EQ(r.building->floors[0].rooms.size(), 2u);
    EXPECT_TRUE(r.building->floors[0].walls.empty());
}

TEST(GeoJsonImport, AFeatureWithoutAFloorGoesOnF0WithAWarning) {
    const json features{feature(polygon({{0, 0}, {5, 0}, {5, 5}, {0, 5}}), {{"level", 1}}),
                        feature(polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}), {{"name", "lost"}}, "no-floor")};
    GeoJsonImportOptions options;
    options.crs = GeoJsonCrs::Local;
    const ImportResult r = importGeoJson(writeCollection("nofloor", features), options);
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Diagnostic* d = findCode(r.diagnostics, "geojson-no-floor");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->elementId, "no-floor");
    EXPECT_EQ(d->pointer, "/features/1/properties");
    EXPECT_EQ(r.building->floors[0].id, "F0");
    EXPECT_EQ(r.building->floors[0].rooms[0].name, "lost");
}

// Each malformed geometry: an error naming the file, the feature (index and id) and where.
TEST(GeoJsonImport, MalformedGeometryNamesTheFeature) {
    struct Case {
        std::string name;
        json geometry;
        std::string code;
        std::string pointer;
    };
    const std::vector<Case> cases{
        {"too-few-points", {{"type", "Polygon"}, {"coordinates", {{{8, 47}, {8.0001, 47}, {8, 47}}}}}, "geojson-geometry",
         "/features/0/geometry/coordinates/0"},
        {"self-intersection", polygon({{8, 47}, {8.0001, 47.0001}, {8.0001, 47}, {8, 47.0001}}), "geojson-self-intersection",
         "/features/0/geometry/coordinates/0"},
        {"text-coordinate", {{"type", "Point"}, {"coordinates", {8, "47"}}}, "geojson-geometry", "/features/0/geometry/coordinates/1"},
        {"nan-like", {{"type", "LineString"}, {"coordinates", {{8, 47}, {8, nullptr}}}}, "geojson-geometry",
         "/features/0/geometry/coordinates/1/1"},
        {"wrong-nesting", {{"type", "Polygon"}, {"coordinates", {{8, 47}, {8.0001, 47}, {8, 47.0001}, {8, 47}}}}, "geojson-geometry",
         "/features/0/geometry/coordinates/0"},
        {"out-of-range", {{"type", "Point"}, {"coordinates", {250.0, 47}}}, "geojson-geometry", "/features/0/geometry/coordinates"},
        {"no-coordinates", {{"type", "Polygon"}}, "geojson-geometry", "/features/0/geometry/coordinates"},
    };
    for (const Case& c : cases) {
        const std::string path = writeCollection(c.name, json{feature(c.geometry, {{"level", 0}}, "bad-" + c.name)});
        const ImportResult r = importGeoJson(path);
        EXPECT_FALSE(r.building) << c.name;
        const Diagnostic* d = findCode(r.diagnostics, c.code);
        ASSERT_NE(d, nullptr) << c.name << ":\n" << describeAll(r.diagnostics);
        EXPECT_EQ(d->severity, Severity::Error) << c.name;
        EXPECT_EQ(d->elementId, "bad-" + c.name);
        EXPECT_EQ(d->pointer, c.pointer) << c.name;
        EXPECT_NE(d->message.find(c.name + ".geojson"), std::string::npos) << d->message;
        EXPECT_NE(d->message.find("feature 0 (id 'bad-" + c.name + "')"), std::string::npos) << d->message;
    }
}

TEST(GeoJsonImport, AnUnclosedRingIsClosedWithAWarning) {
    const json geometry{{"type", "Polygon"}, {"coordinates", {{{8, 47}, {8.0001, 47}, {8.0001, 47.0001}, {8, 47.0001}}}}};
    const ImportResult r = importGeoJson(writeCollection("unclosed", json{feature(geometry, {{"level", 0}}, "open")}));
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Diagnostic* d = findCode(r.diagnostics, "geojson-unclosed-ring");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->severity, Severity::Warning);
    EXPECT_EQ(d->elementId, "open");
    EXPECT_EQ(r.building->floors[0].rooms[0].points.size(), 4u);
}

// Found by fuzz_geojson (tests/data/regressions/fuzz/geojson/number-beyond-double.geojson): a
// number literal beyond double escaped the reader as an exception (nlohmann's out_of_range 406)
// and ended mapcompiler import. It is a json-syntax error naming the file, line and column now.
TEST(GeoJsonImport, ANumberBeyondDoubleIsAnErrorNamingTheFileAndPosition) {
    const std::string regression = FLOOR_SOURCE_DIR "/tests/data/regressions/fuzz/geojson/number-beyond-double.geojson";
    const ImportResult r = importGeoJson(regression);
    EXPECT_FALSE(r.building);
    const Diagnostic* syntax = findCode(r.diagnostics, "json-syntax");
    ASSERT_NE(syntax, nullptr);
    EXPECT_EQ(syntax->severity, Severity::Error);
    EXPECT_NE(syntax->message.find("number-beyond-double.geojson"), std::string::npos);
    EXPECT_NE(syntax->message.find("47.000035e981000003"), std::string::npos);
    EXPECT_EQ(syntax->line, 3);
    EXPECT_EQ(syntax->column, 54);
}

TEST(GeoJsonImport, BadFilesGiveClearErrors) {
    const fs::path dir = scratch("bad-files");
    const ImportResult syntax = importGeoJson(write(dir / "syntax.geojson", "{\"type\": \"FeatureCollection\",\n  \"features\": [,]}"));
    ASSERT_FALSE(syntax.diagnostics.empty());
    EXPECT_EQ(syntax.diagnostics[0].code, "json-syntax");
    EXPECT_EQ(syntax.diagnostics[0].line, 2);
    EXPECT_GT(syntax.diagnostics[0].column, 0);
    const ImportResult shape = importGeoJson(write(dir / "shape.geojson", "[1, 2]"));
    EXPECT_FALSE(shape.building);
    EXPECT_NE(findCode(shape.diagnostics, "geojson-shape"), nullptr);
    const ImportResult missing = importGeoJson((dir / "missing.geojson").string());
    EXPECT_FALSE(missing.building);
    EXPECT_NE(findCode(missing.diagnostics, "io"), nullptr);
    const ImportResult notImdf = importGeoJson(dir.string());
    EXPECT_FALSE(notImdf.building);
    EXPECT_NE(findCode(notImdf.diagnostics, "imdf-no-levels"), nullptr);
}

// An IMDF folder copied from the fixture, with `edit` applied to one of its files.
fs::path editedVenue(const std::string& name, const std::string& type, const std::function<void(json&)>& edit) {
    const fs::path dir = scratch(name);
    for (const auto& entry : fs::directory_iterator(kVenue)) fs::copy_file(entry.path(), dir / entry.path().filename());
    std::ifstream in(dir / (type + ".geojson"));
    json document = json::parse(in);
    in.close();
    edit(document);
    write(dir / (type + ".geojson"), document.dump(1));
    return dir;
}

TEST(GeoJsonImport, AnOpeningOnNoWallIsAWarningNamingIt) {
    const fs::path dir = editedVenue("stray-opening", "opening", [](json& d) {
        json stray = d["features"][0];
        stray["id"] = "stray";
        stray["geometry"]["coordinates"] = {{8.0002, 47.00006}, {8.000205, 47.00006}};  // inside the walkway
        d["features"].push_back(stray);
    });
    const ImportResult r = importGeoJson(dir.string());
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Diagnostic* d = findCode(r.diagnostics, "imdf-opening-not-on-wall");
    ASSERT_NE(d, nullptr) << describeAll(r.diagnostics);
    EXPECT_EQ(d->severity, Severity::Warning);
    EXPECT_EQ(d->elementId, "stray");
    EXPECT_EQ(d->pointer, "/features/6/geometry/coordinates");
    EXPECT_NE(d->message.find("opening.geojson: opening feature 6 (id 'stray')"), std::string::npos) << d->message;
    expectNoValidationErrors(*r.building);
}

TEST(GeoJsonImport, UnitsOfUnknownLevelsAndAtriumsAreHandled) {
    const fs::path dir = editedVenue("unit-edits", "unit", [](json& d) {
        d["features"][1]["properties"]["level_id"] = "no-such-level";
        d["features"][6]["properties"]["category"] = "opentobelow";
    });
    const ImportResult r = importGeoJson(dir.string());
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const Diagnostic* d = findCode(r.diagnostics, "imdf-unknown-level");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->pointer, "/features/1/properties/level_id");
    EXPECT_EQ(d->elementId, "00000000-0000-4000-8000-000000000011");
    const Floor& first = r.building->floors[1];
    ASSERT_EQ(first.polygons.size(), 3u);  // outline, its hole, and the open-to-below unit
    EXPECT_EQ(first.polygons[2].id, "1-unit-3");
    EXPECT_EQ(first.polygons[2].role, PolygonRole::Remove);
    EXPECT_EQ(first.rooms.size(), 1u);
}

TEST(GeoJsonImport, AnElevatorOnOneLevelStaysARoom) {
    const fs::path dir = editedVenue("lone-elevator", "unit", [](json& d) { d["features"].erase(4); });
    const ImportResult r = importGeoJson(dir.string());
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    EXPECT_TRUE(r.building->elevators.empty());
    EXPECT_NE(findCode(r.diagnostics, "imdf-lone-elevator"), nullptr);
    const std::vector<Room>& rooms = r.building->floors[0].rooms;
    EXPECT_TRUE(std::any_of(rooms.begin(), rooms.end(), [](const Room& room) { return room.id == "G-unit-3" && !room.walkable; }));
}

TEST(GeoJsonImport, FixturesAndKiosksAreObstacles) {
    const fs::path dir = editedVenue("obstacles", "level", [](json&) {});
    const json square = polygon({{8.00002, 47.00007}, {8.00003, 47.00007}, {8.00003, 47.00008}, {8.00002, 47.00008}});
    const auto imdf = [&](const std::string& type, const std::string& category) {
        return json{{"type", "FeatureCollection"},
                    {"features",
                     {{{"id", type + "-1"},
                       {"type", "Feature"},
                       {"feature_type", type},
                       {"geometry", square},
                       {"properties", {{"category", category}, {"level_id", "00000000-0000-4000-8000-000000000001"}}}}}}};
    };
    write(dir / "fixture.geojson", imdf("fixture", "furniture").dump());
    write(dir / "kiosk.geojson", imdf("kiosk", "").dump());
    const ImportResult r = importGeoJson(dir.string());
    ASSERT_TRUE(r.building) << describeAll(r.diagnostics);
    const std::vector<Room>& rooms = r.building->floors[0].rooms;
    ASSERT_EQ(rooms.size(), 5u);
    EXPECT_EQ(rooms[3].id, "G-fixture-1");
    EXPECT_EQ(rooms[3].category, "furniture");
    EXPECT_FALSE(rooms[3].walkable);
    EXPECT_EQ(rooms[4].id, "G-kiosk-1");
    EXPECT_FALSE(rooms[4].walkable);
    EXPECT_EQ(r.building->floors[0].walls.size(), 15u);  // obstacles get no walls
    expectNoValidationErrors(*r.building);
}

}  // namespace
}  // namespace libfloor
