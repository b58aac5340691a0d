// SPDX-License-Identifier: Apache-2.0
#pragma once

// From a channel of triangles to the route: string pulling per stretch between elevator rides
// (thesis 3.6.3 step 2), then the crossings with every portal so the path follows the mesh's
// heights (stairs, ramps) in 3D, with travel times per triangle.

#include "route_search.hpp"

#include <libfloor_rt/routing/router.hpp>

#include <vector>

namespace libfloor::rt::detail {

// `allowed`: the triangles the query may use (straightening keeps to them).
RouteResult assembleRoute(const Router& router, const std::vector<bool>& allowed, const std::vector<ChannelStep>& channel,
                          const NavLocation& start, const NavLocation& goal, RouteProfile profile);

// How a triangle's ground is travelled.
RouteMove moveOf(NavSurfaceClass surface);

}  // namespace libfloor::rt::detail
