// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/element_store.hpp"

#include <libfloor/model/ids.hpp>

#include <algorithm>
#include <type_traits>

namespace libfloor::editor {
namespace {

// Calls visit(parentId, container) for every element container, in file order; stops when
// visit returns true. Works on const and non-const buildings alike.
template <typename BuildingT, typename Visit>
bool forEachContainer(BuildingT& building, const Visit& visit) {
    static const std::string kNoParent;
    for (auto& floor : building.floors) {
        if (visit(floor.id, floor.polygons)) return true;
        if (visit(floor.id, floor.walls)) return true;
        for (auto& wall : floor.walls) {
            if (visit(wall.id, wall.doors)) return true;
            if (visit(wall.id, wall.windows)) return true;
        }
        if (visit(floor.id, floor.rooms)) return true;
        if (visit(floor.id, floor.pois)) return true;
    }
    return visit(kNoParent, building.stairs) || visit(kNoParent, building.elevators) ||
           visit(kNoParent, building.accessPoints) || visit(kNoParent, building.beacons) ||
           visit(kNoParent, building.references) || visit(kNoParent, building.walks) ||
           visit(kNoParent, building.groundTruth);
}

template <typename T>
constexpr bool isElement = std::is_constructible_v<ElementValue, T>;

Wall* findWall(Building& building, const std::string& id) {
    for (Floor& floor : building.floors)
        for (Wall& wall : floor.walls)
            if (wall.id == id) return &wall;
    return nullptr;
}

template <typename T>
std::vector<T>* containerFor(Building& building, const std::string& parentId) {
    Floor* floor = nullptr;
    Wall* wall = nullptr;
    if constexpr (std::is_same_v<T, FloorPolygon> || std::is_same_v<T, Wall> || std::is_same_v<T, Room> ||
                  std::is_same_v<T, PointOfInterest>) {
        floor = findFloor(building, parentId);
        if (!floor) return nullptr;
    }
    if constexpr (std::is_same_v<T, Door> || std::is_same_v<T, Window>) {
        wall = findWall(building, parentId);
        if (!wall) return nullptr;
    }
    if constexpr (std::is_same_v<T, FloorPolygon>) return &floor->polygons;
    else if constexpr (std::is_same_v<T, Wall>) return &floor->walls;
    else if constexpr (std::is_same_v<T, Room>) return &floor->rooms;
    else if constexpr (std::is_same_v<T, PointOfInterest>) return &floor->pois;
    else if constexpr (std::is_same_v<T, Door>) return &wall->doors;
    else if constexpr (std::is_same_v<T, Window>) return &wall->windows;
    else if constexpr (std::is_same_v<T, Stair>) return &building.stairs;
    else if constexpr (std::is_same_v<T, Elevator>) return &building.elevators;
    else if constexpr (std::is_same_v<T, AccessPoint>) return &building.accessPoints;
    else if constexpr (std::is_same_v<T, Beacon>) return &building.beacons;
    else if constexpr (std::is_same_v<T, ReferenceMeasurement>) return &building.references;
    else if constexpr (std::is_same_v<T, ReferenceWalk>) return &building.walks;
    else return &building.groundTruth;
}

}  // namespace

ElementValue defaultElement(ElementKind kind) {
    switch (kind) {
    case ElementKind::FloorPolygon: return FloorPolygon{};
    case ElementKind::Wall: return Wall{};
    case ElementKind::Door: return Door{};
    case ElementKind::Window: return Window{};
    case ElementKind::Room: return Room{};
    case ElementKind::Poi: return PointOfInterest{};
    case ElementKind::Stair: return Stair{};
    case ElementKind::Elevator: return Elevator{};
    case ElementKind::AccessPoint: return AccessPoint{};
    case ElementKind::Beacon: return Beacon{};
    case ElementKind::Reference: return ReferenceMeasurement{};
    case ElementKind::GroundTruth: return GroundTruthPoint{};
    case ElementKind::Walk: return ReferenceWalk{};
    }
    return Wall{};
}

std::optional<PlacedElement> findElement(const Building& building, const std::string& id) {
    std::optional<PlacedElement> found;
    forEachContainer(building, [&](const std::string& parentId, const auto& items) {
        using T = typename std::decay_t<decltype(items)>::value_type;
        if constexpr (isElement<T>) {
            for (std::size_t i = 0; i < items.size(); ++i) {
                if (items[i].id == id) {
                    found = PlacedElement{items[i], parentId, i};
                    return true;
                }
            }
        }
        return false;
    });
    return found;
}

bool insertElement(Building& building, const PlacedElement& element) {
    return std::visit(
        [&](const auto& value) {
            using T = std::decay_t<decltype(value)>;
            std::vector<T>* items = containerFor<T>(building, element.parentId);
            if (!items) return false;
            const std::size_t index = std::min(element.index, items->size());
            items->insert(items->begin() + static_cast<std::ptrdiff_t>(index), value);
            return true;
        },
        element.value);
}

bool replaceElement(Building& building, const std::string& currentId, const ElementValue& value) {
    bool replaced = false;
    forEachContainer(building, [&](const std::string&, auto& items) {
        using T = typename std::decay_t<decltype(items)>::value_type;
        if constexpr (isElement<T>) {
            for (T& item : items) {
                if (item.id != currentId) continue;
                if (const T* replacement = std::get_if<T>(&value)) {
                    item = *replacement;
                    replaced = true;
                }
                return true;
            }
        }
        return false;
    });
    return replaced;
}

std::optional<PlacedElement> takeElement(Building& building, const std::string& id) {
    std::optional<PlacedElement> taken;
    forEachContainer(building, [&](const std::string& parentId, auto& items) {
        using T = typename std::decay_t<decltype(items)>::value_type;
        if constexpr (isElement<T>) {
            for (std::size_t i = 0; i < items.size(); ++i) {
                if (items[i].id != id) continue;
                taken = PlacedElement{items[i], parentId, i};
                items.erase(items.begin() + static_cast<std::ptrdiff_t>(i));
                return true;
            }
        }
        return false;
    });
    return taken;
}

std::string floorOfElement(const Building& building, const ElementValue& value) {
    return std::visit(
        [&](const auto& element) -> std::string {
            using T = std::decay_t<decltype(element)>;
            if constexpr (std::is_same_v<T, Stair>) return element.lowerFloor;
            else if constexpr (std::is_same_v<T, Elevator>) return {};
            else if constexpr (std::is_same_v<T, AccessPoint> || std::is_same_v<T, Beacon> ||
                               std::is_same_v<T, ReferenceMeasurement> || std::is_same_v<T, GroundTruthPoint> ||
                               std::is_same_v<T, ReferenceWalk>)
                return element.floor;
            else {
                const auto placed = findElement(building, element.id);
                if (!placed) return {};
                if constexpr (std::is_same_v<T, Door> || std::is_same_v<T, Window>) {
                    const auto wall = findElement(building, placed->parentId);
                    return wall ? wall->parentId : std::string{};
                } else {
                    return placed->parentId;
                }
            }
        },
        value);
}

std::vector<std::string> elementsOnFloor(const Building& building, const std::string& floorId) {
    std::vector<std::string> ids;
    if (const Floor* floor = findFloor(building, floorId)) {
        for (const auto& p : floor->polygons) ids.push_back(p.id);
        for (const auto& w : floor->walls) {
            ids.push_back(w.id);
            for (const auto& d : w.doors) ids.push_back(d.id);
            for (const auto& x : w.windows) ids.push_back(x.id);
        }
        for (const auto& r : floor->rooms) ids.push_back(r.id);
        for (const auto& p : floor->pois) ids.push_back(p.id);
    }
    for (const auto& s : building.stairs)
        if (s.lowerFloor == floorId || s.upperFloor == floorId) ids.push_back(s.id);
    for (const auto& e : building.elevators)
        if (std::find(e.floors.begin(), e.floors.end(), floorId) != e.floors.end()) ids.push_back(e.id);
    for (const auto& a : building.accessPoints)
        if (a.floor == floorId) ids.push_back(a.id);
    for (const auto& b : building.beacons)
        if (b.floor == floorId) ids.push_back(b.id);
    for (const auto& r : building.references)
        if (r.floor == floorId) ids.push_back(r.id);
    for (const auto& w : building.walks)
        if (w.floor == floorId) ids.push_back(w.id);
    for (const auto& g : building.groundTruth)
        if (g.floor == floorId) ids.push_back(g.id);
    return ids;
}

bool idInUse(const Building& building, const std::string& id) {
    return !jsonPointerOf(building, id).empty();
}

}  // namespace libfloor::editor
