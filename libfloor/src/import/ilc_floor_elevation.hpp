// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// ILC floor folders are named after the floor: F1 is the ground floor, F2 the one above, B1 the
// first basement. Exports from other survey tools write the same storey as "1F", "L1" or "G", or
// only in a property of the outline feature.

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace libfloor {

// F1, L1, 1F, G, GF → 0; Fk, Lk, kF → (k−1)·floorHeight; Bk, kB → −k·floorHeight (either
// letter case); nothing for any other name.
std::optional<double> ilcFloorElevation(std::string_view floorName, double floorHeight);

struct FloorElevationSource {
    double elevation = 0.0;
    std::string property;  // which property of the outline gave it ("floor_num", "floor", ...)
};

// The elevation the outline's properties give: "floor_num" counts as ILC does (1 the ground
// floor, −1 the first basement), "ordinal" and a numeric "level" as IMDF does (0 the ground
// floor), and "floor", "level" and "name" strings are read as floor names (above).
std::optional<FloorElevationSource> ilcFloorElevationFromProperties(const nlohmann::json& properties, double floorHeight);

}  // namespace libfloor
