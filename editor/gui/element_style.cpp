// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/element_style.hpp"

#include <libfloor/export/display_palette.hpp>

namespace libfloor::editor {

QColor wallColour(WallMaterial material) {
    const DisplayMaterial look = displayMaterial(material);
    return QColor(look.colour.red, look.colour.green, look.colour.blue);
}

QColor kindColour(ElementKind kind) {
    switch (kind) {
    case ElementKind::FloorPolygon: return QColor(245, 242, 235);
    case ElementKind::Room: return QColor(120, 160, 210);
    case ElementKind::Door: return QColor(150, 90, 40);
    case ElementKind::Window: return QColor(70, 170, 220);
    case ElementKind::Poi: return QColor(200, 50, 120);
    case ElementKind::Stair: return QColor(140, 110, 200);
    case ElementKind::Elevator: return QColor(90, 90, 90);
    case ElementKind::AccessPoint: return QColor(220, 40, 40);
    case ElementKind::Beacon: return QColor(30, 140, 60);
    case ElementKind::Reference: return QColor(40, 90, 200);
    case ElementKind::GroundTruth: return QColor(230, 160, 0);
    case ElementKind::Walk: return QColor(0, 140, 150);
    case ElementKind::Wall: break;
    }
    return QColor(60, 60, 60);
}

}  // namespace libfloor::editor
