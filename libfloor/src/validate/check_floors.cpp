// SPDX-License-Identifier: GPL-3.0-or-later
#include "checks.hpp"

#include "polygon_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace libfloor::validation {
namespace {

std::string floorPointer(std::size_t f) { return "/floors/" + std::to_string(f); }

void checkBackground(ValidationContext& context, const Floor& floor, const std::string& pointer) {
    const FloorBackground& background = *floor.background;
    const std::string owner = "the background of " + describe("floor", floor.id);
    checkFinite(context, background.position, floor.id, pointer + "/position", "The position of " + owner);
    checkPositiveSize(context, background.width, floor.id, pointer + "/width", "The width of " + owner);
    checkPositiveSize(context, background.height, floor.id, pointer + "/height", "The height of " + owner);
    checkFinite(context, background.rotationDeg, floor.id, pointer + "/rotationDeg", "The rotation of " + owner);
    checkFinite(context, background.opacity, floor.id, pointer + "/opacity", "The opacity of " + owner);
}

// Floors are slices [elevation, elevation + height); two slices that overlap put one floor's
// walking surface inside the other's storey.
void checkElevationOverlaps(ValidationContext& context) {
    const auto& floors = context.building().floors;
    std::vector<std::size_t> order;
    for (std::size_t f = 0; f < floors.size(); ++f) {
        if (std::isfinite(floors[f].elevation) && std::isfinite(floors[f].height) && floors[f].height > 0.0) {
            order.push_back(f);
        }
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return floors[a].elevation < floors[b].elevation; });
    std::size_t highestReach = 0;  // of the floors seen so far, the one whose top is highest
    bool haveHighest = false;
    for (std::size_t f : order) {
        if (haveHighest) {
            const Floor& below = floors[highestReach];
            const double top = below.elevation + below.height;
            if (floors[f].elevation < top - 1e-9) {
                const std::size_t later = std::max(f, highestReach);
                const std::size_t earlier = std::min(f, highestReach);
                const Floor& a = floors[earlier];
                const Floor& b = floors[later];
                context.sink().report(
                    "floor-elevation-overlap", b.id, floorPointer(later),
                    describe("Floor", b.id) + " spans " + formatMetres(b.elevation) + " to " +
                        formatMetres(b.elevation + b.height) + ", overlapping " + describe("floor", a.id) + " (" +
                        formatMetres(a.elevation) + " to " + formatMetres(a.elevation + a.height) + ").",
                    "Check the elevations and heights: a floor's elevation plus its height should not exceed the "
                    "elevation of the floor above.");
            }
        }
        const double reach = floors[f].elevation + floors[f].height;
        if (!haveHighest || reach > floors[highestReach].elevation + floors[highestReach].height) {
            highestReach = f;
            haveHighest = true;
        }
    }
}

}  // namespace

void checkFloors(ValidationContext& context) {
    const auto& floors = context.building().floors;
    if (floors.empty()) {
        context.sink().report("building-without-floors", context.building().id, "/floors",
                              "The building has no floors, so there is nothing to compile.",
                              "Add at least one floor with an add polygon.");
    }
    for (std::size_t f = 0; f < floors.size(); ++f) {
        const Floor& floor = floors[f];
        const std::string pointer = floorPointer(f);
        const std::string owner = describe("floor", floor.id);
        checkFinite(context, floor.elevation, floor.id, pointer + "/elevation", "The elevation of " + owner);
        checkPositiveSize(context, floor.height, floor.id, pointer + "/height", "The height of " + owner);
        checkNonNegativeSize(context, floor.slabThickness, floor.id, pointer + "/slabThickness",
                             "The slab thickness of " + owner);

        const bool hasAddPolygon = std::any_of(floor.polygons.begin(), floor.polygons.end(),
                                               [](const FloorPolygon& p) { return p.role == PolygonRole::Add; });
        if (!hasAddPolygon) {
            context.sink().report("floor-without-area", floor.id, pointer,
                                  describe("Floor", floor.id) + " has no add polygon, so it has no walkable area.",
                                  "Draw the floor's outline as a polygon with role \"add\".");
        }
        for (std::size_t p = 0; p < floor.polygons.size(); ++p) {
            const FloorPolygon& polygon = floor.polygons[p];
            checkPolygon(context, polygon.points, polygon.id, describe("floor polygon", polygon.id),
                         pointer + "/polygons/" + std::to_string(p) + "/points");
        }
        for (std::size_t r = 0; r < floor.rooms.size(); ++r) {
            const Room& room = floor.rooms[r];
            checkPolygon(context, room.points, room.id, describe("room", room.id),
                         pointer + "/rooms/" + std::to_string(r) + "/points");
        }
        for (std::size_t p = 0; p < floor.pois.size(); ++p) {
            const PointOfInterest& poi = floor.pois[p];
            checkFinite(context, poi.position, poi.id, pointer + "/pois/" + std::to_string(p) + "/position",
                        "The position of " + describe("point of interest", poi.id));
        }
        if (floor.background) checkBackground(context, floor, pointer + "/background");
    }
    checkElevationOverlaps(context);
}

}  // namespace libfloor::validation
