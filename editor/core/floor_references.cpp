// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/floor_references.hpp"

#include <type_traits>

namespace libfloor::editor {
namespace {

// Calls onId(std::string&) for every floor-id field and onOffsets(map&) for every per-floor
// offset map, always in the same order, on const and non-const buildings alike.
template <typename BuildingT, typename OnId, typename OnOffsets>
void visitFloorReferences(BuildingT& building, const OnId& onId, const OnOffsets& onOffsets) {
    for (auto& stair : building.stairs) {
        onId(stair.lowerFloor);
        onId(stair.upperFloor);
    }
    for (auto& elevator : building.elevators)
        for (auto& floor : elevator.floors) onId(floor);
    for (auto& ap : building.accessPoints) {
        onId(ap.floor);
        for (auto& model : ap.models) {
            onId(model.floor);
            onId(model.region);
            onOffsets(model.perFloorOffset);
        }
    }
    for (auto& beacon : building.beacons) onId(beacon.floor);
    for (auto& reference : building.references) onId(reference.floor);
    for (auto& walk : building.walks) onId(walk.floor);
    for (auto& point : building.groundTruth) onId(point.floor);
}

}  // namespace

FloorReferences captureFloorReferences(const Building& building) {
    FloorReferences references;
    visitFloorReferences(
        building, [&](const std::string& id) { references.ids.push_back(id); },
        [&](const std::map<std::string, double>& offsets) { references.perFloorOffsets.push_back(offsets); });
    return references;
}

void restoreFloorReferences(Building& building, const FloorReferences& references) {
    std::size_t nextId = 0;
    std::size_t nextOffsets = 0;
    visitFloorReferences(
        building,
        [&](std::string& id) {
            if (nextId < references.ids.size()) id = references.ids[nextId++];
        },
        [&](std::map<std::string, double>& offsets) {
            if (nextOffsets < references.perFloorOffsets.size()) offsets = references.perFloorOffsets[nextOffsets++];
        });
}

std::optional<FloorReferences> renamedFloorReferences(const Building& building, const std::string& from,
                                                      const std::string& to, std::string* conflict) {
    FloorReferences references = captureFloorReferences(building);
    for (std::string& id : references.ids)
        if (id == from) id = to;
    // Offsets are visited per model in access-point order: find the owner of a conflict by counting.
    std::size_t index = 0;
    for (const AccessPoint& ap : building.accessPoints) {
        for (std::size_t m = 0; m < ap.models.size(); ++m, ++index) {
            auto& offsets = references.perFloorOffsets[index];
            const auto old = offsets.find(from);
            if (old == offsets.end()) continue;
            if (offsets.count(to)) {
                if (conflict)
                    *conflict = "model " + std::to_string(m + 1) + " ('" + ap.models[m].model + "') of access point '" +
                                ap.id + "' already has a per-floor offset for '" + to + "'";
                return std::nullopt;
            }
            const double value = old->second;
            offsets.erase(old);
            offsets.emplace(to, value);
        }
    }
    return references;
}

}  // namespace libfloor::editor
