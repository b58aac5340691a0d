// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The editable properties of each element kind and of floors, as text: the property panel
// shows and edits them, edit scripts set them ("thickness=0.3"). One table per kind keeps the
// panel, the scripts and the undo commands in agreement.
//
// Text forms: numbers in the shortest form that reads back exactly; booleans "true"/"false";
// enums by their file names ("drywall"); a point "x, y" (or "x, y, z"); a point list
// "x, y; x, y; ..."; a text list "a, b"; stair quads "sx, sy, sz, ex, ey, ez, width; ...";
// walk waypoints "t_ms: x, y; t_ms: x, y; ..." (whole milliseconds, strictly ascending);
// an access point's Wi-Fi models "ldc: p0=-41.2, gamma=2.3, floor=-14.1, wall.concrete=-6; ld: ..."
// (wifi_model_text.hpp: keys, defaults, and how fields the text does not show are kept).
// An empty text unsets an optional value (and empties a list). A walk's "scans" shows their
// count and is read-only: no edit touches the scans.

#include "core/building_properties.hpp"
#include "core/element_value.hpp"
#include "core/floor_properties.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor::editor {

enum class PropertyType {
    Text,
    Number,
    OptionalNumber,
    OptionalInteger,
    Bool,
    Choice,     // one of `choices`
    FloorRef,   // the id of a floor
    Point,
    Point3,
    OptionalPoint3,
    Points,
    TextList,
    StairQuads,
    Waypoints,
    WifiModels,
};

struct PropertyInfo {
    std::string key;    // "thickness", "access.wheelchair", "background.opacity"
    PropertyType type = PropertyType::Text;
    std::vector<std::string> choices;  // Choice only
    bool readOnly = false;             // shown, not editable
};

std::vector<PropertyInfo> elementProperties(ElementKind kind);
std::vector<PropertyInfo> floorProperties();
std::vector<PropertyInfo> buildingProperties();

// nullopt when the kind has no such property.
std::optional<std::string> elementProperty(const ElementValue& value, std::string_view key);
std::optional<std::string> floorProperty(const FloorProperties& floor, std::string_view key);
std::optional<std::string> buildingProperty(const BuildingProperties& building, std::string_view key);

// Sets a property from text. Returns "" on success, otherwise a message saying what is wrong
// with the text (the value is then unchanged). Ids are only checked for being non-empty here.
std::string setElementProperty(ElementValue& value, std::string_view key, std::string_view text);
std::string setFloorProperty(FloorProperties& floor, std::string_view key, std::string_view text);
std::string setBuildingProperty(BuildingProperties& building, std::string_view key, std::string_view text);

// Shortest text that reads back to the same double.
std::string formatNumber(double value);

}  // namespace libfloor::editor
