// SPDX-License-Identifier: GPL-3.0-or-later
// An architect's GeoJSON export in UTM metres, imported with a mapping file
// (tests/data/geojson/utm32n-office.geojson, written by make_utm_floor.py): import → validate →
// build, and the rooms connected through the doors the door polygons became.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/import/geojson_import.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const std::string kData = FLOOR_SOURCE_DIR "/tests/data/geojson";
// Ground metres per UTM grid metre there (1 / the point scale 0.9996546).
constexpr double kScale = 1.0003457;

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

std::vector<bool> reachableFrom(const rt::NavGridView& view, std::uint32_t start) {
    std::vector<bool> reached(view.vertices.size(), false);
    std::vector<std::uint32_t> queue{start};
    reached[start] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        for (const std::uint32_t next : view.neighboursOf(queue[head])) {
            if (!reached[next]) {
                reached[next] = true;
                queue.push_back(next);
            }
        }
    }
    return reached;
}

bool hasCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    return std::any_of(diagnostics.begin(), diagnostics.end(), [&](const Diagnostic& d) { return d.code == code; });
}

ImportResult importOffice() {
    GeoJsonImportOptions options;
    options.mappingFile = kData + "/utm32n-mapping.json";
    return importGeoJson(kData + "/utm32n-office.geojson", options);
}

const Wall* wallWithDoor(const Floor& floor, const std::string& doorId) {
    for (const Wall& wall : floor.walls) {
        for (const Door& door : wall.doors) {
            if (door.id == doorId) return &wall;
        }
    }
    return nullptr;
}

TEST(GeoJsonMapping, WallPolygonsBecomeCentreLineWallsOfTheirThickness) {
    const ImportResult r = importOffice();
    ASSERT_TRUE(r.building) << messages(r.diagnostics);
    const Floor& ground = r.building->floors.at(0);
    EXPECT_EQ(ground.id, "F0");
    // 4 outer walls, 4 partition pieces, and one wall piece in each partition's door gap.
    ASSERT_EQ(ground.walls.size(), 10u);
    const Wall& south = ground.walls[0];
    EXPECT_NEAR(south.thickness, 0.30 * kScale, 1e-6);
    EXPECT_EQ(south.start.y, south.end.y);  // the grid axes are kept
    EXPECT_NEAR(distance(south.start, south.end), 20.3 * kScale, 1e-6);
    const Wall& partition = ground.walls[4];
    EXPECT_NEAR(partition.thickness, 0.20 * kScale, 1e-6);
    EXPECT_EQ(partition.start.x, partition.end.x);
    EXPECT_NEAR(partition.start.x, 8.15 * kScale, 1e-6);  // the polygon's centre line
    // Rooms, the corridor and the desk make no walls of their own.
    EXPECT_EQ(ground.rooms.size(), 4u);
    EXPECT_FALSE(std::find_if(ground.rooms.begin(), ground.rooms.end(), [](const Room& room) { return room.id == "F0-furniture-1"; })->walkable);
}

TEST(GeoJsonMapping, DoorPolygonsBecomeDoorsOnTheWallTheyCut) {
    const ImportResult r = importOffice();
    ASSERT_TRUE(r.building);
    const Floor& ground = r.building->floors.at(0);
    // The two partition doors fill gaps between wall polygons: each gets a wall piece of its size.
    for (const char* id : {"F0-door-1", "F0-door-2"}) {
        const Wall* wall = wallWithDoor(ground, id);
        ASSERT_NE(wall, nullptr) << id;
        EXPECT_NEAR(wall->doors.front().width, 1.0 * kScale, 1e-6) << id;
        EXPECT_NEAR(wall->thickness, 0.2 * kScale, 1e-6) << id;
    }
    EXPECT_EQ(withCode(r.diagnostics, "geojson-opening-wall").size(), 2u);
    // The entrance is drawn over the unbroken south wall: it goes on that wall.
    const Wall* entrance = wallWithDoor(ground, "F0-door-3");
    ASSERT_NE(entrance, nullptr);
    EXPECT_EQ(entrance->id, "F0-wall-1");
    EXPECT_NEAR(entrance->doors.front().offset, (9.5 + 0.15) * kScale, 1e-6);
    EXPECT_NEAR(entrance->doors.front().width, 1.5 * kScale, 1e-6);
    ASSERT_EQ(ground.walls[0].windows.size(), 1u);
    EXPECT_NEAR(ground.walls[0].windows[0].width, 2.0 * kScale, 1e-6);
}

TEST(GeoJsonMapping, StairsAndLiftsJoinTheFloorsTheMappingNames) {
    const ImportResult r = importOffice();
    ASSERT_TRUE(r.building);
    ASSERT_EQ(r.building->stairs.size(), 1u);
    const Stair& stair = r.building->stairs[0];
    EXPECT_EQ(stair.lowerFloor, "F0");
    EXPECT_EQ(stair.upperFloor, "F1");
    ASSERT_EQ(stair.quads.size(), 1u);
    // Rises from the end holding the polygon's first corner (y = 2) to y = 8, 1.2 m wide.
    EXPECT_NEAR(stair.quads[0].start.y, (2.0 + 0.15) * kScale, 1e-6);
    EXPECT_NEAR(stair.quads[0].end.y, (8.0 + 0.15) * kScale, 1e-6);
    EXPECT_DOUBLE_EQ(stair.quads[0].end.z, 4.0);
    EXPECT_NEAR(stair.quads[0].width, 1.2 * kScale, 1e-6);
    EXPECT_EQ(stair.name, "Stair to gallery");
    ASSERT_EQ(r.building->elevators.size(), 1u);
    EXPECT_EQ(r.building->elevators[0].floors, (std::vector<std::string>{"F0", "F1"}));
}

TEST(GeoJsonMapping, NullGeometriesAndUnmappedValuesAreReportedNotFatal) {
    const ImportResult r = importOffice();
    ASSERT_TRUE(r.building);
    EXPECT_FALSE(hasErrors(r.diagnostics));
    const auto nullGeometry = withCode(r.diagnostics, "geojson-no-geometry");
    ASSERT_EQ(nullGeometry.size(), 1u);
    EXPECT_EQ(nullGeometry[0]->pointer, "/features/20/geometry");
    const auto unmapped = withCode(r.diagnostics, "geojson-unmapped-value");
    ASSERT_EQ(unmapped.size(), 1u);  // "Windw"; the typos "Wa" and "Stairscase" are mapped
    EXPECT_EQ(unmapped[0]->severity, Severity::Warning);
    EXPECT_EQ(unmapped[0]->pointer, "/features/12/properties/type");
    EXPECT_NE(unmapped[0]->message.find("'type' 'Windw'"), std::string::npos) << unmapped[0]->message;
    EXPECT_NE(unmapped[0]->hint.find("\"Windw\": \"<role>\""), std::string::npos);
    const auto summary = withCode(r.diagnostics, "geojson-mapping-summary");
    ASSERT_EQ(summary.size(), 1u);
    EXPECT_NE(summary[0]->message.find("8 wall, 3 door, 1 window, 2 room, 1 corridor, 1 stair, 2 elevator, 1 furniture, 1 outline, 1 ignore"),
              std::string::npos)
        << summary[0]->message;
}

TEST(GeoJsonMapping, ImportValidateBuildAndTheRoomsAreConnectedThroughTheDoors) {
    const ImportResult r = importOffice();
    ASSERT_TRUE(r.building) << messages(r.diagnostics);
    const Building& building = *r.building;
    const std::vector<Diagnostic> validation = validateBuilding(building);
    EXPECT_FALSE(hasErrors(validation)) << messages(validation);

    const MapBuildResult built = buildMapBundle(building);
    ASSERT_TRUE(built.ok) << messages(built.diagnostics);
    EXPECT_FALSE(built.bundle.empty());
    EXPECT_EQ(built.counts.floors, 2u);
    EXPECT_EQ(built.counts.elevatorStops, 2u);

    const NavGrid grid = buildNavGrid(building, computeWalkableSurface(building));
    ASSERT_FALSE(grid.empty()) << messages(grid.diagnostics);
    const rt::NavGridView view = grid.view();
    const auto vertexAt = [&](double x, double y, double z) { return view.findVertex(x * kScale, y * kScale, z); };
    // Room centres (source metres plus the 0.15 m from the data's corner to the wall centre).
    const std::uint32_t office1 = vertexAt(4.15, 5.15, 0.0);
    const std::uint32_t corridor = vertexAt(11.15, 5.15, 0.0);
    const std::uint32_t office2 = vertexAt(15.15, 3.15, 0.0);
    const std::uint32_t gallery = vertexAt(14.15, 9.15, 4.0);
    for (const std::uint32_t v : {office1, corridor, office2, gallery}) ASSERT_NE(v, rt::kNoVertex);
    const std::vector<bool> reached = reachableFrom(view, office1);
    EXPECT_TRUE(reached[corridor]);
    EXPECT_TRUE(reached[office2]);
    EXPECT_TRUE(reached[gallery]);  // up the stair or the lift
    // Without its doors office 1 is closed off: the connection goes through them.
    Building closed = building;
    for (Wall& wall : closed.floors[0].walls) wall.doors.clear();
    const NavGrid closedGrid = buildNavGrid(closed, computeWalkableSurface(closed));
    const rt::NavGridView closedView = closedGrid.view();
    const std::uint32_t closedOffice1 = closedView.findVertex(4.15 * kScale, 5.15 * kScale, 0.0);
    const std::uint32_t closedCorridor = closedView.findVertex(11.15 * kScale, 5.15 * kScale, 0.0);
    // The grid keeps its largest component: one of the two is gone, or they are apart.
    if (closedOffice1 != rt::kNoVertex && closedCorridor != rt::kNoVertex) {
        EXPECT_FALSE(reachableFrom(closedView, closedOffice1)[closedCorridor]);
    } else {
        EXPECT_TRUE(hasCode(closedGrid.diagnostics, "nav-grid-unreachable")) << messages(closedGrid.diagnostics);
    }
}

TEST(GeoJsonMapping, IsDeterministic) {
    const ImportResult a = importOffice();
    const ImportResult b = importOffice();
    ASSERT_TRUE(a.building && b.building);
    EXPECT_EQ(*a.building, *b.building);
    EXPECT_EQ(a.diagnostics, b.diagnostics);
}

TEST(GeoJsonMapping, ABadMappingFileIsAnErrorNamingItsPointer) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "geojson-mapping";
    fs::create_directories(dir);
    const fs::path bad = dir / "bad-mapping.json";
    std::ofstream(bad) << R"({"property": "type", "values": {"Wall": "wal", "Door": "door"}})";
    GeoJsonImportOptions options;
    options.mappingFile = bad.string();
    const ImportResult r = importGeoJson(kData + "/utm32n-office.geojson", options);
    EXPECT_FALSE(r.building);
    const auto errors = withCode(r.diagnostics, "geojson-mapping");
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0]->pointer, "/values/Wall");
    EXPECT_NE(errors[0]->message.find("\"wal\""), std::string::npos);
    EXPECT_NE(errors[0]->message.find(bad.string()), std::string::npos);

    options.mappingFile = (dir / "missing.json").string();
    EXPECT_FALSE(importGeoJson(kData + "/utm32n-office.geojson", options).building);
}

}  // namespace
}  // namespace libfloor
