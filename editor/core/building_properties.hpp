// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

#include <string>

namespace libfloor::editor {

// The building without its floors and elements: what the property panel shows when nothing
// is selected. The id is not here: the file's identity stays fixed while editing.
struct BuildingProperties {
    std::string name;
    double northAngleDeg = 0.0;
    double groundAltitude = 0.0;
    Georeference georeference;
    friend bool operator==(const BuildingProperties&, const BuildingProperties&) = default;
};

BuildingProperties propertiesOf(const Building& building);
void applyProperties(Building& building, const BuildingProperties& properties);

}  // namespace libfloor::editor
