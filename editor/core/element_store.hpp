// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Finding, inserting, replacing and removing elements of a building by id. Ids are unique in
// the whole building, so an id alone names an element. Commands are built on these.

#include "core/element_value.hpp"

#include <libfloor/model/building.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::editor {

std::optional<PlacedElement> findElement(const Building& building, const std::string& id);

// Inserts at `element.index` of its parent's container (clamped to the end). False when the
// parent does not exist or the kind cannot live there.
bool insertElement(Building& building, const PlacedElement& element);

// Replaces the element now called `currentId` (the value may carry a new id). False when absent
// or when the value is of another kind.
bool replaceElement(Building& building, const std::string& currentId, const ElementValue& value);

// Removes and returns it; nullopt when absent.
std::optional<PlacedElement> takeElement(Building& building, const std::string& id);

// The floor an element is drawn on: its floor (floor elements), its wall's floor (doors, windows),
// its `floor` field (radio, measurements and walks), its lower floor (stairs), "" for elevators.
std::string floorOfElement(const Building& building, const ElementValue& value);

// Every element id of the building that sits on `floorId` in the sense above; elevators serving it.
std::vector<std::string> elementsOnFloor(const Building& building, const std::string& floorId);

// True when any element (or floor) already has this id.
bool idInUse(const Building& building, const std::string& id);

}  // namespace libfloor::editor
