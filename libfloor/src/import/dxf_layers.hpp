// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The layers mapping of `import dxf --layers FILE.json`: which DXF layer names mean wall, door,
// window, room, corridor, stair, elevator, furniture, outline or ignore (the roles of the
// GeoJSON mapping, feature_mapping.hpp), e.g. {"layers": {"A-WALL": "wall", "A-DOOR": "door"}}.

#include "feature_mapping.hpp"

#include <optional>
#include <string>

namespace libfloor::dxf {

// A FeatureMapping over the property "layer"; nullopt after errors naming the file and the
// JSON pointer of each bad member.
std::optional<geojson::FeatureMapping> readLayerMapping(const std::string& path, geojson::ImportLog& log);

}  // namespace libfloor::dxf
