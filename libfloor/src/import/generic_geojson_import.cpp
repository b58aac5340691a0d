// SPDX-License-Identifier: GPL-3.0-or-later
// Plain GeoJSON features (no IMDF feature_type) that name their floor in a property.
#include "geojson_mapping.hpp"
#include "role_mapping.hpp"

#include <libfloor/model/enum_names.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace libfloor::geojson {

namespace {

using nlohmann::json;

const std::vector<std::string> kFloorProperties{"level", "floor", "level_id", "ordinal"};

// What a feature says about its floor: a storey number (0 ground, negative below) or a name.
struct FloorKey {
    std::optional<long long> number;
    std::string name;  // when not a number
    friend auto operator<=>(const FloorKey&, const FloorKey&) = default;
};

std::optional<long long> integerOf(const json& value) {
    if (value.is_number_integer()) return value.get<long long>();
    if (value.is_number_float()) {
        const double v = value.get<double>();
        if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e6) return static_cast<long long>(v);
        return std::nullopt;
    }
    if (value.is_string()) {
        const std::string& text = value.get_ref<const std::string&>();
        long long n = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
        if (error == std::errc() && end == text.data() + text.size() && !text.empty()) return n;
    }
    return std::nullopt;
}

struct FloorDef {
    FloorKey key;
    std::string id;
    std::string name;
    double elevation = 0.0;
};

class GenericMapper {
public:
    GenericMapper(const std::vector<SourceFeature>& features, const MappingContext& context, Building& building,
                  const FeatureMapping* mapping)
        : m_features(features), m_ctx(context), m_log(context.log), m_building(building) {
        if (mapping) m_roles.emplace(*mapping, context, building);
    }

    void run() {
        std::vector<std::optional<FloorKey>> keys;
        keys.reserve(m_features.size());
        for (const SourceFeature& f : m_features) keys.push_back(floorKeyOf(f));
        const bool anyFloor = std::any_of(keys.begin(), keys.end(), [](const auto& k) { return k.has_value(); });
        if (!anyFloor && !m_features.empty()) {
            m_log.file(Severity::Info, "geojson-no-floor-property", m_features.front().file, "/features",
                       "no feature names its floor (" + propertyNames() + "); everything goes on floor F0");
        }
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (keys[i]) continue;
            if (anyFloor) {
                m_log.feature(Severity::Warning, "geojson-no-floor", m_features[i], m_features[i].pointer + "/properties",
                              "names no floor (" + propertyNames() + "); it goes on floor F0");
            }
            keys[i] = FloorKey{0, {}};
        }
        makeFloors(keys);
        m_segments.resize(m_building.floors.size());
        for (std::size_t i = 0; i < m_features.size(); ++i) mapFeature(m_features[i], m_floorIndex.at(*keys[i]));
        for (std::size_t i = 0; i < m_building.floors.size(); ++i) addWalls(m_segments[i], m_ctx.options.wallThickness, m_building.floors[i]);
        if (m_roles) m_roles->finish();
        for (Floor& floor : m_building.floors) addBoundsOutlineWhenMissing(floor);
    }

private:
    std::string propertyNames() const {
        if (!m_ctx.options.floorProperty.empty()) return "property '" + m_ctx.options.floorProperty + "'";
        std::string names;
        for (const std::string& name : kFloorProperties) names += (names.empty() ? "" : ", ") + name;
        return "properties " + names;
    }

    std::optional<FloorKey> floorKeyOf(const SourceFeature& f) {
        const std::vector<std::string> names =
            m_ctx.options.floorProperty.empty() ? kFloorProperties : std::vector<std::string>{m_ctx.options.floorProperty};
        for (const std::string& name : names) {
            const auto it = f.properties.find(name);
            if (it == f.properties.end() || it->is_null()) continue;
            if (const std::optional<long long> n = integerOf(*it)) return FloorKey{n, {}};
            if (it->is_string() && !it->get_ref<const std::string&>().empty()) return FloorKey{std::nullopt, it->get<std::string>()};
            if (it->is_number()) return FloorKey{std::nullopt, it->dump()};
            m_log.feature(Severity::Warning, "geojson-floor-property", f, f.pointer + "/properties/" + name,
                          "floor property '" + name + "' is " + it->dump() + ", not a string or number; it is ignored");
        }
        return std::nullopt;
    }

    // Numbered floors at number × floor height; named ones stacked above them in order of appearance.
    void makeFloors(const std::vector<std::optional<FloorKey>>& keys) {
        std::vector<FloorDef> defs;
        std::set<FloorKey> seen;
        for (const auto& key : keys) {
            if (seen.insert(*key).second) defs.push_back({*key, {}, {}, 0.0});
        }
        const double h = m_ctx.options.floorHeight;
        double top = -std::numeric_limits<double>::infinity();
        for (const FloorDef& d : defs) {
            if (d.key.number) top = std::max(top, static_cast<double>(*d.key.number) * h);
        }
        if (!std::isfinite(top)) top = -h;
        std::set<std::string> used;
        int named = 0;
        for (FloorDef& d : defs) {
            if (d.key.number) {
                const long long n = *d.key.number;
                d.id = n >= 0 ? "F" + std::to_string(n) : "B" + std::to_string(-n);
                d.name = d.id;
                d.elevation = static_cast<double>(n) * h;
            } else {
                ++named;
                d.id = isIdSafe(d.key.name) ? d.key.name : "floor-" + std::to_string(named);
                d.name = d.key.name;
                top += h;
                d.elevation = top;
            }
        }
        std::stable_sort(defs.begin(), defs.end(), [](const FloorDef& a, const FloorDef& b) { return a.elevation < b.elevation; });
        for (FloorDef& d : defs) {
            while (!used.insert(d.id).second) d.id += "-2";
            Floor floor;
            floor.id = d.id;
            floor.name = d.name;
            floor.elevation = d.elevation;
            floor.height = h;
            m_floorIndex.emplace(d.key, m_building.floors.size());
            m_building.floors.push_back(std::move(floor));
            if (!d.key.number) {
                m_log.file(Severity::Info, "geojson-floor-elevation", m_features.front().file, {},
                           "floor '" + d.name + "' is not a storey number; it is placed at elevation " + formatNumber(d.elevation) +
                               " m by its order of appearance");
            }
        }
    }

    static bool isOutline(const json& properties) {
        for (const char* key : {"type", "kind"}) {
            const std::string value = textProperty(properties, key);
            if (value == "floor" || value == "outline") return true;
        }
        return false;
    }

    WallMaterial materialOf(const SourceFeature& f) { return wallMaterialOf(f, m_ctx); }

    void mapFeature(const SourceFeature& f, std::size_t floorIndex) {
        if (!f.geometryValid) return;
        Floor& floor = m_building.floors[floorIndex];
        if (f.geometry.type.empty()) {
            m_log.feature(Severity::Warning, "geojson-no-geometry", f, f.pointer + "/geometry", "has no geometry; it is left out");
            return;
        }
        if (m_roles) {
            m_roles->map(f, floorIndex);
            return;
        }
        const std::string name = textProperty(f.properties, "name");
        std::string category = textProperty(f.properties, "category");
        if (category.empty()) category = textProperty(f.properties, "type");
        if (category.empty()) category = textProperty(f.properties, "kind");
        const auto& polygons = f.geometry.polygons;
        if (!polygons.empty() && isOutline(f.properties)) {
            std::vector<std::vector<std::vector<Vec2>>> outline;
            for (const Polygon& polygon : polygons) {
                if (auto rings = planPolygon(polygon, m_ctx.frame, m_ctx.snapper, f, m_log)) outline.push_back(std::move(*rings));
            }
            addOutline(outline, name, floor, m_numbers[floorIndex].outlines);
            return;
        }
        if (!polygons.empty()) {
            const std::string baseId = floor.id + "-room-" + std::to_string(++m_numbers[floorIndex].rooms);
            const WallMaterial material = materialOf(f);
            for (std::size_t p = 0; p < polygons.size(); ++p) {
                const auto rings = planPolygon(polygons[p], m_ctx.frame, m_ctx.snapper, f, m_log);
                if (!rings) continue;
                Room room;
                room.id = polygons.size() == 1 ? baseId : baseId + "-part-" + std::to_string(p + 1);
                room.name = name;
                room.category = category;
                room.points = rings->front();
                floor.rooms.push_back(std::move(room));
                if (m_ctx.options.makeWalls) {
                    for (const auto& ring : *rings) appendRingSegments(ring, material, m_segments[floorIndex]);
                }
            }
            return;
        }
        if (!f.geometry.lines.empty()) {
            const WallMaterial material = materialOf(f);
            for (const Line& line : f.geometry.lines) {
                std::vector<Vec2> points = planLine(line.points, m_ctx.frame);
                for (Vec2& point : points) point = m_ctx.snapper.snap(point);
                for (std::size_t i = 0; i + 1 < points.size(); ++i) {
                    if (points[i] == points[i + 1]) continue;
                    m_segments[floorIndex].push_back({points[i], points[i + 1], material});
                }
            }
            return;
        }
        for (const PointGeometry& point : f.geometry.points) {
            PointOfInterest poi;
            poi.id = floor.id + "-poi-" + std::to_string(++m_numbers[floorIndex].pois);
            poi.name = name;
            poi.category = category;
            poi.position = m_ctx.frame.toPlan(point.position);
            floor.pois.push_back(std::move(poi));
        }
    }

    // A floor needs an Add polygon to have walkable area: without an outline feature, the box
    // around everything on it stands in (and says so).
    void addBoundsOutlineWhenMissing(Floor& floor) {
        if (std::any_of(floor.polygons.begin(), floor.polygons.end(), [](const FloorPolygon& p) { return p.role == PolygonRole::Add; })) return;
        constexpr double inf = std::numeric_limits<double>::infinity();
        Vec2 low{inf, inf};
        Vec2 high{-inf, -inf};
        const auto extend = [&](Vec2 p) {
            low = {std::min(low.x, p.x), std::min(low.y, p.y)};
            high = {std::max(high.x, p.x), std::max(high.y, p.y)};
        };
        for (const Room& room : floor.rooms) std::for_each(room.points.begin(), room.points.end(), extend);
        for (const Wall& wall : floor.walls) {
            extend(wall.start);
            extend(wall.end);
        }
        for (const PointOfInterest& poi : floor.pois) extend(poi.position);
        if (!(high.x - low.x > 0.01) || !(high.y - low.y > 0.01)) return;  // nothing with an extent: validation says so
        FloorPolygon outline;
        outline.id = floor.id + "-bounds";
        outline.points = {low, {high.x, low.y}, high, {low.x, high.y}};
        floor.polygons.push_back(std::move(outline));
        m_log.file(Severity::Info, "geojson-floor-bounds", m_features.front().file, {},
                   "floor '" + floor.id + "' has no outline feature (type \"floor\" or \"outline\"); its bounding box " +
                       "becomes polygon '" + floor.id + "-bounds'");
    }

    struct Numbers {
        int outlines = 0;
        int rooms = 0;
        int pois = 0;
    };

    const std::vector<SourceFeature>& m_features;
    const MappingContext& m_ctx;
    ImportLog& m_log;
    Building& m_building;
    std::map<FloorKey, std::size_t> m_floorIndex;
    std::map<std::size_t, Numbers> m_numbers;
    std::vector<std::vector<WallSegment>> m_segments;
    std::optional<RoleMapper> m_roles;  // with a mapping file
};

}  // namespace

void mapGenericFeatures(const std::vector<SourceFeature>& features, const MappingContext& context, Building& building,
                        const FeatureMapping* mapping) {
    GenericMapper(features, context, building, mapping).run();
}

}  // namespace libfloor::geojson
