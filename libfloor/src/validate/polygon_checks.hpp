// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "validation_context.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace libfloor::validation {

// The checks every polygon of the model gets (floor polygons, rooms, elevator shafts): finite
// points, no repeats, at least three distinct points, non-zero area, no crossing edges.
// `pointsPointer` is where the point list sits, e.g. "/floors/0/rooms/2/points".
void checkPolygon(ValidationContext& context, const std::vector<Vec2>& points, const std::string& ownerId,
                  std::string_view owner, const std::string& pointsPointer);

}  // namespace libfloor::validation
