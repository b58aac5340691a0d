// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_order.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

namespace libfloor::validation {
namespace {

// The keys of each object in file order, by the key the object (or its array) sits under.
struct ObjectKeys {
    std::string_view parentKey;
    std::array<std::string_view, 14> keys;
};

constexpr std::array<ObjectKeys, 23> kObjectKeys{{
    {"", {"formatVersion", "id", "name", "georeference", "northAngleDeg", "groundAltitude", "floors",
          "stairs", "elevators", "accessPoints", "beacons", "references", "walks", "groundTruth"}},
    {"floors", {"id", "name", "elevation", "height", "slabThickness", "polygons", "walls", "rooms",
                "pois", "background"}},
    {"polygons", {"id", "name", "role", "outdoor", "points"}},
    {"walls", {"id", "start", "end", "thickness", "height", "material", "kind", "joinAtStart",
               "joinAtEnd", "doors", "windows"}},
    {"doors", {"id", "name", "kind", "offset", "width", "height", "hingeAtEnd", "opensLeft", "access"}},
    {"windows", {"id", "offset", "width", "sill", "height", "material"}},
    {"rooms", {"id", "name", "category", "points", "walkable", "access"}},
    {"pois", {"id", "name", "category", "position", "access"}},
    {"background", {"path", "page", "position", "width", "height", "rotationDeg", "opacity", "locked",
                    "visible"}},
    {"stairs", {"id", "name", "kind", "lowerFloor", "upperFloor", "quads", "treadDepth", "direction",
                "access"}},
    {"quads", {"start", "end", "width"}},
    {"elevators", {"id", "name", "shaft", "floors", "access"}},
    {"accessPoints", {"id", "name", "bssids", "floor", "position", "models"}},
    {"models", {"model", "position", "floor", "txPower", "exponent", "floorAttenuation",
                "wallAttenuation", "perFloorOffset", "rmse", "observations"}},
    {"beacons", {"id", "name", "uuid", "major", "minor", "mac", "floor", "position", "txPower"}},
    {"references", {"id", "floor", "position", "timeMs", "scans"}},
    {"scans", {"timeMs", "readings"}},
    {"readings", {"bssid", "rssi", "frequency"}},
    {"walks", {"id", "name", "floor", "phoneHeight", "waypoints", "scans"}},
    {"waypoints", {"timeMs", "position"}},
    {"groundTruth", {"id", "floor", "position"}},
    {"georeference", {"origin", "correspondences"}},
    {"origin", {"latitude", "longitude", "altitude", "local", "rotationDeg"}},
}};
// "correspondences" and "access" are looked up below through their own short lists.
constexpr std::array<std::string_view, 4> kCorrespondenceKeys{"latitude", "longitude", "altitude", "local"};
constexpr std::array<std::string_view, 2> kAccessKeys{"wheelchair", "restricted"};

bool isIndex(std::string_view token) {
    return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<std::string> splitPointer(const std::string& pointer) {
    std::vector<std::string> tokens;
    std::size_t at = 0;
    while (at < pointer.size()) {
        std::size_t next = pointer.find('/', at + 1);
        if (next == std::string::npos) next = pointer.size();
        std::string token = pointer.substr(at + 1, next - at - 1);
        std::string unescaped;
        for (std::size_t i = 0; i < token.size(); ++i) {
            if (token[i] == '~' && i + 1 < token.size()) {
                unescaped += token[i + 1] == '1' ? '/' : '~';
                ++i;
            } else {
                unescaped += token[i];
            }
        }
        tokens.push_back(std::move(unescaped));
        at = next;
    }
    return tokens;
}

// Position of `key` among the keys of the object under `parentKey`; past the end when unknown.
std::size_t keyRank(std::string_view parentKey, std::string_view key) {
    auto rankIn = [&](auto const& keys) {
        const auto it = std::find(keys.begin(), keys.end(), key);
        return it == keys.end() ? keys.size() + 1000 : static_cast<std::size_t>(it - keys.begin());
    };
    if (parentKey == "correspondences") return rankIn(kCorrespondenceKeys);
    if (parentKey == "access") return rankIn(kAccessKeys);
    for (const ObjectKeys& object : kObjectKeys) {
        if (object.parentKey == parentKey) return rankIn(object.keys);
    }
    return 10000;
}

int compareTokens(std::string_view parentKey, const std::string& a, const std::string& b) {
    const bool indexA = isIndex(a);
    const bool indexB = isIndex(b);
    if (indexA && indexB) {
        if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
        return a.compare(b) < 0 ? -1 : (a == b ? 0 : 1);
    }
    if (indexA != indexB) return indexA ? -1 : 1;
    const std::size_t rankA = keyRank(parentKey, a);
    const std::size_t rankB = keyRank(parentKey, b);
    if (rankA != rankB) return rankA < rankB ? -1 : 1;
    return a.compare(b) < 0 ? -1 : (a == b ? 0 : 1);
}

}  // namespace

bool comesBeforeInFile(const std::string& pointerA, const std::string& pointerB) {
    const std::vector<std::string> a = splitPointer(pointerA);
    const std::vector<std::string> b = splitPointer(pointerB);
    std::string_view parentKey;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        const int order = compareTokens(parentKey, a[i], b[i]);
        if (order != 0) return order < 0;
        if (!isIndex(a[i])) parentKey = a[i];
    }
    return a.size() < b.size();  // an object starts before its members
}

void sortInFileOrder(std::vector<Diagnostic>& diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& x, const Diagnostic& y) {
        return comesBeforeInFile(x.pointer, y.pointer);
    });
}

}  // namespace libfloor::validation
