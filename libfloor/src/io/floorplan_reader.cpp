// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/floorplan_reader.hpp"

#include "io/edit_distance.hpp"

#include <libfloor/model/enum_names.hpp>

#include <cmath>
#include <limits>
#include <type_traits>

namespace libfloor {
namespace {

using Json = JsonDocument;

// Collects diagnostics and knows the ids of the elements being read, innermost last.
class Reader {
public:
    // A hostile file can hold millions of errors; past this many, only count them.
    static constexpr std::size_t kMaxReported = 1000;

    bool acceptsMore() const { return m_diagnostics.size() < kMaxReported; }

    void error(const std::string& pointer, std::string message, std::string hint = {}) {
        if (!acceptsMore()) {
            ++m_suppressed;
            return;
        }
        Diagnostic d;
        d.code = "schema";
        d.elementId = enclosingId();
        d.pointer = pointer;
        d.message = std::move(message);
        d.hint = std::move(hint);
        m_diagnostics.push_back(std::move(d));
    }

    void enterElement(const Json& value) {
        const auto id = value.is_object() ? value.find("id") : value.end();
        m_ids.push_back(id != value.end() && id->is_string() ? id->get<std::string>() : std::string{});
    }
    void leaveElement() { m_ids.pop_back(); }

    std::vector<Diagnostic> takeDiagnostics() {
        if (m_suppressed > 0) {
            Diagnostic d;
            d.code = "schema";
            d.message = std::to_string(m_suppressed) + " more errors are not listed";
            d.hint = "fix the errors above and load the file again";
            m_diagnostics.push_back(std::move(d));
            m_suppressed = 0;
        }
        return std::move(m_diagnostics);
    }
    bool failed() const { return !m_diagnostics.empty(); }

private:
    std::string enclosingId() const {
        for (auto it = m_ids.rbegin(); it != m_ids.rend(); ++it)
            if (!it->empty()) return *it;
        return {};
    }

    std::vector<Diagnostic> m_diagnostics;
    std::size_t m_suppressed = 0;
    std::vector<std::string> m_ids;
};

// An element's id labels every error found inside it, including those in keys before "id".
class ElementScope {
public:
    ElementScope(Reader& reader, const Json& value) : m_reader(reader) { m_reader.enterElement(value); }
    ~ElementScope() { m_reader.leaveElement(); }
    ElementScope(const ElementScope&) = delete;
    ElementScope& operator=(const ElementScope&) = delete;

private:
    Reader& m_reader;
};

std::string describe(const Json& value) {
    switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
    }
}

void typeError(Reader& reader, const std::string& pointer, const std::string& expected, const Json& value) {
    reader.error(pointer, "expected " + expected + ", found " + describe(value));
}

std::string joinNames(std::span<const std::string_view> names) {
    std::string out;
    for (std::string_view name : names) {
        if (!out.empty()) out += ", ";
        out += '\'' + std::string(name) + '\'';
    }
    return out;
}

// ---------------------------------------------------------------- values

void read(Reader& reader, const Json& value, const std::string& pointer, double& out) {
    if (!value.is_number()) return typeError(reader, pointer, "a number", value);
    const double number = value.get<double>();
    if (!std::isfinite(number)) return reader.error(pointer, "the number is not finite", "write a finite number");
    out = number;
}

// JSON Schema's "integer" is a mathematical integer, so 3.0 is accepted as 3.
template <typename Integer>
void readInteger(Reader& reader, const Json& value, const std::string& pointer, Integer& out) {
    constexpr auto lowest = std::numeric_limits<Integer>::min();
    constexpr auto highest = std::numeric_limits<Integer>::max();
    const std::string range = "between " + std::to_string(lowest) + " and " + std::to_string(highest);
    if (value.is_number_unsigned()) {
        const auto number = value.get<std::uint64_t>();
        if (number > static_cast<std::uint64_t>(highest)) return reader.error(pointer, "the integer must be " + range);
        out = static_cast<Integer>(number);
    } else if (value.is_number_integer()) {
        const auto number = value.get<std::int64_t>();
        if (number < lowest || number > highest) return reader.error(pointer, "the integer must be " + range);
        out = static_cast<Integer>(number);
    } else if (value.is_number_float()) {
        const double number = value.get<double>();
        // 2^63 is exactly representable; anything at or above it does not fit an int64.
        if (!std::isfinite(number) || number != std::floor(number) || number < static_cast<double>(lowest) ||
            number >= -static_cast<double>(lowest) || number > static_cast<double>(highest))
            return reader.error(pointer, "expected an integer " + range + ", found " + value.dump());
        out = static_cast<Integer>(number);
    } else {
        typeError(reader, pointer, "an integer", value);
    }
}

void read(Reader& reader, const Json& value, const std::string& pointer, int& out) {
    readInteger(reader, value, pointer, out);
}
void read(Reader& reader, const Json& value, const std::string& pointer, std::int64_t& out) {
    readInteger(reader, value, pointer, out);
}

void read(Reader& reader, const Json& value, const std::string& pointer, bool& out) {
    if (!value.is_boolean()) return typeError(reader, pointer, "true or false", value);
    out = value.get<bool>();
}

void read(Reader& reader, const Json& value, const std::string& pointer, std::string& out) {
    if (!value.is_string()) return typeError(reader, pointer, "a string", value);
    out = value.get<std::string>();
}

template <typename Enum>
    requires std::is_enum_v<Enum>
void read(Reader& reader, const Json& value, const std::string& pointer, Enum& out) {
    const std::string allowed = "use one of " + joinNames(enumNames<Enum>());
    if (!value.is_string()) {
        reader.error(pointer, "expected a name, found " + describe(value), allowed);
        return;
    }
    const auto& name = value.get_ref<const std::string&>();
    if (const auto parsed = enumFromString<Enum>(name)) {
        out = *parsed;
        return;
    }
    const std::string close = closestMatch(name, enumNames<Enum>());
    reader.error(pointer, "'" + name + "' is not an allowed name",
                 close.empty() ? allowed : "did you mean '" + close + "'? (" + allowed + ")");
}

// Reads [x, y] / [x, y, z] into `coordinates`.
void readCoordinates(Reader& reader, const Json& value, const std::string& pointer, double* coordinates,
                     std::size_t count, const char* shape) {
    if (!value.is_array() || value.size() != count) {
        reader.error(pointer, std::string("expected ") + shape + ", found " +
                                  (value.is_array() ? "an array of " + std::to_string(value.size()) + " values"
                                                    : describe(value)));
        return;
    }
    for (std::size_t i = 0; i < count; ++i) read(reader, value[i], pointer + '/' + std::to_string(i), coordinates[i]);
}

void read(Reader& reader, const Json& value, const std::string& pointer, Vec2& out) {
    double xy[2] = {out.x, out.y};
    readCoordinates(reader, value, pointer, xy, 2, "a point [x, y]");
    out = {xy[0], xy[1]};
}

void read(Reader& reader, const Json& value, const std::string& pointer, Vec3& out) {
    double xyz[3] = {out.x, out.y, out.z};
    readCoordinates(reader, value, pointer, xyz, 3, "a point [x, y, z]");
    out = {xyz[0], xyz[1], xyz[2]};
}

void read(Reader& reader, const Json& value, const std::string& pointer, std::map<std::string, double>& out) {
    if (!value.is_object()) return typeError(reader, pointer, "an object of numbers", value);
    for (const auto& [key, number] : value.items()) {
        double parsed = 0.0;
        read(reader, number, pointer + '/' + escapePointerToken(key), parsed);
        out[key] = parsed;
    }
}

// Structs are read by the functions below; declared here for the vector and optional readers.
void read(Reader&, const Json&, const std::string&, Access&);
void read(Reader&, const Json&, const std::string&, FloorPolygon&);
void read(Reader&, const Json&, const std::string&, Door&);
void read(Reader&, const Json&, const std::string&, Window&);
void read(Reader&, const Json&, const std::string&, Wall&);
void read(Reader&, const Json&, const std::string&, Room&);
void read(Reader&, const Json&, const std::string&, PointOfInterest&);
void read(Reader&, const Json&, const std::string&, FloorBackground&);
void read(Reader&, const Json&, const std::string&, Floor&);
void read(Reader&, const Json&, const std::string&, StairQuad&);
void read(Reader&, const Json&, const std::string&, Stair&);
void read(Reader&, const Json&, const std::string&, Elevator&);
void read(Reader&, const Json&, const std::string&, WifiModelParams&);
void read(Reader&, const Json&, const std::string&, AccessPoint&);
void read(Reader&, const Json&, const std::string&, Beacon&);
void read(Reader&, const Json&, const std::string&, WifiReading&);
void read(Reader&, const Json&, const std::string&, WifiScan&);
void read(Reader&, const Json&, const std::string&, ReferenceMeasurement&);
void read(Reader&, const Json&, const std::string&, Waypoint&);
void read(Reader&, const Json&, const std::string&, ReferenceWalk&);
void read(Reader&, const Json&, const std::string&, GroundTruthPoint&);
void read(Reader&, const Json&, const std::string&, GeoCorrespondence&);
void read(Reader&, const Json&, const std::string&, GeoOrigin&);
void read(Reader&, const Json&, const std::string&, Georeference&);

template <typename Item>
void read(Reader& reader, const Json& value, const std::string& pointer, std::vector<Item>& out) {
    if (!value.is_array()) return typeError(reader, pointer, "an array", value);
    out.clear();
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
        Item item{};
        read(reader, value[i], pointer + '/' + std::to_string(i), item);
        out.push_back(std::move(item));
    }
}

template <typename Value>
void read(Reader& reader, const Json& value, const std::string& pointer, std::optional<Value>& out) {
    Value parsed{};
    read(reader, value, pointer, parsed);
    out = std::move(parsed);
}

// ---------------------------------------------------------------- objects

enum class Need {
    Optional,  // missing: the struct's default
    Required,
    RequiredName,  // required and not empty: ids and floor references
};

// The keys of one JSON object, read in declaration order; what is left at the end is unknown.
class Fields {
public:
    Fields(Reader& reader, const Json& value, std::string pointer, std::string_view what)
        : m_reader(reader), m_value(value), m_pointer(std::move(pointer)), m_what(what) {
        if (!value.is_object()) typeError(reader, m_pointer, "an object (" + m_what + ")", value);
    }

    template <typename Value>
    void field(std::string_view key, Value& out, Need need = Need::Optional, std::size_t minItems = 0) {
        m_known.push_back(key);
        if (!m_value.is_object()) return;
        const auto found = m_value.find(std::string(key));
        if (found == m_value.end()) {
            if (need != Need::Optional)
                m_reader.error(m_pointer, m_what + " has no \"" + std::string(key) + "\"",
                               "\"" + std::string(key) + "\" is required");
            return;
        }
        const std::string pointer = m_pointer + '/' + std::string(key);
        read(m_reader, *found, pointer, out);
        if constexpr (std::is_same_v<Value, std::string>) {
            if (need == Need::RequiredName && found->is_string() && out.empty())
                m_reader.error(pointer, "\"" + std::string(key) + "\" must not be empty");
        }
        if (minItems > 0 && found->is_array() && found->size() < minItems)
            m_reader.error(pointer, "needs at least " + std::to_string(minItems) + " entries, has " +
                                        std::to_string(found->size()));
    }

    // Reports the keys no field() asked for: they would be lost on the next save.
    void rejectUnknownKeys() {
        if (!m_value.is_object()) return;
        for (const auto& [key, unused] : m_value.items()) {
            if (std::find(m_known.begin(), m_known.end(), key) != m_known.end()) continue;
            if (!m_reader.acceptsMore()) {
                m_reader.error(m_pointer, "unknown key");  // counted only
                continue;
            }
            const std::string close = closestMatch(key, m_known);
            m_reader.error(m_pointer + '/' + escapePointerToken(key),
                           "unknown key \"" + key + "\" in " + m_what,
                           close.empty() ? "allowed keys: " + joinNames(m_known) : "did you mean '" + close + "'?");
        }
    }

private:
    Reader& m_reader;
    const Json& m_value;
    std::string m_pointer;
    std::string m_what;
    std::vector<std::string_view> m_known;
};

constexpr std::size_t kPolygonMinPoints = 3;

void read(Reader& reader, const Json& value, const std::string& pointer, Access& out) {
    Fields f(reader, value, pointer, "access");
    f.field("wheelchair", out.wheelchair);
    f.field("restricted", out.restricted);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, FloorPolygon& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "polygon");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("role", out.role);
    f.field("outdoor", out.outdoor);
    f.field("points", out.points, Need::Required, kPolygonMinPoints);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Door& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "door");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("kind", out.kind);
    f.field("offset", out.offset, Need::Required);
    f.field("width", out.width);
    f.field("height", out.height);
    f.field("hingeAtEnd", out.hingeAtEnd);
    f.field("opensLeft", out.opensLeft);
    f.field("access", out.access);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Window& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "window");
    f.field("id", out.id, Need::RequiredName);
    f.field("offset", out.offset, Need::Required);
    f.field("width", out.width);
    f.field("sill", out.sill);
    f.field("height", out.height);
    f.field("material", out.material);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Wall& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "wall");
    f.field("id", out.id, Need::RequiredName);
    f.field("start", out.start, Need::Required);
    f.field("end", out.end, Need::Required);
    f.field("thickness", out.thickness);
    f.field("height", out.height);
    f.field("material", out.material);
    f.field("kind", out.kind);
    f.field("joinAtStart", out.joinAtStart);
    f.field("joinAtEnd", out.joinAtEnd);
    f.field("doors", out.doors);
    f.field("windows", out.windows);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Room& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "room");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("category", out.category);
    f.field("points", out.points, Need::Required, kPolygonMinPoints);
    f.field("walkable", out.walkable);
    f.field("access", out.access);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, PointOfInterest& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "point of interest");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("category", out.category);
    f.field("position", out.position, Need::Required);
    f.field("access", out.access);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, FloorBackground& out) {
    Fields f(reader, value, pointer, "background");
    f.field("path", out.path, Need::RequiredName);
    f.field("page", out.page);
    f.field("position", out.position);
    f.field("width", out.width);
    f.field("height", out.height);
    f.field("rotationDeg", out.rotationDeg);
    f.field("opacity", out.opacity);
    f.field("locked", out.locked);
    f.field("visible", out.visible);
    f.rejectUnknownKeys();
    if (out.page < 0) reader.error(pointer + "/page", "the page number must not be negative (pages count from 0)");
}

void read(Reader& reader, const Json& value, const std::string& pointer, Floor& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "floor");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("elevation", out.elevation);
    f.field("height", out.height);
    f.field("slabThickness", out.slabThickness);
    f.field("polygons", out.polygons);
    f.field("walls", out.walls);
    f.field("rooms", out.rooms);
    f.field("pois", out.pois);
    f.field("background", out.background);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, StairQuad& out) {
    Fields f(reader, value, pointer, "stair quad");
    f.field("start", out.start, Need::Required);
    f.field("end", out.end, Need::Required);
    f.field("width", out.width);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Stair& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "stair");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("kind", out.kind);
    f.field("lowerFloor", out.lowerFloor, Need::RequiredName);
    f.field("upperFloor", out.upperFloor, Need::RequiredName);
    f.field("quads", out.quads, Need::Required, 1);
    f.field("treadDepth", out.treadDepth);
    f.field("direction", out.direction);
    f.field("access", out.access);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Elevator& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "elevator");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("shaft", out.shaft, Need::Required, kPolygonMinPoints);
    f.field("floors", out.floors, Need::Required, 1);
    f.field("access", out.access);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, WifiModelParams& out) {
    Fields f(reader, value, pointer, "wifi model");
    f.field("model", out.model, Need::RequiredName);
    f.field("position", out.position);
    f.field("floor", out.floor);
    f.field("txPower", out.txPower);
    f.field("exponent", out.exponent);
    f.field("floorAttenuation", out.floorAttenuation);
    f.field("wallAttenuation", out.wallAttenuation);
    f.field("perFloorOffset", out.perFloorOffset);
    f.field("rmse", out.rmse);
    f.field("observations", out.observations);
    f.field("region", out.region);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, AccessPoint& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "access point");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("bssids", out.bssids);
    f.field("floor", out.floor);
    f.field("position", out.position);
    f.field("models", out.models);
    f.field("proposed", out.proposed);
    f.rejectUnknownKeys();
}

void readBeaconNumber(Reader& reader, const std::string& pointer, const std::optional<int>& number) {
    if (number && (*number < 0 || *number > 65535))
        reader.error(pointer, "iBeacon major and minor numbers lie between 0 and 65535, this one is " +
                                  std::to_string(*number));
}

void read(Reader& reader, const Json& value, const std::string& pointer, Beacon& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "beacon");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("uuid", out.uuid);
    f.field("major", out.major);
    f.field("minor", out.minor);
    f.field("mac", out.mac);
    f.field("floor", out.floor, Need::RequiredName);
    f.field("position", out.position, Need::Required);
    f.field("txPower", out.txPower);
    f.field("proposed", out.proposed);
    f.rejectUnknownKeys();
    readBeaconNumber(reader, pointer + "/major", out.major);
    readBeaconNumber(reader, pointer + "/minor", out.minor);
}

void read(Reader& reader, const Json& value, const std::string& pointer, WifiReading& out) {
    Fields f(reader, value, pointer, "wifi reading");
    f.field("bssid", out.bssid, Need::RequiredName);
    f.field("rssi", out.rssi, Need::Required);
    f.field("frequency", out.frequency);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, WifiScan& out) {
    Fields f(reader, value, pointer, "wifi scan");
    f.field("timeMs", out.timeMs, Need::Required);
    f.field("readings", out.readings);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, ReferenceMeasurement& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "reference measurement");
    f.field("id", out.id, Need::RequiredName);
    f.field("floor", out.floor, Need::RequiredName);
    f.field("position", out.position, Need::Required);
    f.field("timeMs", out.timeMs);
    f.field("scans", out.scans);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Waypoint& out) {
    Fields f(reader, value, pointer, "waypoint");
    f.field("timeMs", out.timeMs, Need::Required);
    f.field("position", out.position, Need::Required);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, ReferenceWalk& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "reference walk");
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("floor", out.floor, Need::RequiredName);
    f.field("phoneHeight", out.phoneHeight);
    f.field("waypoints", out.waypoints);
    f.field("scans", out.scans);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, GroundTruthPoint& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, pointer, "ground-truth point");
    f.field("id", out.id, Need::RequiredName);
    f.field("floor", out.floor, Need::RequiredName);
    f.field("position", out.position, Need::Required);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, GeoCorrespondence& out) {
    Fields f(reader, value, pointer, "geo correspondence");
    f.field("latitude", out.latitude, Need::Required);
    f.field("longitude", out.longitude, Need::Required);
    f.field("altitude", out.altitude);
    f.field("local", out.local, Need::Required);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, GeoOrigin& out) {
    Fields f(reader, value, pointer, "geo origin");
    f.field("latitude", out.latitude, Need::Required);
    f.field("longitude", out.longitude, Need::Required);
    f.field("altitude", out.altitude);
    f.field("local", out.local);
    f.field("rotationDeg", out.rotationDeg);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, const std::string& pointer, Georeference& out) {
    Fields f(reader, value, pointer, "georeference");
    f.field("origin", out.origin);
    f.field("correspondences", out.correspondences);
    f.rejectUnknownKeys();
}

void read(Reader& reader, const Json& value, Building& out) {
    ElementScope scope(reader, value);
    Fields f(reader, value, "", "the building");
    int formatVersion = 0;  // checked by the migration runner; listed here as a known key
    f.field("formatVersion", formatVersion, Need::Required);
    f.field("id", out.id, Need::RequiredName);
    f.field("name", out.name);
    f.field("georeference", out.georeference);
    f.field("northAngleDeg", out.northAngleDeg);
    f.field("groundAltitude", out.groundAltitude);
    f.field("floors", out.floors);
    f.field("stairs", out.stairs);
    f.field("elevators", out.elevators);
    f.field("accessPoints", out.accessPoints);
    f.field("beacons", out.beacons);
    f.field("references", out.references);
    f.field("walks", out.walks);
    f.field("groundTruth", out.groundTruth);
    f.rejectUnknownKeys();
}

}  // namespace

LoadResult readFloorplanDocument(const JsonDocument& document) {
    LoadResult result;
    Reader reader;
    Building building;
    try {
        read(reader, document, building);
    } catch (const std::exception& error) {
        // Not expected (every access is type-checked first); never let it escape the loader.
        reader.error("", std::string("internal error while reading the document: ") + error.what());
    }
    const bool failed = reader.failed();
    result.diagnostics = reader.takeDiagnostics();
    if (!failed) result.building = std::move(building);
    return result;
}

LoadResult parseFloorplanWithMigrations(std::string_view text, const MigrationTable& migrations) {
    LoadResult result;
    try {
        ParsedJson parsed = parseJsonDocument(text);
        result.diagnostics = std::move(parsed.diagnostics);
        if (!parsed.document) return result;
        std::vector<Diagnostic> migrated = migrateDocument(*parsed.document, migrations, kFloorplanFormatVersion);
        if (!migrated.empty()) {
            result.diagnostics.insert(result.diagnostics.end(), migrated.begin(), migrated.end());
            return result;
        }
        LoadResult read = readFloorplanDocument(*parsed.document);
        result.building = std::move(read.building);
        result.diagnostics.insert(result.diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
    } catch (const std::exception& error) {  // std::bad_alloc on absurd input
        Diagnostic d;
        d.code = "json-syntax";
        d.message = std::string("cannot read the document: ") + error.what();
        result.building.reset();
        result.diagnostics.push_back(std::move(d));
    }
    return result;
}

}  // namespace libfloor
