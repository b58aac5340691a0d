// SPDX-License-Identifier: GPL-3.0-or-later
#include "checks.hpp"

#include "polygon_checks.hpp"

#include <cstddef>
#include <set>

namespace libfloor::validation {

void checkElevators(ValidationContext& context) {
    const auto& elevators = context.building().elevators;
    for (std::size_t e = 0; e < elevators.size(); ++e) {
        const Elevator& elevator = elevators[e];
        const std::string pointer = "/elevators/" + std::to_string(e);
        const std::string owner = describe("elevator", elevator.id);
        checkPolygon(context, elevator.shaft, elevator.id, "the shaft of " + owner, pointer + "/shaft");
        std::set<std::string, std::less<>> served;
        for (std::size_t i = 0; i < elevator.floors.size(); ++i) {
            const std::string& floorId = elevator.floors[i];
            const std::string floorPointer = pointer + "/floors/" + std::to_string(i);
            if (!served.insert(floorId).second) {
                context.sink().report("elevator-duplicate-floor", elevator.id, floorPointer,
                                      owner + " lists floor '" + floorId + "' more than once.",
                                      "Delete the repeated entry.");
                continue;
            }
            checkFloorReference(context, floorId, true, elevator.id, owner, floorPointer);
        }
        if (served.size() < 2) {
            context.sink().report("elevator-too-few-floors", elevator.id, pointer + "/floors",
                                  owner + " serves " + std::to_string(served.size()) +
                                      (served.size() == 1 ? " floor" : " floors") +
                                      "; an elevator joins at least two.",
                                  "List every floor the elevator stops at, or delete it.");
        }
    }
}

}  // namespace libfloor::validation
