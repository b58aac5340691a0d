// SPDX-License-Identifier: Apache-2.0
#pragma once

// Messages for routes that cannot be made, naming what is in the way: the floor a point is off,
// the closure or profile rule that excludes an endpoint, the elements through which alone the
// destination could be reached.

#include "route_search.hpp"

#include <libfloor_rt/routing/router.hpp>

#include <string>
#include <vector>

namespace libfloor::rt::detail {

// Someone in an area enclosed by restricted elements (a staff room whose only door is staff
// only) may leave through them: when the area the search reached from the start is smaller than
// the destination's, the restricted elements around it become usable. Returns whether any did.
bool allowRestrictedExits(const Router& router, const RouteQuery& query, const ChannelSearch& search, const NavLocation& goal,
                          std::vector<bool>& allowed);

std::string describeOffMesh(const Router& router, const RouteEndpoint& endpoint, const char* which);
std::string describeExclusion(const Router& router, const RouteQuery& query, std::uint32_t triangle, const char* which);
std::string explainNoRoute(const Router& router, const RouteQuery& query, const std::vector<bool>& allowed,
                           const ChannelSearch& search, const NavLocation& start, const NavLocation& goal);

}  // namespace libfloor::rt::detail
