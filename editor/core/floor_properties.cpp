// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/floor_properties.hpp"

namespace libfloor::editor {

FloorProperties propertiesOf(const Floor& floor) {
    return {floor.name, floor.elevation, floor.height, floor.slabThickness, floor.background};
}

void applyProperties(Floor& floor, const FloorProperties& properties) {
    floor.name = properties.name;
    floor.elevation = properties.elevation;
    floor.height = properties.height;
    floor.slabThickness = properties.slabThickness;
    floor.background = properties.background;
}

}  // namespace libfloor::editor
