// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace libfloor {
namespace {

Building loadSample(const std::string& relative) {
    const LoadResult result = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/" + relative);
    for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << formatDiagnostic(d, relative);
    if (!result.building) throw std::runtime_error("cannot load " + relative);
    return *result.building;
}

std::string readText(const std::string& relative) {
    std::ifstream in(std::string(FLOOR_SOURCE_DIR) + "/samples/" + relative, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void expectValid(const Building& building) {
    for (const Diagnostic& d : validateBuilding(building)) {
        EXPECT_NE(d.severity, Severity::Error) << formatDiagnostic(d, building.id);
    }
}

// The hidden positions of the museum's access points, as samples/museum/README.md documents them.
std::vector<AccessPoint> museumTransmitters(const Building& museum) {
    struct Hidden { const char* floor; Vec3 position; };
    const Hidden hidden[] = {{"L0", {5, 10, 3.5}}, {"L0", {18, 6, 3.5}}, {"L0", {12, 21, 3.0}}, {"L1", {27, 7, 2.8}},
                             {"L1", {37, 4, 2.8}}, {"L2", {10, 7, 3.2}}, {"L2", {30, 3, 3.2}}};
    std::vector<AccessPoint> transmitters = museum.accessPoints;
    for (std::size_t i = 0; i < transmitters.size() && i < std::size(hidden); ++i) {
        transmitters[i].floor = hidden[i].floor;
        transmitters[i].position = hidden[i].position;
    }
    return transmitters;
}

TEST(Samples, FilesAreCanonical) {
    for (const char* name : {"office/office-base.floorplan.json", "office/office.floorplan.json", "museum/museum.floorplan.json"}) {
        const Building building = loadSample(name);
        EXPECT_EQ(serializeFloorplan(building), readText(name)) << name << " is not in canonical form";
    }
}

TEST(Samples, OfficeHasTheFeaturesTheTutorialShows) {
    const Building b = loadSample("office/office.floorplan.json");
    ASSERT_EQ(b.floors.size(), 2u);
    std::set<DoorKind> doorKinds;
    std::set<std::string> poiCategories;
    bool restrictedServer = false;
    for (const Floor& floor : b.floors) {
        EXPECT_DOUBLE_EQ(floor.height, 3.2);
        std::size_t rooms = 0;
        std::size_t windows = 0;
        for (const Room& room : floor.rooms) {
            if (room.category != "corridor") ++rooms;
            restrictedServer = restrictedServer || (room.category == "server" && room.access.restricted);
        }
        for (const Wall& wall : floor.walls) {
            windows += wall.windows.size();
            for (const Door& door : wall.doors) doorKinds.insert(door.kind);
        }
        for (const PointOfInterest& poi : floor.pois) poiCategories.insert(poi.category);
        EXPECT_GE(rooms, 6u) << floor.id;
        EXPECT_GT(windows, 6u) << floor.id;
    }
    EXPECT_TRUE(doorKinds.count(DoorKind::Swing) && doorKinds.count(DoorKind::DoubleSwing) && doorKinds.count(DoorKind::Sliding));
    EXPECT_TRUE(poiCategories.count("entrance") && poiCategories.count("toilet") && poiCategories.count("kitchen"));
    EXPECT_TRUE(restrictedServer);

    ASSERT_EQ(b.stairs.size(), 1u);
    const Stair& stair = b.stairs[0];
    ASSERT_EQ(stair.quads.size(), 3u);
    EXPECT_DOUBLE_EQ(stair.quads[0].start.z, 0.0);
    EXPECT_DOUBLE_EQ(stair.quads[0].end.z, 1.6);
    EXPECT_DOUBLE_EQ(stair.quads[1].end.z, 1.6);  // the landing
    EXPECT_DOUBLE_EQ(stair.quads[2].end.z, 3.2);
    bool cutout = false;
    for (const FloorPolygon& p : b.floors[1].polygons) cutout = cutout || p.role == PolygonRole::Remove;
    EXPECT_TRUE(cutout);
    ASSERT_EQ(b.elevators.size(), 1u);
    EXPECT_EQ(b.elevators[0].floors.size(), 2u);

    std::size_t knownAps = 0;
    for (const AccessPoint& ap : b.accessPoints) knownAps += ap.position && !ap.bssids.empty() ? 1 : 0;
    EXPECT_GE(knownAps, 6u);
    EXPECT_EQ(b.beacons.size(), 2u);
    ASSERT_TRUE(b.georeference.origin.has_value());
    EXPECT_NE(b.georeference.origin->rotationDeg, 0.0);
    EXPECT_GT(b.groundAltitude, 0.0);
    EXPECT_GE(b.groundTruth.size(), 4u);
    EXPECT_GE(b.references.size(), 40u);
    expectValid(b);
}

TEST(Samples, OfficeReferencesAreReproducedByTheDocumentedSurvey) {
    const Building surveyed = loadSample("office/office.floorplan.json");
    const Building base = loadSample("office/office-base.floorplan.json");
    Building stripped = surveyed;
    stripped.references.clear();
    EXPECT_EQ(stripped, base) << "office.floorplan.json must be office-base.floorplan.json plus references";
    // samples/office/README.md: mapcompiler survey ... --count 40 --seed 7, default model.
    SurveyOptions options;
    options.count = 40;
    options.seed = 7;
    Building again = base;
    synthesizeReferences(again, options);
    EXPECT_EQ(again.references, surveyed.references);
    EXPECT_EQ(serializeFloorplan(again), readText("office/office.floorplan.json"));
}

TEST(Samples, MuseumHasTheFeaturesTheTutorialShows) {
    const Building b = loadSample("museum/museum.floorplan.json");
    std::vector<double> elevations;
    for (const Floor& floor : b.floors) elevations.push_back(floor.elevation);
    EXPECT_EQ(elevations, (std::vector<double>{0.0, 1.2, 4.5}));

    std::set<long> angles;  // wall directions in whole degrees, modulo 180
    for (const Floor& floor : b.floors) {
        for (const Wall& wall : floor.walls) {
            const Vec2 d = wall.end - wall.start;
            double angle = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
            angle = std::fmod(angle + 360.0, 180.0);
            angles.insert(std::lround(angle) % 180);
        }
    }
    EXPECT_TRUE(angles.count(17)) << "a wall at 17 degrees";
    EXPECT_TRUE(angles.count(63)) << "a wall at 63 degrees";
    EXPECT_GE(angles.size(), 8u) << "the curved gallery's segments add many directions";

    bool ramp = false;
    bool spiral = false;
    for (const Stair& stair : b.stairs) {
        ramp = ramp || stair.kind == StairKind::Ramp;
        if (stair.quads.size() >= 6) {
            spiral = true;
            for (std::size_t q = 1; q < stair.quads.size(); ++q) EXPECT_EQ(stair.quads[q].start, stair.quads[q - 1].end);
            const double turn = std::atan2(stair.quads[5].end.y - 8.0, stair.quads[5].end.x - 33.0) -
                                std::atan2(stair.quads[0].start.y - 8.0, stair.quads[0].start.x - 33.0);
            EXPECT_NEAR(std::fmod(turn + 4 * std::numbers::pi, 2 * std::numbers::pi), 1.5 * std::numbers::pi, 0.01);
        }
    }
    EXPECT_TRUE(ramp);
    EXPECT_TRUE(spiral);
    for (const AccessPoint& ap : b.accessPoints) {
        EXPECT_FALSE(ap.position.has_value()) << ap.id << " should have an unknown position";
        EXPECT_FALSE(ap.bssids.empty()) << ap.id;
    }
    EXPECT_GE(b.walks.size(), 3u);
    for (const ReferenceWalk& walk : b.walks) {
        EXPECT_GE(walk.waypoints.size(), 5u) << walk.id;
        EXPECT_GE(walk.scans.size(), 10u) << walk.id;
    }
    expectValid(b);
}

TEST(Samples, MuseumWalkScansAreReproducedFromTheHiddenPositions) {
    const Building b = loadSample("museum/museum.floorplan.json");
    const std::vector<AccessPoint> transmitters = museumTransmitters(b);
    for (std::size_t i = 0; i < b.walks.size(); ++i) {
        ReferenceWalk walk = b.walks[i];
        WalkSurveyOptions options;  // samples/museum/README.md: seed 21 + walk index, default model
        options.seed = 21 + i;
        synthesizeWalkScans(b, walk, transmitters, options);
        EXPECT_EQ(walk.scans, b.walks[i].scans) << b.walks[i].id;
    }
}

TEST(Samples, GeneratedBuildingValidates) {
    GeneratorOptions options;
    options.floors = 3;
    options.width = 60;
    options.depth = 40;
    options.accessPoints = 15;
    Building b = generateBuilding(options);
    synthesizeReferences(b, SurveyOptions{});
    EXPECT_EQ(b.references.size(), 40u);
    const LoadResult back = parseFloorplan(serializeFloorplan(b));
    ASSERT_TRUE(back.building.has_value());
    EXPECT_EQ(*back.building, b);
    expectValid(b);
}

}  // namespace
}  // namespace libfloor
