// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The mapping file of `import geojson --mapping FILE.json`: which property of a plain GeoJSON
// feature says what it is, and which of its values mean wall, door, window, room, corridor,
// stair, elevator, furniture or ignore (docs/mapcompiler.md, "import geojson").

#include "geojson_source.hpp"

#include <map>
#include <optional>
#include <string>

namespace libfloor::geojson {

enum class FeatureRole { Wall, Door, Window, Room, Corridor, Stair, Elevator, Furniture, Outline, Ignore };

struct FeatureMapping {
    std::string file;                          // as shown in messages
    std::string property;                      // e.g. "type", "layer", "category"
    std::map<std::string, FeatureRole> values; // property value → role
    std::string stairLowerFloor;               // floor ids as the importer names them ("F0", "B1", ...)
    std::string stairUpperFloor;
};

// Reads and checks the file; nullopt after errors naming the file and the JSON pointer.
std::optional<FeatureMapping> readFeatureMapping(const std::string& path, ImportLog& log);

std::string_view roleName(FeatureRole role);

// The role a mapping names ("wall", "door", ...); nullopt for any other text.
std::optional<FeatureRole> roleNamed(std::string_view name);

// "wall, door, window, room, corridor, stair, elevator, furniture, outline, ignore"
std::string roleNames();

}  // namespace libfloor::geojson
