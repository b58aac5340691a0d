// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/routing/route_profile.hpp>

#include <libfloor_rt/number_format.hpp>


namespace libfloor::rt {

std::string_view toString(RouteProfile profile) noexcept {
    switch (profile) {
    case RouteProfile::Default: return "default";
    case RouteProfile::StepFree: return "step-free";
    case RouteProfile::AvoidEscalators: return "avoid-escalators";
    }
    return "default";
}

std::optional<RouteProfile> routeProfileFromName(std::string_view name) noexcept {
    for (RouteProfile p : {RouteProfile::Default, RouteProfile::StepFree, RouteProfile::AvoidEscalators})
        if (toString(p) == name) return p;
    return std::nullopt;
}

std::string profileExclusion(RouteProfile profile, const NavTriangle& triangle, const NavElement* element) {
    const auto surface = static_cast<NavSurfaceClass>(triangle.surfaceClass);
    const bool escalator = surface == NavSurfaceClass::Escalator || (element && element->kind == NavElementKind::Escalator);
    if (profile == RouteProfile::AvoidEscalators && escalator) return "escalators are avoided";
    if (profile != RouteProfile::StepFree) return {};
    if (escalator) return "escalators are not step-free";
    if (surface == NavSurfaceClass::Stair || surface == NavSurfaceClass::Landing ||
        (element && element->kind == NavElementKind::Stair))
        return "stairs are not step-free";
    if (element && element->kind == NavElementKind::Door && element->doorWidth > 0.0f &&
        static_cast<double>(element->doorWidth) < kStepFreeMinDoorWidth - 1e-6) {
        return formatNumber(static_cast<double>(element->doorWidth), 2) + " m wide, step-free needs " + formatNumber(kStepFreeMinDoorWidth, 2) + " m";
    }
    // The map's own mark (e.g. an elevator too small for a wheelchair) wins over the class.
    if ((triangle.flags & kNavNoWheelchair) != 0) return "marked not wheelchair accessible";
    return {};
}

std::string describeElement(const NavElement& element) {
    const char* kind = "area";
    switch (element.kind) {
    case NavElementKind::Floor: kind = "floor area"; break;
    case NavElementKind::Room: kind = "room"; break;
    case NavElementKind::Door: kind = "door"; break;
    case NavElementKind::Stair: kind = "stairs"; break;
    case NavElementKind::Escalator: kind = "escalator"; break;
    case NavElementKind::Ramp: kind = "ramp"; break;
    case NavElementKind::Elevator: kind = "elevator"; break;
    case NavElementKind::Outdoor: kind = "outdoor area"; break;
    case NavElementKind::Other: kind = "area"; break;
    }
    return std::string(kind) + " '" + element.id + "'";
}

}  // namespace libfloor::rt
