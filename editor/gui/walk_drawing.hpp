// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// How a reference walk looks in the plan: a translucent band along its waypoints with a dot on
// each (the selectable shape) and a thin dashed centre line. Its id, beside the first waypoint,
// is a plan label that the scene places with the others (FloorScene), so it is not drawn here.

#include <libfloor/model/building.hpp>

#include <QGraphicsScene>

namespace libfloor::editor {

// Radius of the dot on each waypoint (metres), which the walk's label sits beside.
inline constexpr double kWalkDotRadius = 0.14;

// Adds the walk's items at `z`; returns the selectable item (it carries the walk's id under
// FloorScene::kIdRole), nullptr for a walk without waypoints.
QGraphicsItem* addWalkDrawing(QGraphicsScene& scene, const ReferenceWalk& walk, double z);

}  // namespace libfloor::editor
