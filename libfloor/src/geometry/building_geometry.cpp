// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/geometry/building_geometry.hpp>

#include <stdexcept>
#include <string>

namespace libfloor {

BuildingGeometry computeBuildingGeometry(const Building& building, const WorkProgress& progress) {
    BuildingGeometry geometry;
    geometry.floors.reserve(building.floors.size());
    const auto floorCount = static_cast<double>(building.floors.size());
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        geometry.floors.push_back(computeWallFootprints(building.floors[f], "/floors/" + std::to_string(f)));
        progress.checkpoint(static_cast<double>(f + 1) / floorCount);
    }
    return geometry;
}

const FloorFootprints& floorFootprints(const BuildingGeometry& geometry, const Building& building, std::size_t index) {
    if (geometry.floors.size() != building.floors.size())
        throw std::invalid_argument("building geometry of " + std::to_string(geometry.floors.size()) +
                                    " floors given for building '" + building.id + "' of " +
                                    std::to_string(building.floors.size()) + " floors");
    const FloorFootprints& footprints = geometry.floors.at(index);
    if (footprints.floorId != building.floors[index].id)
        throw std::invalid_argument("building geometry of floor '" + footprints.floorId + "' given for floor '" +
                                    building.floors[index].id + "' (/floors/" + std::to_string(index) + ")");
    return footprints;
}

}  // namespace libfloor
