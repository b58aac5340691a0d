// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/ids.hpp>

#include <charconv>
#include <cstddef>

namespace libfloor {
namespace {

template <typename Item, typename Visit>
void visitList(const std::vector<Item>& items, const std::string& pointer, const Visit& visit) {
    for (std::size_t i = 0; i < items.size(); ++i) visit(items[i].id, pointer + '/' + std::to_string(i));
}

}  // namespace

void forEachElementId(const Building& building,
                      const std::function<void(const std::string&, const std::string&)>& visit) {
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const Floor& floor = building.floors[f];
        const std::string floorPointer = "/floors/" + std::to_string(f);
        visit(floor.id, floorPointer);
        visitList(floor.polygons, floorPointer + "/polygons", visit);
        for (std::size_t w = 0; w < floor.walls.size(); ++w) {
            const Wall& wall = floor.walls[w];
            const std::string wallPointer = floorPointer + "/walls/" + std::to_string(w);
            visit(wall.id, wallPointer);
            visitList(wall.doors, wallPointer + "/doors", visit);
            visitList(wall.windows, wallPointer + "/windows", visit);
        }
        visitList(floor.rooms, floorPointer + "/rooms", visit);
        visitList(floor.pois, floorPointer + "/pois", visit);
    }
    visitList(building.stairs, "/stairs", visit);
    visitList(building.elevators, "/elevators", visit);
    visitList(building.accessPoints, "/accessPoints", visit);
    visitList(building.beacons, "/beacons", visit);
    visitList(building.references, "/references", visit);
    visitList(building.walks, "/walks", visit);
    visitList(building.groundTruth, "/groundTruth", visit);
}

std::string makeUniqueId(const Building& building, std::string_view prefix) {
    long long largest = 0;
    const std::string head = std::string(prefix) + '-';
    forEachElementId(building, [&](const std::string& id, const std::string&) {
        if (id.size() <= head.size() || id.compare(0, head.size(), head) != 0) return;
        long long n = 0;
        const char* first = id.data() + head.size();
        const char* last = id.data() + id.size();
        auto [ptr, ec] = std::from_chars(first, last, n);
        if (ec == std::errc() && ptr == last && n > largest) largest = n;
    });
    return head + std::to_string(largest + 1);
}

std::string jsonPointerOf(const Building& building, const std::string& id) {
    std::string found;
    forEachElementId(building, [&](const std::string& elementId, const std::string& pointer) {
        if (found.empty() && elementId == id) found = pointer;
    });
    return found;
}

}  // namespace libfloor
