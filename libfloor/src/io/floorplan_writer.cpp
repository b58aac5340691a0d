// SPDX-License-Identifier: GPL-3.0-or-later
// The canonical text of a building. Every field is written, defaults included, so that changing
// a default in code never changes the meaning of an existing file; unset optionals and empty
// lists of child elements are left out (the reader gives them back as unset / empty).
#include <libfloor/io/floorplan_json.hpp>

#include <libfloor/model/enum_names.hpp>

#include <nlohmann/json.hpp>

#include <type_traits>

namespace libfloor {
namespace {

using Json = nlohmann::ordered_json;

Json toJson(double value) { return value; }
Json toJson(int value) { return value; }
Json toJson(std::int64_t value) { return value; }
Json toJson(bool value) { return value; }
Json toJson(const std::string& value) { return value; }
Json toJson(Vec2 value) { return Json::array({value.x, value.y}); }
Json toJson(Vec3 value) { return Json::array({value.x, value.y, value.z}); }

template <typename Enum>
    requires std::is_enum_v<Enum>
Json toJson(Enum value) {
    return std::string(toString(value));
}

Json toJson(const std::map<std::string, double>& values) {
    Json out = Json::object();
    for (const auto& [key, value] : values) out[key] = value;
    return out;
}

Json toJson(const Access& access);
Json toJson(const FloorPolygon& polygon);
Json toJson(const Door& door);
Json toJson(const Window& window);
Json toJson(const Wall& wall);
Json toJson(const Room& room);
Json toJson(const PointOfInterest& poi);
Json toJson(const FloorBackground& background);
Json toJson(const Floor& floor);
Json toJson(const StairQuad& quad);
Json toJson(const Stair& stair);
Json toJson(const Elevator& elevator);
Json toJson(const WifiModelParams& params);
Json toJson(const AccessPoint& accessPoint);
Json toJson(const Beacon& beacon);
Json toJson(const WifiReading& reading);
Json toJson(const WifiScan& scan);
Json toJson(const ReferenceMeasurement& reference);
Json toJson(const Waypoint& waypoint);
Json toJson(const ReferenceWalk& walk);
Json toJson(const GroundTruthPoint& point);
Json toJson(const GeoCorrespondence& correspondence);
Json toJson(const GeoOrigin& origin);
Json toJson(const Georeference& georeference);

template <typename Item>
Json toJson(const std::vector<Item>& items) {
    Json out = Json::array();
    for (const Item& item : items) out.push_back(toJson(item));
    return out;
}

// Builds one object in declaration order.
class ObjectWriter {
public:
    template <typename Value>
    ObjectWriter& always(const char* key, const Value& value) {
        m_object[key] = toJson(value);
        return *this;
    }
    template <typename Value>
    ObjectWriter& ifSet(const char* key, const std::optional<Value>& value) {
        if (value) m_object[key] = toJson(*value);
        return *this;
    }
    ObjectWriter& ifTrue(const char* key, bool value) {
        if (value) m_object[key] = true;
        return *this;
    }
    template <typename Container>
    ObjectWriter& ifNotEmpty(const char* key, const Container& values) {
        if (!values.empty()) m_object[key] = toJson(values);
        return *this;
    }
    Json take() { return std::move(m_object); }

private:
    Json m_object = Json::object();
};

Json toJson(const Access& access) {
    return ObjectWriter{}.always("wheelchair", access.wheelchair).always("restricted", access.restricted).take();
}

Json toJson(const FloorPolygon& polygon) {
    return ObjectWriter{}
        .always("id", polygon.id)
        .always("name", polygon.name)
        .always("role", polygon.role)
        .always("outdoor", polygon.outdoor)
        .always("points", polygon.points)
        .take();
}

Json toJson(const Door& door) {
    return ObjectWriter{}
        .always("id", door.id)
        .always("name", door.name)
        .always("kind", door.kind)
        .always("offset", door.offset)
        .always("width", door.width)
        .always("height", door.height)
        .always("hingeAtEnd", door.hingeAtEnd)
        .always("opensLeft", door.opensLeft)
        .always("access", door.access)
        .take();
}

Json toJson(const Window& window) {
    return ObjectWriter{}
        .always("id", window.id)
        .always("offset", window.offset)
        .always("width", window.width)
        .always("sill", window.sill)
        .always("height", window.height)
        .always("material", window.material)
        .take();
}

Json toJson(const Wall& wall) {
    return ObjectWriter{}
        .always("id", wall.id)
        .always("start", wall.start)
        .always("end", wall.end)
        .always("thickness", wall.thickness)
        .ifSet("height", wall.height)
        .always("material", wall.material)
        .always("kind", wall.kind)
        .always("joinAtStart", wall.joinAtStart)
        .always("joinAtEnd", wall.joinAtEnd)
        .ifNotEmpty("doors", wall.doors)
        .ifNotEmpty("windows", wall.windows)
        .take();
}

Json toJson(const Room& room) {
    return ObjectWriter{}
        .always("id", room.id)
        .always("name", room.name)
        .always("category", room.category)
        .always("points", room.points)
        .always("walkable", room.walkable)
        .always("access", room.access)
        .take();
}

Json toJson(const PointOfInterest& poi) {
    return ObjectWriter{}
        .always("id", poi.id)
        .always("name", poi.name)
        .always("category", poi.category)
        .always("position", poi.position)
        .always("access", poi.access)
        .take();
}

Json toJson(const FloorBackground& background) {
    return ObjectWriter{}
        .always("path", background.path)
        .always("page", background.page)
        .always("position", background.position)
        .always("width", background.width)
        .always("height", background.height)
        .always("rotationDeg", background.rotationDeg)
        .always("opacity", background.opacity)
        .always("locked", background.locked)
        .always("visible", background.visible)
        .take();
}

Json toJson(const Floor& floor) {
    return ObjectWriter{}
        .always("id", floor.id)
        .always("name", floor.name)
        .always("elevation", floor.elevation)
        .always("height", floor.height)
        .always("slabThickness", floor.slabThickness)
        .ifNotEmpty("polygons", floor.polygons)
        .ifNotEmpty("walls", floor.walls)
        .ifNotEmpty("rooms", floor.rooms)
        .ifNotEmpty("pois", floor.pois)
        .ifSet("background", floor.background)
        .take();
}

Json toJson(const StairQuad& quad) {
    return ObjectWriter{}.always("start", quad.start).always("end", quad.end).always("width", quad.width).take();
}

Json toJson(const Stair& stair) {
    return ObjectWriter{}
        .always("id", stair.id)
        .always("name", stair.name)
        .always("kind", stair.kind)
        .always("lowerFloor", stair.lowerFloor)
        .always("upperFloor", stair.upperFloor)
        .always("quads", stair.quads)
        .always("treadDepth", stair.treadDepth)
        .always("direction", stair.direction)
        .always("access", stair.access)
        .take();
}

Json toJson(const Elevator& elevator) {
    return ObjectWriter{}
        .always("id", elevator.id)
        .always("name", elevator.name)
        .always("shaft", elevator.shaft)
        .always("floors", elevator.floors)
        .always("access", elevator.access)
        .take();
}

Json toJson(const WifiModelParams& params) {
    return ObjectWriter{}
        .always("model", params.model)
        .ifSet("position", params.position)
        .always("floor", params.floor)
        .always("txPower", params.txPower)
        .always("exponent", params.exponent)
        .always("floorAttenuation", params.floorAttenuation)
        .ifNotEmpty("wallAttenuation", params.wallAttenuation)
        .ifNotEmpty("perFloorOffset", params.perFloorOffset)
        .always("rmse", params.rmse)
        .always("observations", params.observations)
        .always("region", params.region)
        .take();
}

Json toJson(const AccessPoint& accessPoint) {
    return ObjectWriter{}
        .always("id", accessPoint.id)
        .always("name", accessPoint.name)
        .ifNotEmpty("bssids", accessPoint.bssids)
        .always("floor", accessPoint.floor)
        .ifSet("position", accessPoint.position)
        .ifNotEmpty("models", accessPoint.models)
        .ifTrue("proposed", accessPoint.proposed)
        .take();
}

Json toJson(const Beacon& beacon) {
    return ObjectWriter{}
        .always("id", beacon.id)
        .always("name", beacon.name)
        .always("uuid", beacon.uuid)
        .ifSet("major", beacon.major)
        .ifSet("minor", beacon.minor)
        .always("mac", beacon.mac)
        .always("floor", beacon.floor)
        .always("position", beacon.position)
        .always("txPower", beacon.txPower)
        .ifTrue("proposed", beacon.proposed)
        .take();
}

Json toJson(const WifiReading& reading) {
    return ObjectWriter{}
        .always("bssid", reading.bssid)
        .always("rssi", reading.rssi)
        .always("frequency", reading.frequency)
        .take();
}

Json toJson(const WifiScan& scan) {
    return ObjectWriter{}.always("timeMs", scan.timeMs).ifNotEmpty("readings", scan.readings).take();
}

Json toJson(const ReferenceMeasurement& reference) {
    return ObjectWriter{}
        .always("id", reference.id)
        .always("floor", reference.floor)
        .always("position", reference.position)
        .ifSet("timeMs", reference.timeMs)
        .ifNotEmpty("scans", reference.scans)
        .take();
}

Json toJson(const Waypoint& waypoint) {
    return ObjectWriter{}.always("timeMs", waypoint.timeMs).always("position", waypoint.position).take();
}

Json toJson(const ReferenceWalk& walk) {
    return ObjectWriter{}
        .always("id", walk.id)
        .always("name", walk.name)
        .always("floor", walk.floor)
        .always("phoneHeight", walk.phoneHeight)
        .ifNotEmpty("waypoints", walk.waypoints)
        .ifNotEmpty("scans", walk.scans)
        .take();
}

Json toJson(const GroundTruthPoint& point) {
    return ObjectWriter{}.always("id", point.id).always("floor", point.floor).always("position", point.position).take();
}

Json toJson(const GeoCorrespondence& correspondence) {
    return ObjectWriter{}
        .always("latitude", correspondence.latitude)
        .always("longitude", correspondence.longitude)
        .always("altitude", correspondence.altitude)
        .always("local", correspondence.local)
        .take();
}

Json toJson(const GeoOrigin& origin) {
    return ObjectWriter{}
        .always("latitude", origin.latitude)
        .always("longitude", origin.longitude)
        .always("altitude", origin.altitude)
        .always("local", origin.local)
        .always("rotationDeg", origin.rotationDeg)
        .take();
}

Json toJson(const Georeference& georeference) {
    return ObjectWriter{}
        .ifSet("origin", georeference.origin)
        .ifNotEmpty("correspondences", georeference.correspondences)
        .take();
}

Json toJson(const Building& building) {
    return ObjectWriter{}
        .always("formatVersion", kFloorplanFormatVersion)
        .always("id", building.id)
        .always("name", building.name)
        .always("georeference", building.georeference)
        .always("northAngleDeg", building.northAngleDeg)
        .always("groundAltitude", building.groundAltitude)
        .ifNotEmpty("floors", building.floors)
        .ifNotEmpty("stairs", building.stairs)
        .ifNotEmpty("elevators", building.elevators)
        .ifNotEmpty("accessPoints", building.accessPoints)
        .ifNotEmpty("beacons", building.beacons)
        .ifNotEmpty("references", building.references)
        .ifNotEmpty("walks", building.walks)
        .ifNotEmpty("groundTruth", building.groundTruth)
        .take();
}

}  // namespace

namespace {

bool isNumberArray(const Json& value) {
    if (!value.is_array() || value.empty()) return false;
    for (const Json& item : value)
        if (!item.is_number()) return false;
    return true;
}

// nlohmann's pretty printer puts every number of a coordinate on its own line, which makes
// plans unreadable and diffs noisy. This printer keeps the same JSON but writes arrays of
// numbers ([x, y], [x, y, z]) on one line, so a point list has one point per line.
// Scalars are printed by nlohmann (shortest round-trip numbers, UTF-8 kept; `replace` turns a
// string that is not valid UTF-8 — possible only in a Building built in code, the reader rejects
// such files — into U+FFFD instead of throwing).
void writeCanonical(const Json& value, int depth, std::string& out) {
    const auto indent = [&](int level) { out.append(static_cast<std::size_t>(level) * 2, ' '); };
    if (value.is_object()) {
        if (value.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (const auto& [key, item] : value.items()) {
            if (!first) out += ",\n";
            first = false;
            indent(depth + 1);
            out += Json(key).dump(-1, ' ', false, Json::error_handler_t::replace);
            out += ": ";
            writeCanonical(item, depth + 1, out);
        }
        out += '\n';
        indent(depth);
        out += '}';
    } else if (value.is_array()) {
        if (value.empty()) {
            out += "[]";
        } else if (isNumberArray(value)) {
            out += '[';
            for (std::size_t i = 0; i < value.size(); ++i) {
                if (i > 0) out += ", ";
                out += value[i].dump();
            }
            out += ']';
        } else {
            out += "[\n";
            for (std::size_t i = 0; i < value.size(); ++i) {
                if (i > 0) out += ",\n";
                indent(depth + 1);
                writeCanonical(value[i], depth + 1, out);
            }
            out += '\n';
            indent(depth);
            out += ']';
        }
    } else {
        out += value.dump(-1, ' ', false, Json::error_handler_t::replace);
    }
}

}  // namespace

std::string serializeFloorplan(const Building& building) {
    std::string text;
    writeCanonical(toJson(building), 0, text);
    text += '\n';
    return text;
}

}  // namespace libfloor
