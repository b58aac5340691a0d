// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A small building that passes validation without a single diagnostic; each test breaks one
// thing in it and checks what validateBuilding says.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace libfloor::test_support {

inline Building cleanBuilding() {
    Building b;
    b.id = "bldg";
    b.name = "Test building";
    b.georeference.origin = GeoOrigin{.latitude = 49.0, .longitude = 12.1, .altitude = 330.0, .local = {}, .rotationDeg = 10.0};
    for (int level = 0; level < 2; ++level) {
        const std::string suffix = std::to_string(level);
        Floor floor;
        floor.id = "f" + suffix;
        floor.elevation = 3.0 * level;
        floor.height = 3.0;
        floor.polygons.push_back(FloorPolygon{.id = "outline-" + suffix, .points = {{0, 0}, {20, 0}, {20, 10}, {0, 10}}});
        floor.polygons.push_back(FloorPolygon{
            .id = "stairwell-" + suffix, .role = PolygonRole::Remove, .points = {{1, 1}, {5, 1}, {5, 3}, {1, 3}}});
        Wall wall{.id = "wall-" + suffix + "-a", .start = {0, 0}, .end = {10, 0}};
        wall.doors.push_back(Door{.id = "door-" + suffix, .offset = 1.0, .width = 0.9, .height = 2.1});
        wall.windows.push_back(Window{.id = "window-" + suffix, .offset = 3.0, .width = 1.2, .sill = 0.9, .height = 1.2});
        floor.walls.push_back(wall);
        floor.walls.push_back(Wall{.id = "wall-" + suffix + "-b", .start = {10, 0}, .end = {10, 10}});
        floor.walls.push_back(Wall{.id = "pillar-" + suffix, .start = {15, 5}, .end = {15.3, 5}, .thickness = 0.4,
                                   .kind = WallKind::Pillar});
        floor.rooms.push_back(Room{.id = "room-" + suffix, .points = {{6, 1}, {9, 1}, {9, 4}, {6, 4}}});
        floor.pois.push_back(PointOfInterest{.id = "poi-" + suffix, .position = {7, 2}});
        b.floors.push_back(floor);
    }
    Stair stair{.id = "stair-1", .lowerFloor = "f0", .upperFloor = "f1"};
    stair.quads.push_back(StairQuad{.start = {1, 2, 0}, .end = {3, 2, 1.5}, .width = 1.2});  // 36.9 degrees
    stair.quads.push_back(StairQuad{.start = {3, 2, 1.5}, .end = {4, 2, 1.5}, .width = 1.2});  // landing
    stair.quads.push_back(StairQuad{.start = {4, 2, 1.5}, .end = {6, 2, 3.0}, .width = 1.2});
    b.stairs.push_back(stair);
    Stair ramp{.id = "ramp-1", .kind = StairKind::Ramp, .lowerFloor = "f0", .upperFloor = "f1"};
    ramp.quads.push_back(StairQuad{.start = {0, 8, 0}, .end = {40, 8, 3.0}, .width = 1.5});  // 7.5 %
    b.stairs.push_back(ramp);
    b.elevators.push_back(Elevator{.id = "lift-1", .shaft = {{18, 8}, {19.5, 8}, {19.5, 9.5}, {18, 9.5}},
                                   .floors = {"f0", "f1"}});
    b.accessPoints.push_back(AccessPoint{.id = "ap-1", .bssids = {"00:11:22:33:44:55", "00:11:22:33:44:56"},
                                         .floor = "f0", .position = Vec3{5, 5, 2.5}});
    b.accessPoints.push_back(AccessPoint{.id = "ap-2", .bssids = {"aa:bb:cc:dd:ee:ff"}});  // position to be estimated
    b.beacons.push_back(Beacon{.id = "beacon-1", .uuid = "f7826da6-4fa2-4e98-8024-bc5b71e0893e", .major = 1,
                               .minor = 2, .floor = "f1", .position = {3, 3, 2}});
    b.beacons.push_back(Beacon{.id = "beacon-2", .mac = "c0:ff:ee:00:00:01", .floor = "f0", .position = {4, 4, 2}});
    ReferenceMeasurement ref{.id = "ref-1", .floor = "f0", .position = {2, 2, 1.2}};
    ref.scans.push_back(WifiScan{.timeMs = 1000, .readings = {{"00:11:22:33:44:55", -60.0, 2412}}});
    b.references.push_back(ref);
    ReferenceWalk walk{.id = "walk-1", .floor = "f1", .waypoints = {{0, {1, 1}}, {10000, {11, 1}}}};
    walk.scans.push_back(WifiScan{.timeMs = 5000, .readings = {{"aa:bb:cc:dd:ee:ff", -70.0, 5180}}});
    b.walks.push_back(walk);
    b.groundTruth.push_back(GroundTruthPoint{.id = "gt-1", .floor = "f0", .position = {8, 8, 0}});
    return b;
}

// The diagnostics with this code.
inline std::vector<Diagnostic> withCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    std::vector<Diagnostic> found;
    std::copy_if(diagnostics.begin(), diagnostics.end(), std::back_inserter(found),
                 [&](const Diagnostic& d) { return d.code == code; });
    return found;
}

// Every diagnostic on one line each, for failure messages.
inline std::string dump(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) text += formatDiagnostic(d, "building") + "\n";
    return text;
}

// Succeeds when a diagnostic with this code, element id and pointer is present.
inline ::testing::AssertionResult hasDiagnostic(const std::vector<Diagnostic>& diagnostics, const std::string& code,
                                                const std::string& elementId, const std::string& pointer) {
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code && d.elementId == elementId && d.pointer == pointer) {
            if (d.message.empty() || d.hint.empty()) {
                return ::testing::AssertionFailure() << "[" << code << "] has no message or hint";
            }
            return ::testing::AssertionSuccess();
        }
    }
    return ::testing::AssertionFailure() << "no [" << code << "] for '" << elementId << "' at " << pointer
                                         << "; got:\n" << dump(diagnostics);
}

}  // namespace libfloor::test_support
