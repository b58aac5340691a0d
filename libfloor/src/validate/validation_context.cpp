// SPDX-License-Identifier: GPL-3.0-or-later
#include "validation_context.hpp"

#include <libfloor/model/ids.hpp>

#include <cmath>
#include <set>

namespace libfloor::validation {

ValidationContext::ValidationContext(const Building& building, const ValidationOptions& options,
                                     DiagnosticSink& sink)
    : m_building(building), m_options(options), m_sink(sink) {
    for (std::size_t f = 0; f < building.floors.size(); ++f) m_floorIndexById.emplace(building.floors[f].id, f);
    forEachElementId(building, [&](const std::string& id, const std::string& pointer) {
        if (!id.empty()) m_pointerById.emplace(id, pointer);
    });
}

const Floor* ValidationContext::floorById(const std::string& id) const {
    const auto it = m_floorIndexById.find(id);
    return it == m_floorIndexById.end() ? nullptr : &m_building.floors[it->second];
}

std::string ValidationContext::pointerOfId(const std::string& id) const {
    const auto it = m_pointerById.find(id);
    return it == m_pointerById.end() ? std::string() : it->second;
}

std::string ValidationContext::floorIdList() const {
    constexpr std::size_t kShown = 8;
    std::string list;
    std::size_t shown = 0;
    std::set<std::string, std::less<>> listed;
    for (const Floor& floor : m_building.floors) {
        if (floor.id.empty() || !listed.insert(floor.id).second) continue;
        if (shown == kShown) {
            list += ", ...";
            break;
        }
        if (shown > 0) list += ", ";
        list += "'" + floor.id + "'";
        ++shown;
    }
    return list;
}

const Floor* checkFloorReference(ValidationContext& context, const std::string& floorId, bool required,
                                 const std::string& ownerId, std::string_view owner, const std::string& pointer,
                                 std::string_view role) {
    const std::string ownerText(owner);
    const std::string roleText(role);
    if (floorId.empty()) {
        if (required) {
            context.sink().report("missing-floor", ownerId, pointer,
                                  ownerText + " has no " + roleText + ".",
                                  "Set " + roleText + " to the id of a floor" +
                                      (context.building().floors.empty() ? std::string(" (add a floor first).")
                                                                         : ": one of " + context.floorIdList() + "."));
        }
        return nullptr;
    }
    if (const Floor* floor = context.floorById(floorId)) return floor;
    std::string message = ownerText + " names " + roleText + " '" + floorId + "', which is not a floor";
    const std::string other = context.pointerOfId(floorId);
    message += other.empty() ? std::string(" of this building.") : "; that id belongs to the element at " + other + ".";
    const std::string hint = context.building().floors.empty()
                                 ? std::string("Add the floor, or correct the id.")
                                 : "Use one of the floor ids " + context.floorIdList() + ", or add the missing floor.";
    context.sink().report("unknown-floor", ownerId, pointer, std::move(message), hint);
    return nullptr;
}

bool checkFinite(ValidationContext& context, double value, const std::string& ownerId,
                 const std::string& pointer, std::string_view what) {
    if (std::isfinite(value)) return true;
    context.sink().report("non-finite-number", ownerId, pointer,
                          std::string(what) + " is " + formatNumber(value) + ", not a finite number.",
                          "Enter a finite number in metres (or the field's unit).");
    return false;
}

bool checkFinite(ValidationContext& context, Vec2 value, const std::string& ownerId,
                 const std::string& pointer, std::string_view what) {
    if (isFinite(value)) return true;
    context.sink().report("non-finite-number", ownerId, pointer,
                          std::string(what) + " is [" + formatNumber(value.x) + ", " + formatNumber(value.y) +
                              "], not a finite point.",
                          "Enter finite x and y coordinates in metres.");
    return false;
}

bool checkFinite(ValidationContext& context, Vec3 value, const std::string& ownerId,
                 const std::string& pointer, std::string_view what) {
    if (isFinite(value)) return true;
    context.sink().report("non-finite-number", ownerId, pointer,
                          std::string(what) + " is [" + formatNumber(value.x) + ", " + formatNumber(value.y) +
                              ", " + formatNumber(value.z) + "], not a finite point.",
                          "Enter finite x, y and z coordinates in metres.");
    return false;
}

bool checkPositiveSize(ValidationContext& context, double value, const std::string& ownerId,
                       const std::string& pointer, std::string_view what) {
    if (!checkFinite(context, value, ownerId, pointer, what)) return false;
    if (value > 0.0) return true;
    context.sink().report("non-positive-size", ownerId, pointer,
                          std::string(what) + " is " + formatMetres(value) + "; it must be greater than 0.",
                          "Enter the real, positive size.");
    return false;
}

bool checkNonNegativeSize(ValidationContext& context, double value, const std::string& ownerId,
                          const std::string& pointer, std::string_view what) {
    if (!checkFinite(context, value, ownerId, pointer, what)) return false;
    if (value >= 0.0) return true;
    context.sink().report("negative-size", ownerId, pointer,
                          std::string(what) + " is " + formatMetres(value) + "; it must be 0 or more.",
                          "Enter 0 or a positive size.");
    return false;
}

}  // namespace libfloor::validation
