// SPDX-License-Identifier: GPL-3.0-or-later
// IMDF (Apple's Indoor Mapping Data Format) onto the building model; docs/mapcompiler.md has
// the user-facing table of what becomes what.
#include "geojson_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace libfloor::geojson {

namespace {

using nlohmann::json;

constexpr double kSameShaft = 1.0;  // m: elevator units whose centroids are this close are one shaft
constexpr long long kMaxOrdinal = 1000;  // storeys; beyond that an ordinal is a typo

// Unit categories that are solid or empty space rather than somewhere to walk.
const std::set<std::string> kObstacleCategories{"brick",   "column",     "concrete", "drywall",    "glass",
                                                 "structure", "vegetation", "water",    "wood",       "elevator"};
const std::set<std::string> kStairCategories{"stairs", "steps", "escalator", "movingwalkway", "ramp"};

WallMaterial materialForUnit(const std::string& category, WallMaterial fallback) {
    if (category == "brick") return WallMaterial::Brick;
    if (category == "concrete" || category == "column" || category == "structure") return WallMaterial::Concrete;
    if (category == "drywall") return WallMaterial::Drywall;
    if (category == "glass") return WallMaterial::Glass;
    if (category == "wood") return WallMaterial::Wood;
    if (category == "elevator") return WallMaterial::Metal;
    return fallback;
}

DoorKind doorKindOf(const json& properties) {
    const auto door = properties.find("door");
    if (door == properties.end() || !door->is_object()) return DoorKind::Opening;
    const std::string type = textProperty(*door, "type");
    if (type == "sliding") return DoorKind::Sliding;
    if (type == "revolving") return DoorKind::Revolving;
    if (type == "swinging") return DoorKind::Swing;
    return DoorKind::Opening;
}

bool isRestricted(const json& properties) {
    if (textProperty(properties, "category") == "nonpublic") return true;
    const auto restriction = properties.find("restriction");
    if (restriction != properties.end() && !restriction->is_null()) return true;
    const auto control = properties.find("access_control");
    return control != properties.end() && control->is_array() && !control->empty();
}

std::string stringMember(const json& properties, const char* key) {
    const auto it = properties.find(key);
    return it != properties.end() && it->is_string() ? it->get<std::string>() : std::string();
}

struct Level {
    const SourceFeature* feature = nullptr;
    int ordinal = 0;
    std::string floorId;
};

struct ElevatorUnit {
    std::size_t floor = 0;  // index into building.floors
    std::vector<Vec2> shaft;
    Vec2 centroid;
    std::string roomId;  // used when it turns out to serve one level only
    std::string name;
    const SourceFeature* feature = nullptr;
};

class ImdfMapper {
public:
    ImdfMapper(const std::vector<SourceFeature>& features, const MappingContext& context, Building& building)
        : m_features(features), m_ctx(context), m_log(context.log), m_building(building) {}

    void run() {
        mapLevels();
        m_segments.resize(m_building.floors.size());
        m_unitNumbers.assign(m_building.floors.size(), 0);
        for (const SourceFeature& f : m_features) {
            if (f.featureType == "unit") mapUnit(f);
            if (f.featureType == "fixture" || f.featureType == "kiosk") mapObstacle(f);
        }
        mapElevators();
        if (m_ctx.options.makeWalls) {
            for (std::size_t i = 0; i < m_building.floors.size(); ++i) {
                addWalls(m_segments[i], m_ctx.options.wallThickness, m_building.floors[i]);
            }
        }
        mapOpenings();
        for (const SourceFeature& f : m_features) {
            if (f.featureType == "anchor" && !f.id.empty()) m_anchors.emplace(f.id, &f);
        }
        for (const SourceFeature& f : m_features) {
            if (f.featureType == "amenity") mapAmenity(f);
            if (f.featureType == "occupant") mapOccupant(f);
        }
        reportIgnored();
    }

private:
    void mapLevels() {
        std::vector<Level> levels;
        std::map<std::string, int> candidateUses;
        std::vector<std::string> candidates;
        for (const SourceFeature& f : m_features) {
            if (f.featureType != "level") continue;
            Level level{&f, 0, {}};
            const auto ordinal = f.properties.find("ordinal");
            if (ordinal != f.properties.end() && ordinal->is_number_integer() && std::abs(ordinal->get<long long>()) <= kMaxOrdinal) {
                level.ordinal = static_cast<int>(ordinal->get<long long>());
            } else {
                m_log.feature(Severity::Warning, "imdf-level-ordinal", f, f.pointer + "/properties/ordinal",
                              "level has no integer 'ordinal' between -" + std::to_string(kMaxOrdinal) + " and " +
                                  std::to_string(kMaxOrdinal) + "; it is placed at ordinal 0");
            }
            std::string candidate = textProperty(f.properties, "short_name");
            if (!isIdSafe(candidate)) candidate = textProperty(f.properties, "name");
            if (!isIdSafe(candidate)) candidate.clear();
            if (!candidate.empty()) ++candidateUses[candidate];
            candidates.push_back(candidate);
            levels.push_back(level);
        }
        if (levels.empty()) {
            m_log.file(Severity::Error, "imdf-no-levels", m_features.empty() ? "input" : m_features.front().file, {},
                       "the IMDF data holds no level feature, so there is no floor to put anything on",
                       "add level.geojson (or features with \"feature_type\": \"level\")");
            return;
        }
        std::set<std::string> used;
        for (std::size_t i = 0; i < levels.size(); ++i) {
            std::string id = candidates[i];
            if (id.empty() || candidateUses[id] > 1) id = "level-" + std::to_string(i + 1);
            while (!used.insert(id).second) id += "-" + std::to_string(i + 1);
            levels[i].floorId = id;
        }
        std::stable_sort(levels.begin(), levels.end(), [](const Level& a, const Level& b) { return a.ordinal < b.ordinal; });
        for (const Level& level : levels) {
            const SourceFeature& f = *level.feature;
            Floor floor;
            floor.id = level.floorId;
            floor.name = textProperty(f.properties, "name");
            if (floor.name.empty()) floor.name = textProperty(f.properties, "short_name");
            if (floor.name.empty()) floor.name = floor.id;
            floor.elevation = level.ordinal * m_ctx.options.floorHeight;
            floor.height = m_ctx.options.floorHeight;
            std::vector<std::vector<std::vector<Vec2>>> outline;
            for (const Polygon& polygon : f.geometry.polygons) {
                if (auto rings = planPolygon(polygon, m_ctx.frame, m_ctx.snapper, f, m_log)) outline.push_back(std::move(*rings));
            }
            if (f.geometryValid && f.geometry.polygons.empty()) {
                m_log.feature(Severity::Warning, "imdf-level-outline", f, f.pointer + "/geometry",
                              "level has no Polygon or MultiPolygon outline, so floor '" + floor.id + "' has no area");
            }
            int outlineNumber = 0;
            addOutline(outline, floor.name, floor, outlineNumber);
            if (!f.id.empty()) {
                if (!m_levelFloors.emplace(f.id, m_building.floors.size()).second) {
                    m_log.feature(Severity::Error, "imdf-duplicate-id", f, f.pointer + "/id",
                                  "another level has the same id, so units cannot tell them apart");
                }
            } else {
                m_log.feature(Severity::Warning, "imdf-level-without-id", f, f.pointer,
                              "level has no 'id'; no unit, fixture or opening can refer to it");
            }
            m_building.floors.push_back(std::move(floor));
        }
    }

    // The floor index of the level named in properties.level_id; reports when there is none.
    std::optional<std::size_t> floorOf(const SourceFeature& f) {
        const std::string levelId = stringMember(f.properties, "level_id");
        const auto it = m_levelFloors.find(levelId);
        if (it != m_levelFloors.end()) return it->second;
        m_log.feature(Severity::Warning, "imdf-unknown-level", f, f.pointer + "/properties/level_id",
                      levelId.empty() ? "has no 'level_id'; it is left out"
                                      : "names level '" + levelId + "', which is not among the levels; it is left out");
        return std::nullopt;
    }

    bool hasPolygons(const SourceFeature& f) {
        if (!f.geometryValid) return false;
        if (!f.geometry.polygons.empty()) return true;
        m_log.feature(Severity::Warning, "imdf-geometry-type", f, f.pointer + "/geometry",
                      f.geometry.type.empty() ? "has no geometry; it is left out"
                                              : "has a " + f.geometry.type + " geometry, not a Polygon; it is left out");
        return false;
    }

    void mapUnit(const SourceFeature& f) {
        if (!hasPolygons(f)) return;
        const std::optional<std::size_t> floorIndex = floorOf(f);
        if (!floorIndex) return;
        Floor& floor = m_building.floors[*floorIndex];
        const std::string baseId = floor.id + "-unit-" + std::to_string(++m_unitNumbers[*floorIndex]);
        const std::string category = textProperty(f.properties, "category");
        const std::string name = textProperty(f.properties, "name");
        const WallMaterial material = materialForUnit(category, m_ctx.options.wallMaterial);
        const auto& polygons = f.geometry.polygons;
        for (std::size_t p = 0; p < polygons.size(); ++p) {
            const std::optional<std::vector<std::vector<Vec2>>> rings = planPolygon(polygons[p], m_ctx.frame, m_ctx.snapper, f, m_log);
            if (!rings) continue;
            const std::string id = polygons.size() == 1 ? baseId : baseId + "-part-" + std::to_string(p + 1);
            if (!f.id.empty() && !m_unitFloors.contains(f.id)) m_unitFloors.emplace(f.id, *floorIndex);
            if (category == "opentobelow") {  // an atrium: no floor here
                FloorPolygon cut;
                cut.id = id;
                cut.name = name;
                cut.role = PolygonRole::Remove;
                cut.points = rings->front();
                floor.polygons.push_back(std::move(cut));
                continue;
            }
            for (const auto& ring : *rings) appendRingSegments(ring, material, m_segments[*floorIndex]);
            if (category == "elevator") {
                m_elevatorUnits.push_back({*floorIndex, rings->front(), centroidOf(rings->front()), id, name, &f});
                continue;
            }
            if (kStairCategories.contains(category)) {
                m_log.feature(Severity::Info, "imdf-stairs-as-room", f, f.pointer + "/properties/category",
                              "a '" + category + "' unit is imported as room '" + id +
                                  "': IMDF gives no flight geometry to make a stair from",
                              "draw the stair or escalator in the editor to connect the floors");
            }
            Room room;
            room.id = id;
            room.name = name;
            room.category = category;
            room.points = rings->front();
            room.walkable = !kObstacleCategories.contains(category);
            room.access.restricted = isRestricted(f.properties);
            floor.rooms.push_back(std::move(room));
        }
    }

    // Fixtures (furniture, obstructions) and kiosks stand in the way: non-walkable rooms without walls.
    void mapObstacle(const SourceFeature& f) {
        if (!hasPolygons(f)) return;
        const std::optional<std::size_t> floorIndex = floorOf(f);
        if (!floorIndex) return;
        Floor& floor = m_building.floors[*floorIndex];
        const std::string baseId =
            floor.id + "-" + f.featureType + "-" + std::to_string(++m_obstacleNumbers[f.featureType][*floorIndex]);
        const auto& polygons = f.geometry.polygons;
        for (std::size_t p = 0; p < polygons.size(); ++p) {
            const std::optional<std::vector<std::vector<Vec2>>> rings = planPolygon(polygons[p], m_ctx.frame, m_ctx.snapper, f, m_log);
            if (!rings) continue;
            Room room;
            room.id = polygons.size() == 1 ? baseId : baseId + "-part-" + std::to_string(p + 1);
            room.name = textProperty(f.properties, "name");
            room.category = f.featureType == "kiosk" ? "kiosk" : textProperty(f.properties, "category");
            room.points = rings->front();
            room.walkable = false;
            floor.rooms.push_back(std::move(room));
        }
    }

    // Elevator units at the same place on several levels become one shaft serving those floors.
    void mapElevators() {
        std::stable_sort(m_elevatorUnits.begin(), m_elevatorUnits.end(),
                         [](const ElevatorUnit& a, const ElevatorUnit& b) { return a.floor < b.floor; });
        std::vector<std::vector<const ElevatorUnit*>> groups;
        for (const ElevatorUnit& unit : m_elevatorUnits) {
            auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<const ElevatorUnit*>& g) {
                return distance(g.front()->centroid, unit.centroid) <= kSameShaft &&
                       std::none_of(g.begin(), g.end(), [&](const ElevatorUnit* u) { return u->floor == unit.floor; });
            });
            if (group == groups.end()) groups.push_back({&unit});
            else group->push_back(&unit);
        }
        for (const auto& group : groups) {
            const ElevatorUnit& first = *group.front();
            if (group.size() == 1) {
                m_log.feature(Severity::Warning, "imdf-lone-elevator", *first.feature, first.feature->pointer,
                              "no elevator unit on another level lies at the same place (centroids within " +
                                  formatNumber(kSameShaft) + " m); it is imported as room '" + first.roomId + "'");
                Room room;
                room.id = first.roomId;
                room.name = first.name;
                room.category = "elevator";
                room.points = first.shaft;
                room.walkable = false;
                m_building.floors[first.floor].rooms.push_back(std::move(room));
                continue;
            }
            Elevator elevator;
            elevator.id = "elevator-" + std::to_string(m_building.elevators.size() + 1);
            for (const ElevatorUnit* unit : group) {
                if (elevator.name.empty()) elevator.name = unit->name;
                elevator.floors.push_back(m_building.floors[unit->floor].id);
            }
            elevator.shaft = first.shaft;
            m_building.elevators.push_back(std::move(elevator));
        }
    }

    void mapOpenings() {
        bool reportedNoWalls = false;
        for (const SourceFeature& f : m_features) {
            if (f.featureType != "opening" || !f.geometryValid) continue;
            if (f.geometry.lines.empty()) {
                m_log.feature(Severity::Warning, "imdf-geometry-type", f, f.pointer + "/geometry",
                              "an opening needs a LineString geometry; it is left out");
                continue;
            }
            const std::optional<std::size_t> floorIndex = floorOf(f);
            if (!floorIndex) continue;
            if (!m_ctx.options.makeWalls) {
                if (!reportedNoWalls) {
                    m_log.feature(Severity::Info, "imdf-openings-without-walls", f, f.pointer,
                                  "walls are not made, so no opening becomes a door");
                }
                reportedNoWalls = true;
                continue;
            }
            Floor& floor = m_building.floors[*floorIndex];
            const std::vector<Vec2> line = planLine(f.geometry.lines.front().points, m_ctx.frame);
            Door door;
            door.id = floor.id + "-door-" + std::to_string(++m_doorNumbers[*floorIndex]);
            door.name = textProperty(f.properties, "name");
            door.kind = doorKindOf(f.properties);
            door.height = std::min(door.height, m_ctx.options.floorHeight);
            door.access.restricted = isRestricted(f.properties) || textProperty(f.properties, "category") == "service";
            const std::string doorId = door.id;
            const DoorPlacement placement = placeDoor(floor, line.front(), line.back(), std::move(door), m_ctx.options.doorTolerance);
            if (!placement.wallId) {
                m_log.feature(Severity::Warning, "imdf-opening-not-on-wall", f, f.geometry.lines.front().pointer,
                              "opening is not imported as door '" + doorId + "': " + placement.problem + " (within " +
                                  formatNumber(m_ctx.options.doorTolerance) + " m)",
                              "move the opening onto a unit boundary, or add the door in the editor");
            } else if (placement.narrowed) {
                m_log.feature(Severity::Warning, "imdf-opening-narrowed", f, f.geometry.lines.front().pointer,
                              "opening runs past the ends of wall '" + *placement.wallId + "'; door '" + doorId +
                                  "' was cut to the wall");
            }
        }
    }

    void addPoi(const SourceFeature& f, std::size_t floorIndex, Vec2 position, const std::string& kind,
                std::map<std::size_t, int>& numbers) {
        Floor& floor = m_building.floors[floorIndex];
        PointOfInterest poi;
        poi.id = floor.id + "-" + kind + "-" + std::to_string(++numbers[floorIndex]);
        poi.name = textProperty(f.properties, "name");
        poi.category = textProperty(f.properties, "category");
        poi.position = position;
        poi.access.restricted = isRestricted(f.properties);
        floor.pois.push_back(std::move(poi));
    }

    // The floor of the first listed unit that was imported.
    std::optional<std::size_t> floorOfUnits(const json& properties) {
        const auto ids = properties.find("unit_ids");
        if (ids != properties.end() && ids->is_array()) {
            for (const json& id : *ids) {
                if (!id.is_string()) continue;
                if (const auto it = m_unitFloors.find(id.get<std::string>()); it != m_unitFloors.end()) return it->second;
            }
        }
        if (const auto it = m_unitFloors.find(stringMember(properties, "unit_id")); it != m_unitFloors.end()) return it->second;
        if (const auto it = m_levelFloors.find(stringMember(properties, "level_id")); it != m_levelFloors.end()) return it->second;
        return std::nullopt;
    }

    void mapAmenity(const SourceFeature& f) {
        if (!f.geometryValid) return;
        const std::optional<Vec2> position = firstPoint(f, m_ctx.frame);
        if (!position) {
            m_log.feature(Severity::Warning, "imdf-geometry-type", f, f.pointer + "/geometry",
                          "an amenity needs a Point geometry; it is left out");
            return;
        }
        const std::optional<std::size_t> floorIndex = floorOfUnits(f.properties);
        if (!floorIndex) {
            m_log.feature(Severity::Warning, "imdf-unknown-level", f, f.pointer + "/properties/unit_ids",
                          "none of its unit_ids names an imported unit, so its level is unknown; it is left out");
            return;
        }
        addPoi(f, *floorIndex, *position, "amenity", m_amenityNumbers);
    }

    void mapOccupant(const SourceFeature& f) {
        const std::string anchorId = stringMember(f.properties, "anchor_id");
        const auto anchor = m_anchors.find(anchorId);
        if (anchor == m_anchors.end()) {
            m_log.feature(Severity::Warning, "imdf-unknown-anchor", f, f.pointer + "/properties/anchor_id",
                          anchorId.empty() ? "occupant has no 'anchor_id'; it is left out"
                                           : "names anchor '" + anchorId + "', which is not among the anchors; it is left out");
            return;
        }
        const SourceFeature& a = *anchor->second;
        const std::optional<Vec2> position = a.geometryValid ? firstPoint(a, m_ctx.frame) : std::nullopt;
        const std::optional<std::size_t> floorIndex = floorOfUnits(a.properties);
        if (!position || !floorIndex) {
            m_log.feature(Severity::Warning, "imdf-unknown-level", f, f.pointer + "/properties/anchor_id",
                          "its anchor '" + anchorId + "' has no Point or no unit_id of an imported unit; it is left out");
            return;
        }
        addPoi(f, *floorIndex, *position, "occupant", m_occupantNumbers);
    }

    // Feature types with no counterpart in the model, counted once each.
    void reportIgnored() {
        static const std::set<std::string> mapped{"venue",   "level",  "unit",   "fixture", "kiosk",
                                                  "opening", "amenity", "anchor", "occupant"};
        std::vector<std::pair<std::string, const SourceFeature*>> firstOfType;
        std::map<std::string, int> counts;
        for (const SourceFeature& f : m_features) {
            if (mapped.contains(f.featureType)) continue;
            if (counts[f.featureType]++ == 0) firstOfType.emplace_back(f.featureType, &f);
        }
        for (const auto& [type, first] : firstOfType) {
            const std::string what = type.empty() ? "without a feature_type" : "of type '" + type + "'";
            m_log.feature(Severity::Info, "imdf-not-imported", *first, first->pointer,
                          std::to_string(counts[type]) + " feature(s) " + what +
                              " are not imported (the floorplan has nothing to hold them)");
        }
    }

    const std::vector<SourceFeature>& m_features;
    const MappingContext& m_ctx;
    ImportLog& m_log;
    Building& m_building;
    std::map<std::string, std::size_t> m_levelFloors;  // level feature id → floor index
    std::map<std::string, std::size_t> m_unitFloors;   // unit feature id → floor index
    std::map<std::string, const SourceFeature*> m_anchors;
    std::vector<std::vector<WallSegment>> m_segments;  // per floor
    std::vector<int> m_unitNumbers;
    std::map<std::string, std::map<std::size_t, int>> m_obstacleNumbers;  // by feature type, then floor
    std::map<std::size_t, int> m_doorNumbers;
    std::map<std::size_t, int> m_amenityNumbers;
    std::map<std::size_t, int> m_occupantNumbers;
    std::vector<ElevatorUnit> m_elevatorUnits;
};

}  // namespace

void mapImdf(const std::vector<SourceFeature>& features, const MappingContext& context, Building& building) {
    ImdfMapper(features, context, building).run();
}

}  // namespace libfloor::geojson
