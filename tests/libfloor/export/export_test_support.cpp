// SPDX-License-Identifier: GPL-3.0-or-later
#include "export_test_support.hpp"

#include <fstream>
#include <sstream>

namespace libfloor::testing {

MeshPart boxPart(const std::string& floorId, MeshClass meshClass, const std::string& elementId,
                 WallMaterial material, Vec3 low, Vec3 high) {
    MeshPart part;
    part.floorId = floorId;
    part.meshClass = meshClass;
    part.elementId = elementId;
    part.material = material;
    for (int i = 0; i < 8; ++i) {
        part.vertices.push_back({(i & 1) ? high.x : low.x, (i & 2) ? high.y : low.y,
                                 (i & 4) ? high.z : low.z});
    }
    // Corners: bit 0 = x, bit 1 = y, bit 2 = z. Each face counter-clockwise seen from outside.
    part.triangles = {{0, 2, 3}, {0, 3, 1},   // bottom (z low), normal -z
                      {4, 5, 7}, {4, 7, 6},   // top, +z
                      {0, 1, 5}, {0, 5, 4},   // y low, -y
                      {2, 6, 7}, {2, 7, 3},   // y high, +y
                      {0, 4, 6}, {0, 6, 2},   // x low, -x
                      {1, 3, 7}, {1, 7, 5}};  // x high, +x
    return part;
}

Building twoFloorBuilding() {
    Building building;
    building.id = "test-building";
    building.name = "Test Building";
    Floor ground;
    ground.id = "ground";
    ground.name = "Ground floor";
    Floor first;
    first.id = "first";
    first.name = "First floor";
    first.elevation = 3.0;
    building.floors = {ground, first};
    return building;
}

BuildingMesh handBuiltMesh() {
    BuildingMesh mesh;
    mesh.parts.push_back(boxPart("ground", MeshClass::Wall, "wall-north", WallMaterial::Concrete,
                                 {0, 9.9, 0}, {10, 10.1, 3}));
    mesh.parts.push_back(boxPart("ground", MeshClass::Glass, "wall-glass", WallMaterial::Glass,
                                 {0, -0.05, 0}, {10, 0.05, 3}));
    mesh.parts.push_back(boxPart("ground", MeshClass::Door, "door-main", WallMaterial::Wood,
                                 {4, -0.02, 0}, {5, 0.02, 2.1}));
    mesh.parts.push_back(boxPart("ground", MeshClass::Slab, "ground-slab", WallMaterial::Concrete,
                                 {0, 0, -0.2}, {10, 10, 0}));
    mesh.parts.push_back(boxPart("ground", MeshClass::Stair, "stair-1", WallMaterial::Concrete,
                                 {8, 2, 0}, {9, 6, 0.2}));
    mesh.parts.push_back(boxPart("first", MeshClass::Wall, "wall-upper", WallMaterial::Brick,
                                 {0, 9.9, 3}, {10, 10.1, 6}));
    return mesh;
}

std::filesystem::path scratchDirectory(const std::string& name) {
    const std::filesystem::path directory =
        std::filesystem::path(FLOOR_BINARY_DIR) / "test-output" / "export" / name;
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory);
    return directory;
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    return content.str();
}

}  // namespace libfloor::testing

namespace libfloor::testing {

namespace {

Wall wall(const std::string& id, Vec2 start, Vec2 end, WallMaterial material, double thickness = 0.2) {
    Wall w;
    w.id = id;
    w.start = start;
    w.end = end;
    w.material = material;
    w.thickness = thickness;
    return w;
}

Door door(const std::string& id, DoorKind kind, double offset, double width, bool hingeAtEnd = false,
          bool opensLeft = true) {
    Door d;
    d.id = id;
    d.kind = kind;
    d.offset = offset;
    d.width = width;
    d.hingeAtEnd = hingeAtEnd;
    d.opensLeft = opensLeft;
    return d;
}

}  // namespace

Building planTestBuilding() {
    Building building;
    building.id = "plan-test";
    building.name = "Plan & Test";
    building.northAngleDeg = 90.0;
    Floor floor;
    floor.id = "ground";
    floor.name = "Ground floor";
    floor.polygons.push_back({"hall", "Hall", PolygonRole::Add, false, {{0, 0}, {20, 0}, {20, 12}, {0, 12}}});
    floor.polygons.push_back({"terrace", "Terrace", PolygonRole::Add, true, {{20, 0}, {26, 0}, {26, 6}, {20, 6}}});
    floor.polygons.push_back({"shaft", "", PolygonRole::Remove, false, {{16, 9}, {18, 9}, {18, 11}, {16, 11}}});

    Wall south = wall("w-south", {0, 0}, {20, 0}, WallMaterial::Concrete, 0.3);
    south.doors.push_back(door("d-main", DoorKind::Revolving, 9.0, 2.0));
    south.windows.push_back({"win-1", 2.0, 2.0, 0.9, 1.2, WallMaterial::Glass});
    south.windows.push_back({"win-2", 14.0, 2.0, 0.9, 1.2, WallMaterial::Glass});
    Wall east = wall("w-east", {20, 0}, {20, 12}, WallMaterial::Glass, 0.1);
    east.doors.push_back(door("d-terrace", DoorKind::Sliding, 2.0, 1.6));
    Wall north = wall("w-north", {20, 12}, {0, 12}, WallMaterial::Brick, 0.3);
    Wall west = wall("w-west", {0, 12}, {0, 0}, WallMaterial::Concrete, 0.3);
    Wall office = wall("w-office", {0, 7}, {8, 7}, WallMaterial::Drywall, 0.1);
    office.doors.push_back(door("d-office", DoorKind::Swing, 1.0, 0.9, false, true));
    office.doors.push_back(door("d-lab", DoorKind::Swing, 5.0, 0.9, true, false));
    Wall split = wall("w-split", {4, 7}, {4, 12}, WallMaterial::Wood, 0.1);
    split.doors.push_back(door("d-double", DoorKind::DoubleSwing, 1.5, 1.6));
    Wall shop = wall("w-shop", {8, 7}, {8, 12}, WallMaterial::Metal, 0.15);
    shop.doors.push_back(door("d-gap", DoorKind::Opening, 1.0, 1.2));
    floor.walls = {south, east, north, west, office, split, shop};

    floor.rooms.push_back({"r-office", "Office 1", "office", {{0, 7}, {4, 7}, {4, 12}, {0, 12}}, true, {}});
    floor.rooms.push_back({"r-lab", "R&D <Lab>", "lab", {{4, 7}, {8, 7}, {8, 12}, {4, 12}}, true, {}});
    floor.rooms.push_back({"r-shop", "Café \"Zur Post\"", "shop", {{8, 8}, {12, 8}, {12, 12}, {8, 12}}, false, {}});
    floor.pois.push_back({"poi-info", "Information", "info", {10, 3}, {}});

    Floor upper;
    upper.id = "first";
    upper.name = "First floor";
    upper.elevation = 3.0;
    upper.polygons.push_back({"upper-hall", "", PolygonRole::Add, false, {{0, 0}, {20, 0}, {20, 12}, {0, 12}}});
    building.floors = {floor, upper};

    Stair stair;
    stair.id = "stair-1";
    stair.name = "Main stair";
    stair.lowerFloor = "ground";
    stair.upperFloor = "first";
    stair.quads = {{{13, 2, 0}, {13, 5, 1.5}, 1.2}, {{13, 5, 1.5}, {14.5, 5, 1.5}, 1.2},
                   {{14.5, 5, 1.5}, {14.5, 2, 3}, 1.2}};
    Stair escalator;
    escalator.id = "esc-1";
    escalator.kind = StairKind::Escalator;
    escalator.lowerFloor = "ground";
    escalator.upperFloor = "first";
    escalator.direction = EscalatorDirection::Down;
    escalator.quads = {{{17, 2, 0}, {17, 7, 3}, 1.0}};
    Stair ramp;
    ramp.id = "ramp-1";
    ramp.kind = StairKind::Ramp;
    ramp.lowerFloor = "ground";
    ramp.upperFloor = "first";
    ramp.quads = {{{22, 1, 0}, {25, 1, 0.3}, 1.5}};
    building.stairs = {stair, escalator, ramp};

    Elevator elevator;
    elevator.id = "lift-1";
    elevator.shaft = {{16.2, 9.2}, {17.8, 9.2}, {17.8, 10.8}, {16.2, 10.8}};
    elevator.floors = {"ground", "first"};
    building.elevators = {elevator};

    AccessPoint ap;
    ap.id = "ap-1";
    ap.name = "AP Hall";
    ap.floor = "ground";
    ap.position = Vec3{6, 3, 2.5};
    building.accessPoints = {ap};
    Beacon beacon;
    beacon.id = "beacon-1";
    beacon.name = "Beacon door";
    beacon.floor = "ground";
    beacon.position = {11, 1, 2};
    building.beacons = {beacon};
    return building;
}

}  // namespace libfloor::testing
