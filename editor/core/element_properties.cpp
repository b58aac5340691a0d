// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/element_properties.hpp"

#include "core/wifi_model_text.hpp"

#include <libfloor/model/enum_names.hpp>

#include <charconv>
#include <cmath>
#include <functional>
#include <type_traits>

namespace libfloor::editor {
namespace {

// ------------------------------------------------------------------ text codecs

std::string_view trim(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    if (trim(text).empty()) return parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(trim(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return parts;
}

std::string parseNumber(std::string_view text, double& out) {
    text = trim(text);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || text.empty())
        return "'" + std::string(text) + "' is not a number";
    if (!std::isfinite(value)) return "'" + std::string(text) + "' is not a finite number";
    out = value;
    return {};
}

std::string parseNumbers(std::string_view text, std::size_t count, double* out) {
    const auto parts = split(text, ',');
    if (parts.size() != count)
        return "expected " + std::to_string(count) + " numbers separated by commas, got '" + std::string(trim(text)) + "'";
    for (std::size_t i = 0; i < count; ++i)
        if (std::string error = parseNumber(parts[i], out[i]); !error.empty()) return error;
    return {};
}

std::string encode(double value) { return formatNumber(value); }
std::string encode(const std::string& value) { return value; }
std::string encode(bool value) { return value ? "true" : "false"; }
std::string encode(Vec2 value) { return formatNumber(value.x) + ", " + formatNumber(value.y); }
std::string encode(Vec3 value) {
    return formatNumber(value.x) + ", " + formatNumber(value.y) + ", " + formatNumber(value.z);
}
std::string encode(const std::optional<double>& value) { return value ? formatNumber(*value) : std::string{}; }
std::string encode(const std::optional<int>& value) { return value ? std::to_string(*value) : std::string{}; }
std::string encode(const std::optional<Vec3>& value) { return value ? encode(*value) : std::string{}; }
std::string encode(const std::vector<Vec2>& points) {
    std::string text;
    for (const Vec2& p : points) text += (text.empty() ? "" : "; ") + encode(p);
    return text;
}
std::string encode(const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
    return text;
}
std::string encode(const std::vector<StairQuad>& quads) {
    std::string text;
    for (const StairQuad& q : quads)
        text += (text.empty() ? "" : "; ") + encode(q.start) + ", " + encode(q.end) + ", " + formatNumber(q.width);
    return text;
}
std::string encode(const std::vector<Waypoint>& waypoints) {
    std::string text;
    for (const Waypoint& w : waypoints) text += (text.empty() ? "" : "; ") + std::to_string(w.timeMs) + ": " + encode(w.position);
    return text;
}
std::string encode(const std::vector<WifiModelParams>& models) { return formatWifiModels(models); }
template <typename E>
    requires std::is_enum_v<E>
std::string encode(E value) {
    return std::string(toString(value));
}

std::string decode(std::string_view text, double& out) { return parseNumber(text, out); }
std::string decode(std::string_view text, std::string& out) {
    out = std::string(trim(text));
    return {};
}
std::string decode(std::string_view text, bool& out) {
    text = trim(text);
    if (text == "true" || text == "1" || text == "yes") out = true;
    else if (text == "false" || text == "0" || text == "no") out = false;
    else return "'" + std::string(text) + "' is not true or false";
    return {};
}
std::string decode(std::string_view text, Vec2& out) {
    double v[2];
    if (std::string error = parseNumbers(text, 2, v); !error.empty()) return error;
    out = {v[0], v[1]};
    return {};
}
std::string decode(std::string_view text, Vec3& out) {
    double v[3];
    if (std::string error = parseNumbers(text, 3, v); !error.empty()) return error;
    out = {v[0], v[1], v[2]};
    return {};
}
std::string decode(std::string_view text, std::optional<double>& out) {
    if (trim(text).empty()) {
        out.reset();
        return {};
    }
    double value = 0.0;
    if (std::string error = parseNumber(text, value); !error.empty()) return error;
    out = value;
    return {};
}
std::string decode(std::string_view text, std::optional<int>& out) {
    text = trim(text);
    if (text.empty()) {
        out.reset();
        return {};
    }
    int value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size()) return "'" + std::string(text) + "' is not a whole number";
    out = value;
    return {};
}
std::string decode(std::string_view text, std::optional<Vec3>& out) {
    if (trim(text).empty()) {
        out.reset();
        return {};
    }
    Vec3 value;
    if (std::string error = decode(text, value); !error.empty()) return error;
    out = value;
    return {};
}
std::string decode(std::string_view text, std::vector<Vec2>& out) {
    std::vector<Vec2> points;
    for (std::string_view part : split(text, ';')) {
        Vec2 p;
        if (std::string error = decode(part, p); !error.empty()) return "point " + std::to_string(points.size() + 1) + ": " + error;
        points.push_back(p);
    }
    out = std::move(points);
    return {};
}
std::string decode(std::string_view text, std::vector<std::string>& out) {
    std::vector<std::string> items;
    for (std::string_view part : split(text, ','))
        if (!part.empty()) items.emplace_back(part);
    out = std::move(items);
    return {};
}
std::string decode(std::string_view text, std::vector<StairQuad>& out) {
    std::vector<StairQuad> quads;
    for (std::string_view part : split(text, ';')) {
        double v[7];
        if (std::string error = parseNumbers(part, 7, v); !error.empty())
            return "quad " + std::to_string(quads.size() + 1) + ": " + error;
        quads.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]});
    }
    out = std::move(quads);
    return {};
}
// "t_ms: x, y; ..." in strictly ascending time (as the format's validation wants them).
std::string decode(std::string_view text, std::vector<Waypoint>& out) {
    std::vector<Waypoint> waypoints;
    for (std::string_view part : split(text, ';')) {
        const std::string where = "waypoint " + std::to_string(waypoints.size() + 1) + ": ";
        const std::size_t colon = part.find(':');
        if (colon == std::string_view::npos) return where + "expected 't_ms: x, y', got '" + std::string(part) + "'";
        const std::string_view time = trim(part.substr(0, colon));
        Waypoint w;
        const auto [ptr, ec] = std::from_chars(time.data(), time.data() + time.size(), w.timeMs);
        if (time.empty() || ec != std::errc() || ptr != time.data() + time.size())
            return where + "'" + std::string(time) + "' is not a time in whole milliseconds";
        if (std::string error = decode(part.substr(colon + 1), w.position); !error.empty()) return where + error;
        if (!waypoints.empty() && w.timeMs <= waypoints.back().timeMs)
            return where + "time " + std::to_string(w.timeMs) + " ms is not after the previous waypoint's " +
                   std::to_string(waypoints.back().timeMs) + " ms; times must ascend";
        waypoints.push_back(w);
    }
    out = std::move(waypoints);
    return {};
}
// `out` holds the current entries on entry: fields the text does not show are kept from them.
std::string decode(std::string_view text, std::vector<WifiModelParams>& out) {
    return parseWifiModels(text, out, out);
}
template <typename E>
    requires std::is_enum_v<E>
std::string decode(std::string_view text, E& out) {
    text = trim(text);
    if (const auto value = enumFromString<E>(text)) {
        out = *value;
        return {};
    }
    std::string expected;
    for (std::string_view name : enumNames<E>()) expected += (expected.empty() ? "" : ", ") + std::string(name);
    return "'" + std::string(text) + "' is not one of " + expected;
}

template <typename E>
std::vector<std::string> choicesOf() {
    std::vector<std::string> names;
    for (std::string_view name : enumNames<E>()) names.emplace_back(name);
    return names;
}

// ------------------------------------------------------------------ property tables

template <typename T>
struct Property {
    PropertyInfo info;
    std::function<std::string(const T&)> get;
    std::function<std::string(T&, std::string_view)> set;
};

enum class Bound { Any, Positive, NonNegative, UnitInterval };

std::string checkBound(double value, Bound bound) {
    switch (bound) {
    case Bound::Positive: return value > 0.0 ? "" : "must be greater than 0";
    case Bound::NonNegative: return value >= 0.0 ? "" : "must not be negative";
    case Bound::UnitInterval: return value >= 0.0 && value <= 1.0 ? "" : "must be between 0 and 1";
    case Bound::Any: break;
    }
    return {};
}

// `access` is a generic lambda returning a reference to the field, for const and non-const T.
template <typename T, typename Access>
Property<T> field(std::string key, PropertyType type, Access access, Bound bound = Bound::Any) {
    using V = std::decay_t<decltype(access(std::declval<T&>()))>;
    PropertyInfo info{std::move(key), type, {}};
    if constexpr (std::is_enum_v<V>) info.choices = choicesOf<V>();
    return Property<T>{
        info,
        [access](const T& element) { return encode(access(element)); },
        [access, bound](T& element, std::string_view text) -> std::string {
            V value = access(element);
            if (std::string error = decode(text, value); !error.empty()) return error;
            if constexpr (std::is_same_v<V, double>)
                if (std::string error = checkBound(value, bound); !error.empty()) return error;
            access(element) = std::move(value);
            return {};
        }};
}

#define FLOOR_FIELD(T, key, type, member, ...) \
    field<T>(key, PropertyType::type, [](auto& e) -> auto& { return e.member; } __VA_OPT__(, ) __VA_ARGS__)

template <typename T>
void addAccess(std::vector<Property<T>>& table) {
    table.push_back(FLOOR_FIELD(T, "access.wheelchair", Bool, access.wheelchair));
    table.push_back(FLOOR_FIELD(T, "access.restricted", Bool, access.restricted));
}

template <typename T>
const std::vector<Property<T>>& tableOf();

template <>
const std::vector<Property<FloorPolygon>>& tableOf() {
    using T = FloorPolygon;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "id", Text, id), FLOOR_FIELD(T, "name", Text, name), FLOOR_FIELD(T, "role", Choice, role),
        FLOOR_FIELD(T, "outdoor", Bool, outdoor), FLOOR_FIELD(T, "points", Points, points)};
    return table;
}

template <>
const std::vector<Property<Wall>>& tableOf() {
    using T = Wall;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "id", Text, id),
        FLOOR_FIELD(T, "start", Point, start),
        FLOOR_FIELD(T, "end", Point, end),
        FLOOR_FIELD(T, "thickness", Number, thickness, Bound::Positive),
        FLOOR_FIELD(T, "height", OptionalNumber, height),
        FLOOR_FIELD(T, "material", Choice, material),
        FLOOR_FIELD(T, "kind", Choice, kind),
        FLOOR_FIELD(T, "joinAtStart", Choice, joinAtStart),
        FLOOR_FIELD(T, "joinAtEnd", Choice, joinAtEnd)};
    return table;
}

template <>
const std::vector<Property<Door>>& tableOf() {
    using T = Door;
    static const std::vector<Property<T>> table = [] {
        std::vector<Property<T>> t{FLOOR_FIELD(T, "id", Text, id),
                                   FLOOR_FIELD(T, "name", Text, name),
                                   FLOOR_FIELD(T, "kind", Choice, kind),
                                   FLOOR_FIELD(T, "offset", Number, offset, Bound::NonNegative),
                                   FLOOR_FIELD(T, "width", Number, width, Bound::Positive),
                                   FLOOR_FIELD(T, "height", Number, height, Bound::Positive),
                                   FLOOR_FIELD(T, "hingeAtEnd", Bool, hingeAtEnd),
                                   FLOOR_FIELD(T, "opensLeft", Bool, opensLeft)};
        addAccess(t);
        return t;
    }();
    return table;
}

template <>
const std::vector<Property<Window>>& tableOf() {
    using T = Window;
    static const std::vector<Property<T>> table{FLOOR_FIELD(T, "id", Text, id),
                                                FLOOR_FIELD(T, "offset", Number, offset, Bound::NonNegative),
                                                FLOOR_FIELD(T, "width", Number, width, Bound::Positive),
                                                FLOOR_FIELD(T, "sill", Number, sill, Bound::NonNegative),
                                                FLOOR_FIELD(T, "height", Number, height, Bound::Positive),
                                                FLOOR_FIELD(T, "material", Choice, material)};
    return table;
}

template <>
const std::vector<Property<Room>>& tableOf() {
    using T = Room;
    static const std::vector<Property<T>> table = [] {
        std::vector<Property<T>> t{FLOOR_FIELD(T, "id", Text, id), FLOOR_FIELD(T, "name", Text, name),
                                   FLOOR_FIELD(T, "category", Text, category),
                                   FLOOR_FIELD(T, "walkable", Bool, walkable),
                                   FLOOR_FIELD(T, "points", Points, points)};
        addAccess(t);
        return t;
    }();
    return table;
}

template <>
const std::vector<Property<PointOfInterest>>& tableOf() {
    using T = PointOfInterest;
    static const std::vector<Property<T>> table = [] {
        std::vector<Property<T>> t{FLOOR_FIELD(T, "id", Text, id), FLOOR_FIELD(T, "name", Text, name),
                                   FLOOR_FIELD(T, "category", Text, category),
                                   FLOOR_FIELD(T, "position", Point, position)};
        addAccess(t);
        return t;
    }();
    return table;
}

template <>
const std::vector<Property<Stair>>& tableOf() {
    using T = Stair;
    static const std::vector<Property<T>> table = [] {
        std::vector<Property<T>> t{FLOOR_FIELD(T, "id", Text, id),
                                   FLOOR_FIELD(T, "name", Text, name),
                                   FLOOR_FIELD(T, "kind", Choice, kind),
                                   FLOOR_FIELD(T, "lowerFloor", FloorRef, lowerFloor),
                                   FLOOR_FIELD(T, "upperFloor", FloorRef, upperFloor),
                                   FLOOR_FIELD(T, "treadDepth", Number, treadDepth, Bound::Positive),
                                   FLOOR_FIELD(T, "direction", Choice, direction),
                                   FLOOR_FIELD(T, "quads", StairQuads, quads)};
        addAccess(t);
        return t;
    }();
    return table;
}

template <>
const std::vector<Property<Elevator>>& tableOf() {
    using T = Elevator;
    static const std::vector<Property<T>> table = [] {
        std::vector<Property<T>> t{FLOOR_FIELD(T, "id", Text, id), FLOOR_FIELD(T, "name", Text, name),
                                   FLOOR_FIELD(T, "floors", TextList, floors),
                                   FLOOR_FIELD(T, "shaft", Points, shaft)};
        addAccess(t);
        return t;
    }();
    return table;
}

template <>
const std::vector<Property<AccessPoint>>& tableOf() {
    using T = AccessPoint;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "id", Text, id), FLOOR_FIELD(T, "name", Text, name),
        FLOOR_FIELD(T, "bssids", TextList, bssids), FLOOR_FIELD(T, "floor", FloorRef, floor),
        FLOOR_FIELD(T, "position", OptionalPoint3, position), FLOOR_FIELD(T, "models", WifiModels, models)};
    return table;
}

template <>
const std::vector<Property<Beacon>>& tableOf() {
    using T = Beacon;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "id", Text, id),           FLOOR_FIELD(T, "name", Text, name),
        FLOOR_FIELD(T, "uuid", Text, uuid),       FLOOR_FIELD(T, "major", OptionalInteger, major),
        FLOOR_FIELD(T, "minor", OptionalInteger, minor), FLOOR_FIELD(T, "mac", Text, mac),
        FLOOR_FIELD(T, "floor", FloorRef, floor), FLOOR_FIELD(T, "position", Point3, position),
        FLOOR_FIELD(T, "txPower", Number, txPower)};
    return table;
}

template <>
const std::vector<Property<ReferenceMeasurement>>& tableOf() {
    using T = ReferenceMeasurement;
    static const std::vector<Property<T>> table{FLOOR_FIELD(T, "id", Text, id),
                                                FLOOR_FIELD(T, "floor", FloorRef, floor),
                                                FLOOR_FIELD(T, "position", Point3, position)};
    return table;
}

template <>
const std::vector<Property<GroundTruthPoint>>& tableOf() {
    using T = GroundTruthPoint;
    static const std::vector<Property<T>> table{FLOOR_FIELD(T, "id", Text, id),
                                                FLOOR_FIELD(T, "floor", FloorRef, floor),
                                                FLOOR_FIELD(T, "position", Point3, position)};
    return table;
}

// A value shown for information only: setting the text it shows is a no-op, anything else is refused.
template <typename T>
Property<T> readOnly(std::string key, std::function<std::string(const T&)> get, std::string why) {
    return Property<T>{{std::move(key), PropertyType::Text, {}, true}, get,
                       [get, why](T& element, std::string_view text) -> std::string {
                           return trim(text) == get(element) ? std::string{} : "is read-only: " + why;
                       }};
}

template <>
const std::vector<Property<ReferenceWalk>>& tableOf() {
    using T = ReferenceWalk;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "id", Text, id),
        FLOOR_FIELD(T, "name", Text, name),
        FLOOR_FIELD(T, "floor", FloorRef, floor),
        FLOOR_FIELD(T, "phoneHeight", Number, phoneHeight),
        FLOOR_FIELD(T, "waypoints", Waypoints, waypoints),
        readOnly<T>("scans", [](const T& walk) { return std::to_string(walk.scans.size()); },
                    "the scans come from the survey and are kept as they are")};
    return table;
}

// Background fields exist only when the floor has a background.
Property<FloorProperties> backgroundField(Property<FloorBackground> inner) {
    std::string key = "background." + inner.info.key;
    return Property<FloorProperties>{
        {key, inner.info.type, inner.info.choices},
        [get = inner.get](const FloorProperties& floor) { return floor.background ? get(*floor.background) : std::string{}; },
        [set = inner.set](FloorProperties& floor, std::string_view text) -> std::string {
            if (!floor.background) return "the floor has no background";
            return set(*floor.background, text);
        }};
}

template <>
const std::vector<Property<FloorProperties>>& tableOf() {
    using T = FloorProperties;
    using B = FloorBackground;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "name", Text, name),
        FLOOR_FIELD(T, "elevation", Number, elevation),
        FLOOR_FIELD(T, "height", Number, height, Bound::Positive),
        FLOOR_FIELD(T, "slabThickness", Number, slabThickness, Bound::NonNegative),
        backgroundField(FLOOR_FIELD(B, "path", Text, path)),
        backgroundField(FLOOR_FIELD(B, "position", Point, position)),
        backgroundField(FLOOR_FIELD(B, "width", Number, width, Bound::Positive)),
        backgroundField(FLOOR_FIELD(B, "height", Number, height, Bound::Positive)),
        backgroundField(FLOOR_FIELD(B, "rotationDeg", Number, rotationDeg)),
        backgroundField(FLOOR_FIELD(B, "opacity", Number, opacity, Bound::UnitInterval)),
        backgroundField(FLOOR_FIELD(B, "locked", Bool, locked)),
        backgroundField(FLOOR_FIELD(B, "visible", Bool, visible))};
    return table;
}

// Origin fields read empty without an origin; setting one starts an origin at the plan's (0, 0, 0).
Property<BuildingProperties> originField(Property<GeoOrigin> inner, double GeoOrigin::*member, double low, double high) {
    std::string key = "georeference.origin." + inner.info.key;
    return Property<BuildingProperties>{
        {key, inner.info.type, inner.info.choices},
        [get = inner.get](const BuildingProperties& building) {
            return building.georeference.origin ? get(*building.georeference.origin) : std::string{};
        },
        [set = inner.set, member, low, high](BuildingProperties& building, std::string_view text) -> std::string {
            GeoOrigin origin = building.georeference.origin.value_or(GeoOrigin{});
            if (std::string error = set(origin, text); !error.empty()) return error;
            if (origin.*member < low || origin.*member > high)
                return "must be between " + formatNumber(low) + " and " + formatNumber(high);
            building.georeference.origin = origin;
            return {};
        }};
}

template <>
const std::vector<Property<BuildingProperties>>& tableOf() {
    using T = BuildingProperties;
    using O = GeoOrigin;
    static const std::vector<Property<T>> table{
        FLOOR_FIELD(T, "name", Text, name),
        FLOOR_FIELD(T, "northAngle", Number, northAngleDeg),
        FLOOR_FIELD(T, "groundAltitude", Number, groundAltitude),
        originField(FLOOR_FIELD(O, "latitude", Number, latitude), &O::latitude, -90.0, 90.0),
        originField(FLOOR_FIELD(O, "longitude", Number, longitude), &O::longitude, -180.0, 180.0),
        originField(FLOOR_FIELD(O, "rotation", Number, rotationDeg), &O::rotationDeg, -360.0, 360.0)};
    return table;
}

template <typename T>
std::vector<PropertyInfo> infosOf() {
    std::vector<PropertyInfo> infos;
    for (const auto& property : tableOf<T>()) infos.push_back(property.info);
    return infos;
}

template <typename T>
const Property<T>* find(std::string_view key) {
    for (const auto& property : tableOf<T>())
        if (property.info.key == key) return &property;
    return nullptr;
}

}  // namespace

std::string formatNumber(double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::vector<PropertyInfo> elementProperties(ElementKind kind) {
    return std::visit([](const auto& element) { return infosOf<std::decay_t<decltype(element)>>(); },
                      defaultElement(kind));
}

std::vector<PropertyInfo> floorProperties() { return infosOf<FloorProperties>(); }

std::optional<std::string> elementProperty(const ElementValue& value, std::string_view key) {
    return std::visit(
        [&](const auto& element) -> std::optional<std::string> {
            const auto* property = find<std::decay_t<decltype(element)>>(key);
            if (!property) return std::nullopt;
            return property->get(element);
        },
        value);
}

std::optional<std::string> floorProperty(const FloorProperties& floor, std::string_view key) {
    const auto* property = find<FloorProperties>(key);
    if (!property) return std::nullopt;
    return property->get(floor);
}

std::string setElementProperty(ElementValue& value, std::string_view key, std::string_view text) {
    return std::visit(
        [&](auto& element) -> std::string {
            using T = std::decay_t<decltype(element)>;
            const auto* property = find<T>(key);
            if (!property) return "a " + std::string(toString(kindOf(value))) + " has no property '" + std::string(key) + "'";
            T changed = element;
            if (std::string error = property->set(changed, text); !error.empty())
                return std::string(key) + ": " + error;
            if (changed.id.empty()) return "id: must not be empty";
            element = std::move(changed);
            return {};
        },
        value);
}

std::string setFloorProperty(FloorProperties& floor, std::string_view key, std::string_view text) {
    const auto* property = find<FloorProperties>(key);
    if (!property) return "a floor has no property '" + std::string(key) + "'";
    FloorProperties changed = floor;
    if (std::string error = property->set(changed, text); !error.empty()) return std::string(key) + ": " + error;
    floor = std::move(changed);
    return {};
}

std::vector<PropertyInfo> buildingProperties() { return infosOf<BuildingProperties>(); }

std::optional<std::string> buildingProperty(const BuildingProperties& building, std::string_view key) {
    const auto* property = find<BuildingProperties>(key);
    if (!property) return std::nullopt;
    return property->get(building);
}

std::string setBuildingProperty(BuildingProperties& building, std::string_view key, std::string_view text) {
    const auto* property = find<BuildingProperties>(key);
    if (!property) return "a building has no property '" + std::string(key) + "'";
    BuildingProperties changed = building;
    if (std::string error = property->set(changed, text); !error.empty()) return std::string(key) + ": " + error;
    building = std::move(changed);
    return {};
}

}  // namespace libfloor::editor
