// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

namespace libfloor::rt {

// The semantic class of walkable ground, shared by the navigation mesh's triangles and the
// navigation grid's vertices. Same values as libfloor::SurfaceClass.
enum class NavSurfaceClass : std::uint8_t {
    Floor = 0,
    Stair = 1,      // sloped part with treads
    Landing = 2,    // flat part of a stair between flights
    Door = 3,
    Outdoor = 4,
    Elevator = 5,   // the cabin area, on a served floor or at a level between two
    Escalator = 6,
    Ramp = 7,
};
inline constexpr int kNavSurfaceClassCount = 8;

}  // namespace libfloor::rt
