// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// One element of any kind, by value: what commands keep for undo and what the clipboard carries.

#include "core/element_kind.hpp"

#include <libfloor/model/building.hpp>

#include <cstddef>
#include <string>
#include <variant>

namespace libfloor::editor {

// The alternatives are in ElementKind order, so index() is the kind.
using ElementValue = std::variant<FloorPolygon, Wall, Door, Window, Room, PointOfInterest, Stair, Elevator,
                                  AccessPoint, Beacon, ReferenceMeasurement, GroundTruthPoint, ReferenceWalk>;

inline ElementKind kindOf(const ElementValue& value) { return static_cast<ElementKind>(value.index()); }

inline const std::string& idOf(const ElementValue& value) {
    return std::visit([](const auto& element) -> const std::string& { return element.id; }, value);
}

inline void setId(ElementValue& value, std::string id) {
    std::visit([&](auto& element) { element.id = std::move(id); }, value);
}

// A default-constructed element of a kind (the defaults of the model).
ElementValue defaultElement(ElementKind kind);

// An element together with where it sits: the floor id (floor elements), the wall id (doors,
// windows) or "" (building elements), and its index in that container.
struct PlacedElement {
    ElementValue value;
    std::string parentId;
    std::size_t index = 0;
};

}  // namespace libfloor::editor
