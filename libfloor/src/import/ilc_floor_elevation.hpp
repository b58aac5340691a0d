// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// ILC floor folders are named after the floor: F1 is the ground floor, F2 the one above, B1 the
// first basement.

#include <optional>
#include <string_view>

namespace libfloor {

// F1 → 0, Fk → (k−1)·floorHeight, Bk → −k·floorHeight (upper or lower case letter); nothing for
// any other name.
std::optional<double> ilcFloorElevation(std::string_view floorName, double floorHeight);

}  // namespace libfloor
