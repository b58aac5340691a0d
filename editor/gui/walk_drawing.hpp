// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// How a reference walk looks in the plan: a translucent band along its waypoints with a dot on
// each (the selectable shape), a thin dashed centre line and its id beside the first waypoint.

#include <libfloor/model/building.hpp>

#include <QGraphicsScene>

namespace libfloor::editor {

// Adds the walk's items at `z` (its label at `labelZ`); returns the selectable item (it carries
// the walk's id under FloorScene::kIdRole), nullptr for a walk without waypoints.
QGraphicsItem* addWalkDrawing(QGraphicsScene& scene, const ReferenceWalk& walk, double z, double labelZ);

}  // namespace libfloor::editor
