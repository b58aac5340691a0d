// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace libfloor;
using namespace libfloor::test;

namespace {

FloorPolygon polygon(std::string id, PolygonRole role, std::vector<Vec2> points) {
    FloorPolygon p;
    p.id = std::move(id);
    p.role = role;
    p.points = std::move(points);
    return p;
}

Floor floorAt(std::string id, double elevation) {
    Floor floor;
    floor.id = std::move(id);
    floor.elevation = elevation;
    floor.polygons.push_back(polygon(floor.id + "-area", PolygonRole::Add, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
    return floor;
}

double areaFacingUp(const MeshPart& part) {
    double area = 0.0;
    for (const auto& t : part.triangles) {
        const Vec3 n = cross(part.vertices[t[1]] - part.vertices[t[0]], part.vertices[t[2]] - part.vertices[t[0]]);
        if (n.z > 0.0) area += 0.5 * n.z;
    }
    return area;
}

const MeshPart* findPart(const BuildingMesh& mesh, MeshClass meshClass) {
    for (const MeshPart& part : mesh.parts) {
        if (part.meshClass == meshClass) return &part;
    }
    return nullptr;
}

}  // namespace

TEST(SlabMesh, HoleIsCutAndAreaMatches) {
    Building building;
    Floor floor = floorAt("f0", 0.0);
    // Clockwise on purpose: orientation of the author's polygons does not matter.
    floor.polygons.push_back(polygon("well", PolygonRole::Remove, {{2, 2}, {2, 5}, {4, 5}, {4, 2}}));
    floor.polygons.push_back(polygon("annex", PolygonRole::Add, {{10, 0}, {12, 0}, {12, 4}, {10, 4}}));
    building.floors.push_back(floor);
    const BuildingMesh mesh = buildBuildingMesh(building);
    const MeshPart* slab = findPart(mesh, MeshClass::Slab);
    ASSERT_NE(slab, nullptr);
    EXPECT_NEAR(areaFacingUp(*slab), 100.0 - 6.0 + 8.0, 1e-9);
    EXPECT_EQ(closednessProblem(*slab), "");
    EXPECT_NEAR(signedVolume(*slab), (100.0 - 6.0 + 8.0) * 0.2, 1e-9);
    for (const Vec3& v : slab->vertices) EXPECT_TRUE(v.z == 0.0 || v.z == -0.2);
}

TEST(SlabMesh, SelfIntersectingPolygonIsReported) {
    Building building;
    Floor floor = floorAt("f0", 0.0);
    floor.polygons.push_back(polygon("bow", PolygonRole::Add, {{20, 0}, {22, 2}, {22, 0}, {20, 2}}));
    building.floors.push_back(floor);
    const BuildingMesh mesh = buildBuildingMesh(building);
    ASSERT_EQ(mesh.diagnostics.size(), 1u);
    EXPECT_EQ(mesh.diagnostics[0].code, "polygon-not-simple");
    EXPECT_EQ(mesh.diagnostics[0].elementId, "bow");
    EXPECT_EQ(mesh.diagnostics[0].pointer, "/floors/0/polygons/1");
    EXPECT_NEAR(areaFacingUp(*findPart(mesh, MeshClass::Slab)), 100.0, 1e-9);
}

Building twoFloors() {
    Building building;
    building.floors.push_back(floorAt("f0", 0.0));
    building.floors.push_back(floorAt("f1", 3.0));
    return building;
}

// Boxes of a stair part: 8 own vertices and 12 triangles each.
std::size_t boxCount(const MeshPart& part) {
    EXPECT_EQ(part.vertices.size() % 8, 0u);
    EXPECT_EQ(part.triangles.size(), part.vertices.size() / 8 * 12);
    return part.triangles.size() / 12;
}

// Each box on its own is closed: check by splitting the part into 8-vertex groups.
void expectClosedBoxes(const MeshPart& part) {
    for (std::size_t box = 0; box * 12 < part.triangles.size(); ++box) {
        MeshPart one;
        for (std::size_t t = box * 12; t < box * 12 + 12; ++t) one.triangles.push_back(part.triangles[t]);
        one.vertices = part.vertices;
        EXPECT_EQ(closednessProblem(one), "") << "box " << box;
        EXPECT_GT(signedVolume(one), 0.0) << "box " << box;
    }
}

TEST(StairMesh, TreadCountIsRunOverTreadDepthRoundedUp) {
    Building building = twoFloors();
    Stair stair;
    stair.id = "s";
    stair.lowerFloor = "f0";
    stair.upperFloor = "f1";
    stair.treadDepth = 0.28;
    // Typical stair: slope up to half height, landing, slope back.
    stair.quads = {{{0, 0, 0}, {2.1, 0, 1.5}, 1.2}, {{2.1, 0, 1.5}, {3.3, 0, 1.5}, 1.2}, {{3.3, 0, 1.5}, {3.3, 2.0, 3.0}, 1.2}};
    building.stairs.push_back(stair);
    // The stairwell: without it the last tread would lie in f1's slab, whose top it is.
    building.floors[1].polygons.push_back(polygon("well", PolygonRole::Remove, {{0, 0}, {4, 0}, {4, 2}, {0, 2}}));
    const BuildingMesh mesh = buildBuildingMesh(building);
    const MeshPart* part = findPart(mesh, MeshClass::Stair);
    ASSERT_NE(part, nullptr);
    EXPECT_EQ(part->floorId, "f0");
    // ceil(2.1 / 0.28) = 8 treads, one landing box, ceil(2.0 / 0.28) = 8 treads.
    const std::size_t boxes = boxCount(*part);
    EXPECT_EQ(boxes, static_cast<std::size_t>(std::ceil(2.1 / 0.28) + 1 + std::ceil(2.0 / 0.28)));
    expectClosedBoxes(*part);
    double top = -1.0;
    for (const Vec3& v : part->vertices) top = std::max(top, v.z);
    EXPECT_DOUBLE_EQ(top, 3.0);
}

TEST(StairMesh, LastTreadOnTheUpperSlabIsLeftToTheSlab) {
    Building building = twoFloors();
    building.floors[1].polygons.push_back(polygon("well", PolygonRole::Remove, {{0, 0}, {2.7, 0}, {2.7, 2}, {0, 2}}));
    Stair stair;
    stair.id = "s";
    stair.lowerFloor = "f0";
    stair.upperFloor = "f1";
    stair.treadDepth = 0.3;
    stair.quads = {{{0, 1, 0}, {3.0, 1, 3.0}, 1.0}};  // ten treads, the last (x 2.7 … 3.0) over f1's slab
    building.stairs.push_back(stair);
    const MeshPart* part = findPart(buildBuildingMesh(building), MeshClass::Stair);
    ASSERT_NE(part, nullptr);
    EXPECT_EQ(boxCount(*part), 9u);
    double top = -1.0;
    double far = -1.0;
    for (const Vec3& v : part->vertices) {
        top = std::max(top, v.z);
        far = std::max(far, v.x);
    }
    EXPECT_NEAR(top, 2.7, 1e-12);
    EXPECT_NEAR(far, 2.7, 1e-12);
    GeometryOptions plain;
    plain.clearOfSlabTops = false;
    const MeshPart* whole = findPart(buildBuildingMesh(building, plain), MeshClass::Stair);
    ASSERT_NE(whole, nullptr);
    EXPECT_EQ(boxCount(*whole), 10u);
}

TEST(StairMesh, StraightStairOfTenTreads) {
    Building building = twoFloors();
    Stair stair;
    stair.id = "s";
    stair.lowerFloor = "f1";
    stair.treadDepth = 0.3;
    stair.quads = {{{0, 0, 0}, {0, 3.0, 2.0}, 1.0}};
    building.stairs.push_back(stair);
    const BuildingMesh mesh = buildBuildingMesh(building);
    const MeshPart* part = findPart(mesh, MeshClass::Stair);
    ASSERT_NE(part, nullptr);
    EXPECT_EQ(boxCount(*part), 10u);
    EXPECT_EQ(part->vertices.size(), 80u);
    expectClosedBoxes(*part);
    // z relative to the lower floor (f1 at 3 m): the first tread is one riser above it.
    double low = 1e9;
    for (const Vec3& v : part->vertices) low = std::min(low, v.z);
    EXPECT_DOUBLE_EQ(low, 3.0);
}

TEST(StairMesh, SpiralChainHasNoGaps) {
    Building building = twoFloors();
    Stair stair;
    stair.id = "spiral";
    stair.lowerFloor = "f0";
    const int segments = 12;
    for (int i = 0; i < segments; ++i) {
        const double a0 = 2 * M_PI * i / segments;
        const double a1 = 2 * M_PI * (i + 1) / segments * 0.999;
        const double z0 = 3.0 * i / segments;
        const double z1 = 3.0 * (i + 1) / segments;
        const Vec3 start{2 * std::cos(a0), 2 * std::sin(a0), z0};
        const Vec3 end{2 * std::cos(a1), 2 * std::sin(a1), z1};
        stair.quads.push_back({i == 0 ? start : stair.quads.back().end, end, 1.0});
    }
    building.stairs.push_back(stair);
    // The stairwell, so that the last tread stays a whole box (not cut by f1's slab).
    building.floors[1].polygons.push_back(polygon("well", PolygonRole::Remove, {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}}));
    const BuildingMesh mesh = buildBuildingMesh(building);
    const MeshPart* part = findPart(mesh, MeshClass::Stair);
    ASSERT_NE(part, nullptr);
    expectClosedBoxes(*part);
    EXPECT_FALSE(hasNaN(*part));
}

TEST(StairMesh, RampAndEscalatorAreSlopedSolids) {
    Building building = twoFloors();
    Stair ramp;
    ramp.id = "r";
    ramp.kind = StairKind::Ramp;
    ramp.lowerFloor = "f0";
    ramp.quads = {{{0, 0, 0}, {6, 0, 1.5}, 1.5}, {{6, 0, 1.5}, {6, 6, 3.0}, 1.5}};
    Stair escalator = ramp;
    escalator.id = "e";
    escalator.kind = StairKind::Escalator;
    escalator.quads = {{{0, 5, 0}, {6, 5, 3.0}, 1.0}};
    Stair broken = ramp;
    broken.id = "x";
    broken.lowerFloor = "nowhere";
    building.stairs = {ramp, escalator, broken};
    const BuildingMesh mesh = buildBuildingMesh(building);
    const MeshPart* rampPart = findPart(mesh, MeshClass::Stair);
    const MeshPart* escalatorPart = findPart(mesh, MeshClass::Escalator);
    ASSERT_NE(rampPart, nullptr);
    ASSERT_NE(escalatorPart, nullptr);
    EXPECT_EQ(boxCount(*rampPart), 2u);
    EXPECT_EQ(boxCount(*escalatorPart), 1u);
    expectClosedBoxes(*rampPart);
    expectClosedBoxes(*escalatorPart);
    EXPECT_NEAR(signedVolume(*escalatorPart), std::sqrt(36.0) * 1.0 * 1.0, 1e-9);
    ASSERT_EQ(mesh.diagnostics.size(), 1u);
    EXPECT_EQ(mesh.diagnostics[0].code, "stair-unknown-floor");
    EXPECT_EQ(mesh.diagnostics[0].elementId, "x");
    EXPECT_EQ(mesh.diagnostics[0].pointer, "/stairs/2/lowerFloor");
}

TEST(ElevatorMesh, HollowShaftSpansServedFloorsAndCutsSlabs) {
    Building building = twoFloors();
    building.floors.push_back(floorAt("f2", 6.0));
    Elevator elevator;
    elevator.id = "lift";
    elevator.shaft = {{6, 6}, {8, 6}, {8, 8}, {6, 8}};
    elevator.floors = {"f0", "f1"};
    building.elevators.push_back(elevator);
    const BuildingMesh mesh = buildBuildingMesh(building);
    const MeshPart* shaft = findPart(mesh, MeshClass::Elevator);
    ASSERT_NE(shaft, nullptr);
    EXPECT_EQ(shaft->floorId, "f0");
    EXPECT_EQ(closednessProblem(*shaft), "");
    // Outer 2 x 2 x 6 minus cavity 1.8 x 1.8 x 5.8.
    EXPECT_NEAR(signedVolume(*shaft), 24.0 - 1.8 * 1.8 * 5.8, 1e-9);
    std::vector<double> slabAreas;
    for (const MeshPart& part : mesh.parts) {
        if (part.meshClass == MeshClass::Slab) slabAreas.push_back(areaFacingUp(part));
    }
    ASSERT_EQ(slabAreas.size(), 3u);
    EXPECT_NEAR(slabAreas[0], 100.0, 1e-9);  // the shaft stands on the lowest slab
    EXPECT_NEAR(slabAreas[1], 96.0, 1e-9);   // and passes through the next
    EXPECT_NEAR(slabAreas[2], 96.0, 1e-9);   // its roof sits in the slab above
}
