// SPDX-License-Identifier: Apache-2.0
#pragma once

// Who is routed: which ground a route may use. Step-free routes keep to floors, ramps and
// elevators and to doors at least kStepFreeMinDoorWidth wide; "avoid escalators" takes stairs
// and elevators instead. Restricted areas and closed elements are excluded per query.

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_mesh.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace libfloor::rt {

enum class RouteProfile : std::uint8_t {
    Default = 0,
    StepFree = 1,
    AvoidEscalators = 2,
};

inline constexpr double kStepFreeMinDoorWidth = 0.8;  // metres of clear door width

std::string_view toString(RouteProfile profile) noexcept;
// "default", "step-free", "avoid-escalators".
std::optional<RouteProfile> routeProfileFromName(std::string_view name) noexcept;

// Why a profile excludes a triangle, or an empty string when it may be used.
// `element` may be null (unknown element index): then only the triangle's own class and flags count.
std::string profileExclusion(RouteProfile profile, const NavTriangle& triangle, const NavElement* element);

// "stairs 'st-main'", "door 'd-12'", "elevator 'lift-a'", ... for messages.
std::string describeElement(const NavElement& element);

}  // namespace libfloor::rt
