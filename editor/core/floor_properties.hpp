// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

#include <optional>
#include <string>

namespace libfloor::editor {

// A floor without its elements: what the floors panel and background calibration change.
// The id is not here: other elements refer to floors by id, so it changes only through
// RenameFloorCommand, which rewrites those references too.
struct FloorProperties {
    std::string name;
    double elevation = 0.0;
    double height = 3.0;
    double slabThickness = 0.2;
    std::optional<FloorBackground> background;
    friend bool operator==(const FloorProperties&, const FloorProperties&) = default;
};

FloorProperties propertiesOf(const Floor& floor);
void applyProperties(Floor& floor, const FloorProperties& properties);

}  // namespace libfloor::editor
