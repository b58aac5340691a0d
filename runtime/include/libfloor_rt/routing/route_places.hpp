// SPDX-License-Identifier: Apache-2.0
#pragma once

// Route endpoints as people give them: "X,Y,FLOOR" (metres in the building frame; the floor by
// index, id or name) or the name or id of a room or point of interest.

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <span>
#include <string>
#include <string_view>

namespace libfloor::rt {

struct ResolvedEndpoint {
    bool ok = false;
    std::string message;               // what is wrong with the text, when !ok
    RouteEndpoint endpoint;
    const BundlePlace* place = nullptr;  // when given by name
    std::string label;                 // "1.12 Storage" or "(12.00, 7.50) on floor 'F1'"
};

// Names match case-insensitively: first exactly (name or id), then as a unique part of a name.
ResolvedEndpoint resolveRouteEndpoint(std::string_view text, std::span<const BundlePlace> places, std::span<const BundleFloor> floors);

// Index of a floor by index ("1"), id or name; -1 when none.
int resolveFloor(std::string_view text, std::span<const BundleFloor> floors);

}  // namespace libfloor::rt
