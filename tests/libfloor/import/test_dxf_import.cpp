// SPDX-License-Identifier: GPL-3.0-or-later
// DXF plans through a layers mapping (tests/data/dxf, written by make_fixtures.py): units from
// $INSUNITS, LINE / LWPOLYLINE / POLYLINE / ARC / CIRCLE / door-block INSERT geometry, notes
// that name the entity, and the errors that end an import.
#include <libfloor/import/dxf_import.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const std::string kData = FLOOR_SOURCE_DIR "/tests/data/dxf";

std::vector<const Diagnostic*> withCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    std::vector<const Diagnostic*> found;
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code) found.push_back(&d);
    }
    return found;
}

std::string messages(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += d.code + " " + d.pointer + ": " + d.message + "\n";
    return text;
}

DxfImportOptions withLayers(const std::string& file) {
    DxfImportOptions options;
    options.layersFile = kData + "/" + file;
    return options;
}

const Wall* wallWithDoor(const Floor& floor, const std::string& doorId) {
    for (const Wall& wall : floor.walls) {
        if (std::any_of(wall.doors.begin(), wall.doors.end(), [&](const Door& d) { return d.id == doorId; })) return &wall;
    }
    return nullptr;
}

const Room* roomById(const Floor& floor, const std::string& id) {
    const auto it = std::find_if(floor.rooms.begin(), floor.rooms.end(), [&](const Room& r) { return r.id == id; });
    return it == floor.rooms.end() ? nullptr : &*it;
}

// A file in the test's temporary folder.
std::string writeTemp(const std::string& name, const std::string& text) {
    const fs::path path = fs::path(testing::TempDir()) / ("dxf-" + name);
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

// A minimal ASCII DXF: a header with the given $INSUNITS line (empty: none) and `entities`.
std::string dxfText(const std::string& insunits, const std::string& entities) {
    std::string header = "0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1009\n";
    if (!insunits.empty()) header += "9\n$INSUNITS\n70\n" + insunits + "\n";
    return header + "0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n";
}

std::string lineEntity(const std::string& layer, double x1, double y1, double x2, double y2) {
    return "0\nLINE\n8\n" + layer + "\n10\n" + std::to_string(x1) + "\n20\n" + std::to_string(y1) + "\n30\n0\n11\n" +
           std::to_string(x2) + "\n21\n" + std::to_string(y2) + "\n31\n0\n";
}

TEST(DxfImport, OfficeR2000InMillimetres) {
    const ImportResult imported = importDxf(kData + "/office-r2000.dxf", withLayers("office-r2000-layers.json"));
    ASSERT_TRUE(imported.building) << messages(imported.diagnostics);
    const Building& b = *imported.building;
    EXPECT_EQ(b.name, "office-r2000");
    ASSERT_EQ(b.floors.size(), 1u);
    const Floor& floor = b.floors.front();
    EXPECT_EQ(floor.id, "F0");
    // 4 outer walls (the closed 10 m x 6 m polyline is wider than 1 m: its edges), the LINE at
    // x = 6 m and the 200 mm bar polyline; the door blocks and the window cut these, adding none.
    ASSERT_EQ(floor.walls.size(), 6u) << messages(imported.diagnostics);
    const auto longest = std::max_element(floor.walls.begin(), floor.walls.end(),
                                          [](const Wall& a, const Wall& c) { return distance(a.start, a.end) < distance(c.start, c.end); });
    EXPECT_NEAR(distance(longest->start, longest->end), 10.0, 1e-9);  // 10000 mm
    const auto bar = std::find_if(floor.walls.begin(), floor.walls.end(), [](const Wall& w) { return std::abs(w.thickness - 0.2) < 1e-9; });
    ASSERT_NE(bar, floor.walls.end());
    EXPECT_NEAR(std::min(bar->start.x, bar->end.x), 6.0, 1e-9);
    EXPECT_NEAR(std::max(bar->start.x, bar->end.x), 10.0, 1e-9);
    EXPECT_NEAR(bar->start.y, 3.0, 1e-9);
    // The 900 mm door block: on the south wall at x = 2 m, and rotated 90° on the wall x = 6 m at y = 1 m.
    const Wall* south = wallWithDoor(floor, "F0-door-1");
    const Wall* middle = wallWithDoor(floor, "F0-door-2");
    ASSERT_TRUE(south && middle) << messages(imported.diagnostics);
    EXPECT_NEAR(south->doors.front().width, 0.9, 1e-6);
    EXPECT_NEAR(south->start.y, 0.0, 1e-9);
    EXPECT_NEAR(south->end.y, 0.0, 1e-9);
    EXPECT_NEAR(middle->doors.front().width, 0.9, 1e-6);
    EXPECT_NEAR(middle->start.x, 6.0, 1e-9);
    EXPECT_NEAR(middle->end.x, 6.0, 1e-9);
    const double southOffset = south->start.x < south->end.x ? 2.0 : 10.0 - 2.9;
    EXPECT_NEAR(south->doors.front().offset, southOffset, 1e-6);
    std::size_t windows = 0;
    for (const Wall& wall : floor.walls) {
        for (const Window& window : wall.windows) {
            ++windows;
            EXPECT_NEAR(window.width, 1.5, 1e-6);
        }
    }
    EXPECT_EQ(windows, 1u);
    // Rooms: three on A-AREA, the third with a side bowed 400 mm in (bulge -0.2 → 45.2°, five
    // chords of 9.05°: four points inside the side, the deepest 384 mm in).
    for (const char* id : {"F0-room-1", "F0-room-2", "F0-room-3"}) ASSERT_TRUE(roomById(floor, id)) << id;
    const Room& bowed = *roomById(floor, "F0-room-3");
    EXPECT_EQ(bowed.points.size(), 8u);
    double deepest = 6.0;
    for (const Vec2& p : bowed.points) {
        if (p.y > 3.2) deepest = std::min(deepest, p.y);
    }
    EXPECT_NEAR(deepest, 6.0 - 0.384, 0.001);
    // Furniture: the CIRCLE column (a 36-gon of radius 150 mm) and the desk with round ends.
    const Room* column = roomById(floor, "F0-furniture-1");
    const Room* desk = roomById(floor, "F0-furniture-2");
    ASSERT_TRUE(column && desk);
    EXPECT_FALSE(column->walkable);
    EXPECT_EQ(column->points.size(), 36u);
    for (const Vec2& p : column->points) EXPECT_NEAR(distance(p, Vec2{3.0, 3.0}), 0.15, 1e-6);
    EXPECT_EQ(desk->points.size(), 4u + 2u * 17u);  // two half circles of 18 chords: 17 points inside each
    double east = 0.0;
    for (const Vec2& p : desk->points) east = std::max(east, p.x);
    EXPECT_NEAR(east, 2.2 + 0.4, 1e-6);
    // The TEXT on A-ANNO is reported by its handle, layer and line; the layer report lists the
    // layers nothing maps, with their model-space entity counts.
    const auto unmapped = withCode(imported.diagnostics, "dxf-unmapped-layer");
    ASSERT_EQ(unmapped.size(), 1u);
    EXPECT_NE(unmapped[0]->message.find("TEXT handle "), std::string::npos) << unmapped[0]->message;
    EXPECT_NE(unmapped[0]->message.find("on layer 'A-ANNO' (line "), std::string::npos) << unmapped[0]->message;
    const auto report = withCode(imported.diagnostics, "dxf-layer-report");
    ASSERT_EQ(report.size(), 1u);
    EXPECT_NE(report[0]->message.find("A-ANNO (1), DEFPOINTS (0)"), std::string::npos) << report[0]->message;
    EXPECT_FALSE(hasErrors(validateBuilding(b))) << messages(validateBuilding(b));
}

TEST(DxfImport, SameInputSameBytes) {
    const ImportResult first = importDxf(kData + "/office-r2000.dxf", withLayers("office-r2000-layers.json"));
    const ImportResult second = importDxf(kData + "/office-r2000.dxf", withLayers("office-r2000-layers.json"));
    ASSERT_TRUE(first.building && second.building);
    EXPECT_EQ(serializeFloorplan(*first.building), serializeFloorplan(*second.building));
}

TEST(DxfImport, R12PolylineArcAndDoorInMetres) {
    const ImportResult imported = importDxf(kData + "/plan-r12.dxf", withLayers("plan-r12-layers.json"));
    ASSERT_TRUE(imported.building) << messages(imported.diagnostics);
    const Floor& floor = imported.building->floors.front();
    // The POLYLINE's 4 edges (layer WALLS, mapped as "walls": names match in any case) and the
    // bay ARC from 270° to 90° in 18 chords of 10°.
    ASSERT_EQ(floor.walls.size(), 4u + 18u) << messages(imported.diagnostics);
    double bayEast = 0.0;
    for (const Wall& wall : floor.walls) bayEast = std::max({bayEast, wall.start.x, wall.end.x});
    EXPECT_NEAR(bayEast, 10.5, 1e-6);
    const Wall* south = wallWithDoor(floor, "F0-door-1");
    ASSERT_TRUE(south) << messages(imported.diagnostics);
    EXPECT_NEAR(south->doors.front().width, 1.0, 1e-6);
    ASSERT_TRUE(roomById(floor, "F0-room-1"));
    EXPECT_EQ(roomById(floor, "F0-room-1")->points.size(), 4u);
    // R12 gives no handles: the note names the type, layer and line.
    const auto unmapped = withCode(imported.diagnostics, "dxf-unmapped-layer");
    ASSERT_EQ(unmapped.size(), 1u);
    EXPECT_NE(unmapped[0]->message.find("LINE on layer 'DIMS' (line "), std::string::npos) << unmapped[0]->message;
    const auto report = withCode(imported.diagnostics, "dxf-layer-report");
    ASSERT_EQ(report.size(), 1u);
    EXPECT_NE(report[0]->message.find("DIMS (1), 0 (0)"), std::string::npos) << report[0]->message;
}

TEST(DxfImport, UnitsMustBeKnown) {
    const std::string walls = lineEntity("A-WALL", 0, 0, 5, 0) + lineEntity("A-WALL", 5, 0, 5, 4);
    for (const auto& [units, says] : {std::pair{std::string(), std::string("gives no $INSUNITS")},
                                      std::pair{std::string("3"), std::string("$INSUNITS is 3")}}) {
        const ImportResult imported = importDxf(writeTemp("units" + units + ".dxf", dxfText(units, walls)), withLayers("office-r2000-layers.json"));
        EXPECT_FALSE(imported.building);
        const auto errors = withCode(imported.diagnostics, "dxf-units");
        ASSERT_EQ(errors.size(), 1u) << messages(imported.diagnostics);
        EXPECT_EQ(errors[0]->severity, Severity::Error);
        EXPECT_NE(errors[0]->message.find(says), std::string::npos) << errors[0]->message;
    }
    const ImportResult metres = importDxf(writeTemp("units6.dxf", dxfText("6", walls)), withLayers("office-r2000-layers.json"));
    ASSERT_TRUE(metres.building) << messages(metres.diagnostics);
    EXPECT_EQ(metres.building->floors.front().walls.size(), 2u);
}

TEST(DxfImport, BadFilesEndTheImport) {
    const DxfImportOptions options = withLayers("office-r2000-layers.json");
    const auto errorCode = [&](const std::string& path, const DxfImportOptions& o) {
        const ImportResult imported = importDxf(path, o);
        EXPECT_FALSE(imported.building) << path;
        for (const Diagnostic& d : imported.diagnostics) {
            if (d.severity == Severity::Error) return d.code;
        }
        return std::string("no error");
    };
    EXPECT_EQ(errorCode(writeTemp("binary.dxf", std::string("AutoCAD Binary DXF\r\n\x1a\0", 22)), options), "dxf-binary");
    EXPECT_EQ(errorCode(writeTemp("text.dxf", "hello\nworld\n"), options), "dxf-syntax");
    EXPECT_EQ(errorCode(kData + "/no-such.dxf", options), "io");
    // Nothing on a layer the mapping reads.
    EXPECT_EQ(errorCode(writeTemp("unmapped.dxf", dxfText("6", lineEntity("XREF", 0, 0, 5, 0))), options), "dxf-empty");
    DxfImportOptions noLayers;
    EXPECT_EQ(errorCode(kData + "/office-r2000.dxf", noLayers), "invalid-option");
}

TEST(DxfImport, BadMappingNamesTheMember) {
    DxfImportOptions options;
    options.layersFile = writeTemp("bad-layers.json", R"({"layers": {"A-WALL": "partition", "A-DOOR": "door"}})");
    const ImportResult imported = importDxf(kData + "/office-r2000.dxf", options);
    EXPECT_FALSE(imported.building);
    const auto errors = withCode(imported.diagnostics, "dxf-layers");
    ASSERT_EQ(errors.size(), 1u) << messages(imported.diagnostics);
    EXPECT_EQ(errors[0]->pointer, "/layers/A-WALL");
    EXPECT_NE(errors[0]->message.find("\"partition\""), std::string::npos);
    options.layersFile = writeTemp("no-layers.json", R"({"values": {"A-WALL": "wall"}})");
    EXPECT_EQ(withCode(importDxf(kData + "/office-r2000.dxf", options).diagnostics, "dxf-layers").size(), 1u);
}

TEST(DxfImport, OpenRoomsAndMissingBlocksAreLeftOutWithANote) {
    const std::string entities = lineEntity("A-WALL", 0, 0, 5, 0) + lineEntity("A-WALL", 5, 0, 5, 4) +
                                 lineEntity("A-AREA", 0, 0, 5, 4) +
                                 "0\nINSERT\n8\nA-DOOR\n2\nNOBLOCK\n10\n1\n20\n0\n30\n0\n";
    const ImportResult imported = importDxf(writeTemp("open.dxf", dxfText("6", entities)), withLayers("office-r2000-layers.json"));
    ASSERT_TRUE(imported.building) << messages(imported.diagnostics);
    const auto open = withCode(imported.diagnostics, "dxf-open-outline");
    ASSERT_EQ(open.size(), 1u) << messages(imported.diagnostics);
    EXPECT_NE(open[0]->message.find("LINE on layer 'A-AREA' (line "), std::string::npos) << open[0]->message;
    const auto missing = withCode(imported.diagnostics, "dxf-missing-block");
    ASSERT_EQ(missing.size(), 1u) << messages(imported.diagnostics);
    EXPECT_NE(missing[0]->message.find("'NOBLOCK'"), std::string::npos);
    EXPECT_TRUE(imported.building->floors.front().rooms.empty());
}

}  // namespace
}  // namespace libfloor
