// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/building.hpp>

#include <algorithm>

namespace libfloor {

const Floor* findFloor(const Building& building, const std::string& floorId) {
    auto it = std::find_if(building.floors.begin(), building.floors.end(),
                           [&](const Floor& floor) { return floor.id == floorId; });
    return it == building.floors.end() ? nullptr : &*it;
}

Floor* findFloor(Building& building, const std::string& floorId) {
    return const_cast<Floor*>(findFloor(static_cast<const Building&>(building), floorId));
}

}  // namespace libfloor
