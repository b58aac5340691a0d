// SPDX-License-Identifier: GPL-3.0-or-later
#include "full_building.hpp"

#include <libfloor/io/atomic_file.hpp>

namespace libfloor::test {

Building makeFullBuilding() {
    const Access access{.wheelchair = false, .restricted = true};

    Door door{.id = "d1", .name = "Haupteingang", .kind = DoorKind::DoubleSwing, .offset = 0.35,
              .width = 1.75, .height = 2.35, .hingeAtEnd = true, .opensLeft = false, .access = access};
    Window window{.id = "win1", .offset = 2.5, .width = 0.8, .sill = 1.1, .height = 0.6,
                  .material = WallMaterial::MetallizedGlass};
    Wall wall{.id = "w1", .start = {0.5, -1.25}, .end = {10.125, 3.0}, .thickness = 0.365, .height = 2.75,
              .material = WallMaterial::Brick, .kind = WallKind::Partition, .joinAtStart = WallJoin::Through,
              .joinAtEnd = WallJoin::Butt, .doors = {door}, .windows = {window}};
    FloorPolygon polygon{.id = "p1", .name = "atrium", .role = PolygonRole::Remove, .outdoor = true,
                         .points = {{0, 0}, {4.5, 0}, {4.5, 3.25}, {0, 3.25}}};
    Room room{.id = "r1", .name = "星巴克 Starbucks", .category = "shop",
              .points = {{1, 1}, {2, 1}, {2, 2}}, .walkable = false, .access = access};
    PointOfInterest poi{.id = "poi1", .name = "ATM", .category = "bank", .position = {3.5, 1e-7}, .access = access};
    FloorBackground background{.path = "plans/eg.pdf", .page = 2, .position = {-5.5, -7.25}, .width = 84.1,
                               .height = 59.4, .rotationDeg = 1.5, .opacity = 0.3, .locked = false,
                               .visible = false};
    Floor ground{.id = "f0", .name = "Erdgeschoss", .elevation = -0.45, .height = 4.2, .slabThickness = 0.35,
                 .polygons = {polygon}, .walls = {wall}, .rooms = {room}, .pois = {poi},
                 .background = background};
    Floor upper{.id = "f1", .name = "1. OG", .elevation = 3.75, .height = 3.5, .slabThickness = 0.25,
                .polygons = {}, .walls = {}, .rooms = {}, .pois = {}, .background = std::nullopt};

    Stair stair{.id = "s1", .name = "Rolltreppe", .kind = StairKind::Escalator, .lowerFloor = "f0",
                .upperFloor = "f1",
                .quads = {{.start = {1, 2, 0}, .end = {4, 2, 2.1}, .width = 1.1},
                          {.start = {4, 2, 2.1}, .end = {6, 2, 4.2}, .width = 0.95}},
                .treadDepth = 0.28, .direction = EscalatorDirection::Reversible,
                .access = {.wheelchair = true, .restricted = true}};
    Elevator elevator{.id = "e1", .name = "Lift A", .shaft = {{8, 8}, {10, 8}, {10, 10}, {8, 10}},
                      .floors = {"f0", "f1"}, .access = access};

    WifiModelParams model{.model = "ldcw", .position = Vec3{2.5, 3.5, 2.25}, .floor = "f1", .txPower = -37.5,
                          .exponent = 2.75, .floorAttenuation = 13.5,
                          .wallAttenuation = {{"brick", 6.5}, {"concrete", 11.25}},
                          .perFloorOffset = {{"f0", -2.5}, {"f1", 1.5}}, .rmse = 4.125, .observations = 321, .region = "f1"};
    AccessPoint accessPoint{.id = "ap1", .name = "AP Flur", .bssids = {"aa:bb:cc:dd:ee:01", "aa:bb:cc:dd:ee:02"},
                            .floor = "f0", .position = Vec3{2, 3, 2.5}, .models = {model}};
    Beacon beacon{.id = "bc1", .name = "Eingang", .uuid = "f7826da6-4fa2-4e98-8024-bc5b71e0893e", .major = 12,
                  .minor = 65535, .mac = "c0:ff:ee:00:00:01", .floor = "f1", .position = {1.5, 2.5, 2.8},
                  .txPower = -61.5};

    WifiScan scan{.timeMs = 1700000000123, .readings = {{.bssid = "aa:bb:cc:dd:ee:01", .rssi = -67.0, .frequency = 2412},
                                                        {.bssid = "aa:bb:cc:dd:ee:02", .rssi = -81.5, .frequency = 5180}}};
    ReferenceMeasurement reference{.id = "ref1", .floor = "f0", .position = {4, 5, 1.3}, .timeMs = 1700000000000,
                                   .scans = {scan}};
    ReferenceWalk walk{.id = "walk1", .name = "Runde 1", .floor = "f1", .phoneHeight = 1.35,
                       .waypoints = {{.timeMs = 1000, .position = {0, 0}}, {.timeMs = 9000, .position = {10, 0.5}}},
                       .scans = {scan}};
    GroundTruthPoint truth{.id = "gt1", .floor = "f1", .position = {7.5, 2.25, 1.0}};

    Building building;
    building.id = "hs-bldg";
    building.name = "Hochschule Gebäude H";
    building.georeference.origin = GeoOrigin{.latitude = 48.15, .longitude = 11.57, .altitude = 519.5,
                                             .local = {1, 2, 3}, .rotationDeg = 12.5};
    building.georeference.correspondences = {
        {.latitude = 48.1, .longitude = 11.5, .altitude = 520.0, .local = {0, 0, 0}},
        {.latitude = 48.2, .longitude = 11.6, .altitude = 521.25, .local = {100, 50, 0.5}}};
    building.northAngleDeg = 23.75;
    building.groundAltitude = 518.25;
    building.floors = {ground, upper};
    building.stairs = {stair};
    building.elevators = {elevator};
    building.accessPoints = {accessPoint};
    building.beacons = {beacon};
    building.references = {reference};
    building.walks = {walk};
    building.groundTruth = {truth};
    return building;
}

std::string docsExample() {
    const std::optional<std::string> doc = readFile(FLOOR_SOURCE_DIR "/docs/floorplan-format.md");
    if (!doc) return {};
    const std::string open = "```json\n";
    const std::size_t begin = doc->find(open);
    if (begin == std::string::npos) return {};
    const std::size_t end = doc->find("```\n", begin + open.size());
    if (end == std::string::npos) return {};
    return doc->substr(begin + open.size(), end - begin - open.size());
}

}  // namespace libfloor::test
