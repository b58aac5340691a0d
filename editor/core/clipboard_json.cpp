// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/clipboard_json.hpp"

#include "core/element_store.hpp"
#include "core/element_transform.hpp"
#include "core/floor_commands.hpp"
#include "core/id_allocator.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <algorithm>
#include <array>
#include <type_traits>

namespace libfloor::editor {
namespace {

constexpr const char* kClipboardId = "clipboard";

// The floor `shift` places away from `floorId` in the building's order; unchanged when that
// is outside the building.
std::string shiftedFloor(const Building& building, const std::string& floorId, long shift) {
    const auto index = floorIndex(building, floorId);
    if (!index) return floorId;
    const long target = static_cast<long>(*index) + shift;
    if (target < 0 || target >= static_cast<long>(building.floors.size())) return floorId;
    return building.floors[static_cast<std::size_t>(target)].id;
}

}  // namespace

std::string copyElements(const Building& building, const std::string& floorId, const std::vector<std::string>& ids) {
    Building copy;
    copy.id = kClipboardId;
    copy.name = "Copied elements";
    Floor floor;
    floor.id = floorId;
    if (const Floor* source = findFloor(building, floorId)) {
        floor.name = source->name;
        floor.elevation = source->elevation;
        floor.height = source->height;
        floor.slabThickness = source->slabThickness;
    }
    for (const std::string& id : ids) {
        const auto placed = findElement(building, id);
        if (!placed) continue;
        std::visit(
            [&](const auto& e) {
                using T = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<T, FloorPolygon>) floor.polygons.push_back(e);
                else if constexpr (std::is_same_v<T, Wall>) floor.walls.push_back(e);
                else if constexpr (std::is_same_v<T, Room>) floor.rooms.push_back(e);
                else if constexpr (std::is_same_v<T, PointOfInterest>) floor.pois.push_back(e);
                else if constexpr (std::is_same_v<T, Stair>) copy.stairs.push_back(e);
                else if constexpr (std::is_same_v<T, Elevator>) copy.elevators.push_back(e);
                else if constexpr (std::is_same_v<T, AccessPoint>) copy.accessPoints.push_back(e);
                else if constexpr (std::is_same_v<T, Beacon>) copy.beacons.push_back(e);
                else if constexpr (std::is_same_v<T, ReferenceMeasurement>) copy.references.push_back(e);
                else if constexpr (std::is_same_v<T, GroundTruthPoint>) copy.groundTruth.push_back(e);
                else if constexpr (std::is_same_v<T, ReferenceWalk>) copy.walks.push_back(e);
            },
            placed->value);
    }
    copy.floors.push_back(std::move(floor));
    return serializeFloorplan(copy);
}

std::string copiedFromFloor(const std::string& text) {
    const LoadResult loaded = parseFloorplan(text);
    if (!loaded.building || loaded.building->floors.size() != 1) return {};
    return loaded.building->floors.front().id;
}

PasteResult pasteElements(const Building& building, const std::string& text, const std::string& floorId, Vec2 offset) {
    PasteResult result;
    const Floor* target = findFloor(building, floorId);
    if (!target) {
        result.error = "There is no floor '" + floorId + "' to paste onto.";
        return result;
    }
    LoadResult loaded = parseFloorplan(text);
    if (!loaded.building || hasErrors(loaded.diagnostics)) {
        const std::string reason = loaded.diagnostics.empty() ? "" : ": " + loaded.diagnostics.front().message;
        result.error = "The clipboard does not hold floorplan elements" + reason;
        return result;
    }
    const Building& copied = *loaded.building;
    if (copied.floors.size() != 1) {
        result.error = "The clipboard holds a whole building, not copied elements; open it as a file instead.";
        return result;
    }
    const Floor& source = copied.floors.front();
    const auto sourceIndex = floorIndex(building, source.id);
    const auto targetIndex = floorIndex(building, floorId);
    const long floorShift = sourceIndex ? static_cast<long>(*targetIndex) - static_cast<long>(*sourceIndex) : 0;

    IdAllocator ids(building);
    auto freshId = [&](const std::string& id) { return ids.next(IdAllocator::prefixFor(id, source.id, floorId)); };
    std::array<std::size_t, std::variant_size_v<ElementValue>> nextIndex{};
    nextIndex[static_cast<int>(ElementKind::FloorPolygon)] = target->polygons.size();
    nextIndex[static_cast<int>(ElementKind::Wall)] = target->walls.size();
    nextIndex[static_cast<int>(ElementKind::Room)] = target->rooms.size();
    nextIndex[static_cast<int>(ElementKind::Poi)] = target->pois.size();
    nextIndex[static_cast<int>(ElementKind::Stair)] = building.stairs.size();
    nextIndex[static_cast<int>(ElementKind::Elevator)] = building.elevators.size();
    nextIndex[static_cast<int>(ElementKind::AccessPoint)] = building.accessPoints.size();
    nextIndex[static_cast<int>(ElementKind::Beacon)] = building.beacons.size();
    nextIndex[static_cast<int>(ElementKind::Reference)] = building.references.size();
    nextIndex[static_cast<int>(ElementKind::GroundTruth)] = building.groundTruth.size();
    nextIndex[static_cast<int>(ElementKind::Walk)] = building.walks.size();

    auto add = [&](ElementValue value) {
        value = translated(copied, value, offset);
        std::visit(
            [&](auto& e) {
                using T = std::decay_t<decltype(e)>;
                e.id = freshId(e.id);
                if constexpr (std::is_same_v<T, Wall>) {
                    for (Door& door : e.doors) door.id = freshId(door.id);
                    for (Window& window : e.windows) window.id = freshId(window.id);
                } else if constexpr (std::is_same_v<T, AccessPoint> || std::is_same_v<T, Beacon> ||
                                     std::is_same_v<T, ReferenceMeasurement> || std::is_same_v<T, GroundTruthPoint>) {
                    if (!e.floor.empty()) e.floor = floorId;  // an AP without a floor stays unplaced
                } else if constexpr (std::is_same_v<T, ReferenceWalk>) {
                    e.floor = floorId;
                } else if constexpr (std::is_same_v<T, Stair>) {
                    e.lowerFloor = shiftedFloor(building, e.lowerFloor, floorShift);
                    e.upperFloor = shiftedFloor(building, e.upperFloor, floorShift);
                }
            },
            value);
        const ElementKind kind = kindOf(value);
        const std::string parent = parentOf(kind) == ElementParent::Floor ? floorId : std::string{};
        result.elements.push_back({std::move(value), parent, nextIndex[static_cast<int>(kind)]++});
    };
    for (const auto& e : source.polygons) add(e);
    for (const auto& e : source.walls) add(e);
    for (const auto& e : source.rooms) add(e);
    for (const auto& e : source.pois) add(e);
    for (const auto& e : copied.stairs) add(e);
    for (const auto& e : copied.elevators) add(e);
    for (const auto& e : copied.accessPoints) add(e);
    for (const auto& e : copied.beacons) add(e);
    for (const auto& e : copied.references) add(e);
    for (const auto& e : copied.walks) add(e);
    for (const auto& e : copied.groundTruth) add(e);
    if (result.elements.empty()) result.error = "The clipboard holds no elements to paste.";
    return result;
}

}  // namespace libfloor::editor
