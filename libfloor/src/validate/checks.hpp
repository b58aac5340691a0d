// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The validation stages, one per part of the model; validateBuilding runs them all and sorts
// what they report into file order.

#include "validation_context.hpp"

namespace libfloor::validation {

void checkIds(ValidationContext& context);
void checkFloors(ValidationContext& context);        // floors, their polygons, rooms, pois, backgrounds
void checkWalls(ValidationContext& context);         // walls with their doors and windows
void checkStairs(ValidationContext& context);        // stairs, escalators, ramps
void checkElevators(ValidationContext& context);
void checkRadio(ValidationContext& context);         // access points and beacons
void checkMeasurements(ValidationContext& context);  // references, walks, ground truth
void checkGeoreference(ValidationContext& context);

}  // namespace libfloor::validation
