// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Copy and paste as text: the copied elements travel as a small floorplan document (the
// source format, so the clipboard can be read, and pasted into another editor window).

#include "core/element_value.hpp"

#include <libfloor/model/building.hpp>

#include <string>
#include <vector>

namespace libfloor::editor {

// A floorplan document holding the elements `ids` of `building`, as seen on `floorId`. Doors
// and windows come with their wall (one selected alone is left out); unknown ids are ignored.
std::string copyElements(const Building& building, const std::string& floorId, const std::vector<std::string>& ids);

// The floor the copied elements were seen on; "" when the text is not copied elements.
std::string copiedFromFloor(const std::string& text);

struct PasteResult {
    std::vector<PlacedElement> elements;  // ready for AddElementsCommand, appended to their containers
    std::string error;                    // set when the text cannot be pasted
};

// The elements of a copied document with fresh ids, moved by `offset`, placed on `floorId`:
// floor elements go onto that floor; radio and measurements get it as their floor; stairs
// are shifted by as many floors as lie between the copied floor and `floorId`.
PasteResult pasteElements(const Building& building, const std::string& text, const std::string& floorId, Vec2 offset);

}  // namespace libfloor::editor
