// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace libfloor::editor {

// Every kind of building element the editor can select, add, change and remove. Floors are
// edited through their own commands (they hold the other elements).
enum class ElementKind {
    FloorPolygon,
    Wall,
    Door,
    Window,
    Room,
    Poi,
    Stair,
    Elevator,
    AccessPoint,
    Beacon,
    Reference,
    GroundTruth,
    Walk,  // a reference walk: waypoints with times and the scans made along them
};

// The kebab-case name used in scripts and the user interface: "floor-polygon", "wall", ...
std::string_view toString(ElementKind kind);
std::optional<ElementKind> elementKindFromString(std::string_view name);
std::span<const ElementKind> allElementKinds();

// Where an element of this kind lives: on a floor, on a wall (doors, windows), or in the building.
enum class ElementParent { Floor, Wall, Building };
ElementParent parentOf(ElementKind kind);

// The prefix of fresh ids, as the samples name elements: "wall", "door", "ap", "ref", "gt", ...
// Elements on a floor (and doors, windows) get "<floor id>-" in front (see freshElementId).
std::string_view idPrefix(ElementKind kind);

}  // namespace libfloor::editor
