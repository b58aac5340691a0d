// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

namespace libfloor::editor {

// What new elements get from the drawing toolbar (the property panel edits them afterwards).
struct DrawDefaults {
    double wallThickness = 0.2;
    WallMaterial wallMaterial = WallMaterial::Concrete;
    WallKind wallKind = WallKind::Wall;
    double doorWidth = 0.9;
    double windowWidth = 1.2;
    double stairWidth = 1.2;
    StairKind stairKind = StairKind::Stair;
    double accessPointHeight = 2.5;  // floor-local z of new access points
    double beaconHeight = 2.2;
    double phoneHeight = 1.2;        // references and ground-truth points
};

}  // namespace libfloor::editor
