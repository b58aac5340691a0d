// SPDX-License-Identifier: Apache-2.0
#pragma once

// Walking a straight 2D line over the usable triangles of the mesh (across floors on stairs):
// the visibility test of string straightening and of the destination field.

#include <libfloor_rt/routing/router.hpp>

#include "funnel.hpp"

#include <cstdint>
#include <vector>

namespace libfloor::rt::detail {

struct LineTarget {
    Point2 point;
    double z = 0.0;
    double maxHeightDifference = 0.5;  // the line must end on the target's level
};

// The triangles the line from p (in triangle `from`) to the target crosses, `from` first; empty
// when it leaves the usable mesh or ends on another level. `reverse`: the pedestrian walks the
// line from the target to p (for one-way escalators).
std::vector<std::uint32_t> walkLine(const Router& router, const std::vector<bool>& allowed, Point2 p, std::uint32_t from,
                                    const LineTarget& target, bool reverse = false);

}  // namespace libfloor::rt::detail
