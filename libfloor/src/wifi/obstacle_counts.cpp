// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/obstacle_counts.hpp>

#include <libfloor/model/enum_names.hpp>

namespace libfloor {

std::string_view obstacleClassName(std::size_t obstacleClass) {
    if (obstacleClass < kWallMaterialCount) return toString(static_cast<WallMaterial>(obstacleClass));
    if (obstacleClass == kDoorObstacle) return "door";
    return "?";
}

std::optional<std::size_t> obstacleClassFromName(std::string_view name) {
    if (name == "door") return kDoorObstacle;
    if (auto material = enumFromString<WallMaterial>(name)) return obstacleClassOf(*material);
    return std::nullopt;
}

}  // namespace libfloor
