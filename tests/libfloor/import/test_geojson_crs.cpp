// SPDX-License-Identifier: GPL-3.0-or-later
// The GeoJSON importer's coordinate reference systems: the file's crs member, --crs overrides,
// projected plans through PROJ and local plans far from their origin.
#include <libfloor/import/geojson_import.hpp>
#include <libfloor/model/georeference.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace libfloor {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A 10 m x 10 m room on UTM zone 32N grid metres (Hamburg), its south-west corner at
// (566 557, 5 932 837). Expected WGS-84 positions of two corners from the Krüger series
// (third order, about a millimetre), computed apart from PROJ.
constexpr double kEast = 566557.0;
constexpr double kNorth = 5932837.0;
const GeoPosition kSouthWest{53.540215672, 10.004350032};
const GeoPosition kSouthEast{53.540214405, 10.004500907};
// UTM's point scale there is 0.9996 (1 + x²/2R²) with x = 66 557 m: 10 m of grid are
// 10 / 0.9996545 = 10.00346 m on the ground.
constexpr double kGroundSide = 10.00346;

std::string writeSquare(const std::string& name, const json& crs, double east = kEast, double north = kNorth) {
    json ring = json::array({{east, north}, {east + 10, north}, {east + 10, north + 10}, {east, north + 10}, {east, north}});
    json collection{{"type", "FeatureCollection"},
                    {"features", json::array({{{"type", "Feature"},
                                               {"properties", {{"level", 0}, {"name", "Lab"}}},
                                               {"geometry", {{"type", "Polygon"}, {"coordinates", json::array({ring})}}}}})}};
    if (!crs.is_null()) collection["crs"] = crs;
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "geojson-crs";
    fs::create_directories(dir);
    const fs::path path = dir / (name + ".geojson");
    std::ofstream(path, std::ios::binary) << collection.dump(1);
    return path.string();
}

json namedCrs(const std::string& name) { return {{"type", "name"}, {"properties", {{"name", name}}}}; }

const Diagnostic* findCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code) return &d;
    }
    return nullptr;
}

std::string messages(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += d.code + ": " + d.message + "\n";
    return text;
}

TEST(GeoJsonCrs, TheFilesEpsgCrsGoesThroughProjAndIsRecentred) {
    const ImportResult r = importGeoJson(writeSquare("utm", namedCrs("urn:ogc:def:crs:EPSG::32632")));
    ASSERT_TRUE(r.building) << messages(r.diagnostics);
    const Room& room = r.building->floors.at(0).rooms.at(0);
    ASSERT_EQ(room.points.size(), 4u);
    // Recentred on the south-west corner, the grid axes kept: the drawing's straight lines stay
    // exactly straight and parallel.
    EXPECT_EQ(room.points[0], (Vec2{0, 0}));
    EXPECT_EQ(room.points[1].y, 0.0);
    EXPECT_EQ(room.points[3].x, 0.0);
    EXPECT_EQ(room.points[2].x, room.points[1].x);
    EXPECT_NEAR(distance(room.points[0], room.points[1]), kGroundSide, 0.001);
    EXPECT_NEAR(distance(room.points[1], room.points[2]), kGroundSide, 0.001);
    // The georeference keeps the offset: it puts the corners back on the globe where UTM says.
    ASSERT_TRUE(r.building->georeference.origin);
    const GeoOrigin& origin = *r.building->georeference.origin;
    EXPECT_NEAR(distance(planPointOf(origin, kSouthWest), room.points[0]), 0.0, 0.01);
    EXPECT_NEAR(distance(planPointOf(origin, kSouthEast), room.points[1]), 0.0, 0.01);
    // Grid east is turned from true east by the meridian convergence
    // γ = Δλ·sin φ = (10.00443° − 9°)·sin 53.54° = 0.808° (clockwise, east of the central meridian).
    EXPECT_NEAR(origin.rotationDeg, -0.808, 0.01);
    EXPECT_DOUBLE_EQ(r.building->northAngleDeg, 90.0 - origin.rotationDeg);
    EXPECT_FALSE(hasErrors(validateBuilding(*r.building)));
}

TEST(GeoJsonCrs, CrsOptionOverridesAndEpsgNamesInTheirForms) {
    const ImportResult fromFile = importGeoJson(writeSquare("utm-file", namedCrs("EPSG:32632")));
    GeoJsonImportOptions options;
    options.crs = GeoJsonCrs::Epsg;
    options.epsgCode = 32632;
    const ImportResult overridden = importGeoJson(writeSquare("utm-bare", json()), options);
    ASSERT_TRUE(fromFile.building && overridden.building) << messages(fromFile.diagnostics) << messages(overridden.diagnostics);
    EXPECT_EQ(fromFile.building->floors, overridden.building->floors);
    EXPECT_EQ(fromFile.building->georeference, overridden.building->georeference);
    // --crs wins over a crs member that is wrong.
    const ImportResult wrongMember = importGeoJson(writeSquare("utm-wrong", namedCrs("EPSG:25833")), options);
    ASSERT_TRUE(wrongMember.building);
    EXPECT_EQ(wrongMember.building->floors, fromFile.building->floors);
}

TEST(GeoJsonCrs, Crs84AndEpsg4326AreLongitudeLatitude) {
    for (const char* name : {"urn:ogc:def:crs:OGC:1.3:CRS84", "urn:ogc:def:crs:EPSG::4326"}) {
        const ImportResult r = importGeoJson(writeSquare("lonlat", namedCrs(name), 0.00001, 0.00001));
        ASSERT_TRUE(r.building) << name << "\n" << messages(r.diagnostics);
        EXPECT_FALSE(findCode(r.diagnostics, "geojson-crs"));
    }
}

TEST(GeoJsonCrs, ProjectedMetresWithoutACrsAreRefusedAsLonLat) {
    const ImportResult r = importGeoJson(writeSquare("no-crs", json()));
    EXPECT_FALSE(r.building);
    const Diagnostic* d = findCode(r.diagnostics, "geojson-geometry");
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find("not a WGS-84 longitude/latitude"), std::string::npos);
}

TEST(GeoJsonCrs, UnknownCrsIsAnErrorAtTheCrsMember) {
    for (const json& crs : {namedCrs("urn:ogc:def:crs:EPSG::999999"), namedCrs("local-grid"), json{{"type", "link"}}}) {
        const ImportResult r = importGeoJson(writeSquare("bad-crs", crs));
        EXPECT_FALSE(r.building) << crs.dump();
        const Diagnostic* d = findCode(r.diagnostics, "geojson-crs");
        ASSERT_NE(d, nullptr) << crs.dump() << "\n" << messages(r.diagnostics);
        EXPECT_EQ(d->pointer, "/crs");
        EXPECT_NE(d->hint.find("--crs"), std::string::npos);
    }
    GeoJsonImportOptions options;
    options.crs = GeoJsonCrs::Epsg;
    options.epsgCode = 999999;
    const ImportResult r = importGeoJson(writeSquare("bad-option", json()), options);
    EXPECT_FALSE(r.building);
    EXPECT_NE(findCode(r.diagnostics, "geojson-crs"), nullptr);
}

TEST(GeoJsonCrs, LocalPlansFarFromTheirOriginAreMovedToIt) {
    GeoJsonImportOptions options;
    options.crs = GeoJsonCrs::Local;
    const ImportResult r = importGeoJson(writeSquare("local-far", json()), options);
    ASSERT_TRUE(r.building) << messages(r.diagnostics);
    EXPECT_EQ(r.building->floors.at(0).rooms.at(0).points[0], (Vec2{0, 0}));
    EXPECT_EQ(r.building->floors.at(0).rooms.at(0).points[2], (Vec2{10, 10}));
    const Diagnostic* d = findCode(r.diagnostics, "geojson-recentred");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->severity, Severity::Info);
    EXPECT_NE(d->message.find("moved by (-566557.0, -5932837.0) m"), std::string::npos) << d->message;
    EXPECT_FALSE(r.building->georeference.origin);
}

}  // namespace
}  // namespace libfloor
