// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Walls along imported boundaries, each piece once, and doors placed on them. Adjacent units
// share their boundary: without splitting and deduplication every shared edge would become two
// walls on top of each other.

#include <libfloor/model/building.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::geojson {

struct WallSegment {
    Vec2 start;
    Vec2 end;
    WallMaterial material = WallMaterial::Drywall;
};

// Splits every segment where an end of another segment lies on it (within 1 mm), keeps each
// resulting piece once (either direction; the first one seen wins), drops pieces under 2 cm and
// appends them to the floor as "<floor>-wall-<n>", n counting from 1 in segment order.
void addWalls(const std::vector<WallSegment>& segments, double thickness, Floor& floor);

struct DoorPlacement {
    std::optional<std::string> wallId;  // unset: not placed, `problem` says why
    std::string problem;
    bool narrowed = false;  // the opening ran past the wall's ends; the door was cut to the wall
};

// Puts `door` (its id, name, kind and access set) on the wall of `floor` that the opening
// from `a` to `b` lies on: both ends within `tolerance` of the wall's line, overlapping it
// the most. Width = the opening's length (cut to the wall), offset = where it starts.
DoorPlacement placeDoor(Floor& floor, Vec2 a, Vec2 b, Door door, double tolerance);

}  // namespace libfloor::geojson
