// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the floorplan reader and the validator on arbitrary text, then, for a small
// building the validator accepts without an error, the map build up to the walkable surface.
// None may crash, hang or trip a sanitizer; every diagnostic names a code, a document the reader
// refuses carries an error saying why, and the walkable surface keeps the promises of
// libfloor/nav/walkable_surface.hpp that can be checked cheaply (regions on known floors, made of
// finite corners; two joints per stair).

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/validate/validate.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace {

void require(bool promise) {
    if (!promise) std::abort();
}

void requireNamed(const std::vector<libfloor::Diagnostic>& diagnostics) {
    for (const libfloor::Diagnostic& d : diagnostics) require(!d.code.empty() && !d.message.empty());
}

// The walkable surface is built only for buildings this small: the Booleans' cost grows with the
// corners, and a fuzzing run must stay at thousands of inputs a second (docs/fuzzing.md).
constexpr std::size_t kMaxCornersForSurface = 64;

std::size_t cornerCount(const libfloor::Building& building) {
    std::size_t corners = 0;
    for (const libfloor::Floor& floor : building.floors) {
        for (const libfloor::FloorPolygon& polygon : floor.polygons) corners += polygon.points.size();
        for (const libfloor::Room& room : floor.rooms) corners += room.points.size();
        corners += 2 * floor.walls.size();
    }
    for (const libfloor::Stair& stair : building.stairs) corners += 4 * stair.quads.size();
    for (const libfloor::Elevator& elevator : building.elevators) corners += elevator.shaft.size();
    return corners;
}

bool finite(libfloor::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void checkSurface(const libfloor::Building& building, const libfloor::WalkableSurface& surface) {
    requireNamed(surface.diagnostics);
    std::set<std::string> floorIds;
    for (const libfloor::Floor& floor : building.floors) floorIds.insert(floor.id);
    for (const libfloor::SurfaceRegion& region : surface.regions) {
        require(floorIds.count(region.floorId) == 1);
        require(!region.elementId.empty());
        require(region.area.outer.size() >= 3);
        for (libfloor::Vec2 p : region.area.outer) require(finite(p));
        for (const std::vector<libfloor::Vec2>& hole : region.area.holes) {
            require(hole.size() >= 3);
            for (libfloor::Vec2 p : hole) require(finite(p));
        }
        require(std::isfinite(region.z));
        if (region.slope) {
            for (const libfloor::Vec3& corner : *region.slope) require(std::isfinite(corner.x) && std::isfinite(corner.y) && std::isfinite(corner.z));
        }
    }
    require(surface.joints.size() == 2 * building.stairs.size());
    for (const libfloor::SurfaceJoint& joint : surface.joints) {
        require(floorIds.count(joint.floorId) == 1);
        require(finite(joint.a) && finite(joint.b) && std::isfinite(joint.z));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const libfloor::LoadResult loaded = libfloor::parseFloorplan(text);
    requireNamed(loaded.diagnostics);
    if (!loaded.building) {
        require(libfloor::hasErrors(loaded.diagnostics));
        return 0;
    }
    const std::vector<libfloor::Diagnostic> findings = libfloor::validateBuilding(*loaded.building);
    requireNamed(findings);
    if (libfloor::hasErrors(findings) || cornerCount(*loaded.building) > kMaxCornersForSurface) return 0;
    checkSurface(*loaded.building, libfloor::computeWalkableSurface(*loaded.building));
    return 0;
}
