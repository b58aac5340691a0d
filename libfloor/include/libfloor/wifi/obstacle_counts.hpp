// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the straight line from a transmitter to a receiver passes through: floor/ceiling slabs
// and walls, the walls split by obstacle class (the wall materials, plus closed doors).

#include <libfloor/model/building.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace libfloor {

// Obstacle classes: the WallMaterial values in declaration order, then "door". Their names
// (toString(WallMaterial) and "door") are the keys of WifiModelParams::wallAttenuation.
inline constexpr std::size_t kWallMaterialCount = 8;
inline constexpr std::size_t kDoorObstacle = kWallMaterialCount;
inline constexpr std::size_t kObstacleClassCount = kWallMaterialCount + 1;

std::string_view obstacleClassName(std::size_t obstacleClass);
std::optional<std::size_t> obstacleClassFromName(std::string_view name);
inline std::size_t obstacleClassOf(WallMaterial material) { return static_cast<std::size_t>(material); }

struct ObstacleCounts {
    int slabs = 0;                                  // floor/ceiling slabs crossed
    std::array<int, kObstacleClassCount> walls{};   // walls crossed, per obstacle class
    friend bool operator==(const ObstacleCounts&, const ObstacleCounts&) = default;
};

}  // namespace libfloor
