// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/building_properties.hpp"

namespace libfloor::editor {

BuildingProperties propertiesOf(const Building& building) {
    return {building.name, building.northAngleDeg, building.groundAltitude, building.georeference};
}

void applyProperties(Building& building, const BuildingProperties& properties) {
    building.name = properties.name;
    building.northAngleDeg = properties.northAngleDeg;
    building.groundAltitude = properties.groundAltitude;
    building.georeference = properties.georeference;
}

}  // namespace libfloor::editor
