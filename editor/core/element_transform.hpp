// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Moving and rotating elements in the plan. Doors and windows live on their wall: they slide
// along it by the part of the movement parallel to the wall, stay inside it, and follow their
// wall when it moves or turns.

#include "core/element_value.hpp"

#include <libfloor/model/building.hpp>

namespace libfloor::editor {

// `building` supplies the wall of a door or window.
ElementValue translated(const Building& building, const ElementValue& value, Vec2 delta);

// Counter-clockwise by `degrees` about `centre`.
ElementValue rotated(const ElementValue& value, Vec2 centre, double degrees);

// Every 2D point that defines the element (for bounding boxes, rotation centres and snapping).
std::vector<Vec2> outlinePoints(const Building& building, const ElementValue& value);

}  // namespace libfloor::editor
