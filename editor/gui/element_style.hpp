// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Colours of the plan, shared by the floor scene and the legend: wall materials come from
// libfloor's display palette so that the editor, the SVG and the glTF export agree.

#include "core/element_kind.hpp"

#include <libfloor/model/building.hpp>

#include <QColor>

namespace libfloor::editor {

QColor wallColour(WallMaterial material);
QColor kindColour(ElementKind kind);
inline QColor selectionColour() { return QColor(255, 140, 0); }

}  // namespace libfloor::editor
