// SPDX-License-Identifier: GPL-3.0-or-later
#include "role_mapping.hpp"

#include "bar_polygons.hpp"

#include <libfloor/model/enum_names.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::geojson {

namespace {

constexpr double kMinBarFill = 0.7;      // a wall polygon filling less of its rectangle is an L, T or U
constexpr double kMinWallLength = 0.01;  // m: validation's minimum
constexpr double kSameShaft = 1.0;       // m: elevator polygons whose centroids are this close are one shaft
constexpr double kMinOpeningDepth = 0.05;  // m: a thinner door polygon gets the default wall thickness

std::string percent(double share) { return std::to_string(static_cast<int>(std::lround(share * 100.0))) + "%"; }

}  // namespace

std::string RoleMapper::nextId(const std::string& prefix) { return prefix + "-" + std::to_string(++m_numbers[prefix]); }

WallMaterial RoleMapper::materialOf(const SourceFeature& f) { return wallMaterialOf(f, m_ctx); }

std::vector<std::vector<std::vector<Vec2>>> RoleMapper::planPolygons(const SourceFeature& f) {
    std::vector<std::vector<std::vector<Vec2>>> polygons;
    for (const Polygon& polygon : f.geometry.polygons) {
        if (auto rings = planPolygon(polygon, m_ctx.frame, m_ctx.snapper, f, m_log)) polygons.push_back(std::move(*rings));
    }
    return polygons;
}

void RoleMapper::map(const SourceFeature& f, std::size_t floorIndex) {
    const std::string value = textProperty(f.properties, m_mapping.property);
    const auto known = m_mapping.values.find(value);
    if (known == m_mapping.values.end()) {
        Unmapped& unmapped = m_unmapped[value];
        if (unmapped.count++ == 0) unmapped.first = &f;
        return;
    }
    const FeatureRole role = known->second;
    ++m_counts[role];
    Floor& floor = m_building.floors[floorIndex];
    switch (role) {
        case FeatureRole::Ignore: return;
        case FeatureRole::Wall: mapWall(f, floor); return;
        case FeatureRole::Room: addRoom(f, floorIndex, value, true); return;
        case FeatureRole::Corridor: addRoom(f, floorIndex, "corridor", true); return;
        case FeatureRole::Furniture: addRoom(f, floorIndex, "furniture", false); return;
        case FeatureRole::Outline: {
            int outlineNumber = m_numbers[floor.id + "-outline"];
            addOutline(planPolygons(f), textProperty(f.properties, "name"), floor, outlineNumber);
            m_numbers[floor.id + "-outline"] = outlineNumber;
            return;
        }
        case FeatureRole::Door:
        case FeatureRole::Window:
        case FeatureRole::Stair:
        case FeatureRole::Elevator:
            if (f.geometry.polygons.empty()) {
                m_log.feature(Severity::Warning, "geojson-role-geometry", f, f.pointer + "/geometry",
                              "is a " + std::string(roleName(role)) + " by its " + m_mapping.property + " '" + value +
                                  "' but its geometry is a " + f.geometry.type + ", not a Polygon; it is left out");
                return;
            }
            for (auto& rings : planPolygons(f)) m_pending.push_back({&f, floorIndex, role, std::move(rings.front())});
            return;
    }
}

void RoleMapper::addWall(Floor& floor, Vec2 start, Vec2 end, double thickness, WallMaterial material) {
    Wall wall;
    wall.id = nextId(floor.id + "-wall");
    wall.start = start;
    wall.end = end;
    wall.thickness = thickness;
    wall.material = material;
    floor.walls.push_back(std::move(wall));
}

void RoleMapper::mapWall(const SourceFeature& f, Floor& floor) {
    const WallMaterial material = materialOf(f);
    for (const Line& line : f.geometry.lines) {  // a centre line already: the default thickness
        std::vector<Vec2> points = planLine(line.points, m_ctx.frame);
        for (Vec2& p : points) p = m_ctx.snapper.snap(p);
        for (std::size_t i = 0; i + 1 < points.size(); ++i) {
            if (distance(points[i], points[i + 1]) >= kMinWallLength) {
                addWall(floor, points[i], points[i + 1], m_ctx.options.wallThickness, material);
            }
        }
    }
    for (const auto& rings : planPolygons(f)) {
        const Bar bar = barOf(rings.front());
        if (bar.fill < kMinBarFill) {
            m_log.feature(Severity::Warning, "geojson-wall-shape", f, f.geometry.polygons.front().pointer,
                          "the wall polygon fills " + percent(bar.fill) +
                              " of its smallest rectangle, so it is no straight bar; its edges become walls " +
                              formatNumber(m_ctx.options.wallThickness) + " m thick",
                          "split it into one polygon per straight piece of wall");
            for (std::size_t i = 0; i < rings.front().size(); ++i) {
                addWall(floor, rings.front()[i], rings.front()[(i + 1) % rings.front().size()], m_ctx.options.wallThickness, material);
            }
            continue;
        }
        if (distance(bar.start, bar.end) < kMinWallLength) {
            m_log.feature(Severity::Warning, "import-short-wall", f, f.geometry.polygons.front().pointer,
                          "the wall polygon is under the 1 cm minimum wall length; it makes no wall");
            continue;
        }
        addWall(floor, bar.start, bar.end, bar.thickness, material);
    }
}

void RoleMapper::addRoom(const SourceFeature& f, std::size_t floorIndex, const std::string& kind, bool walkable) {
    Floor& floor = m_building.floors[floorIndex];
    for (auto& rings : planPolygons(f)) {
        Room room;
        room.id = nextId(floor.id + (kind == "corridor" ? "-corridor" : walkable ? "-room" : "-furniture"));
        room.name = textProperty(f.properties, "name");
        room.category = kind;
        room.points = std::move(rings.front());
        room.walkable = walkable;
        floor.rooms.push_back(std::move(room));
    }
    for (const PointGeometry& point : f.geometry.points) {
        PointOfInterest poi;
        poi.id = nextId(floor.id + "-poi");
        poi.name = textProperty(f.properties, "name");
        poi.category = kind;
        poi.position = m_ctx.frame.toPlan(point.position);
        floor.pois.push_back(std::move(poi));
    }
}

// On the wall the opening lies along; when it cuts none (plans leave a gap in the wall polygons
// where a door is), a wall piece of the opening's size is made to hold it.
void RoleMapper::placeOpening(const Pending& opening) {
    Floor& floor = m_building.floors[opening.floor];
    const SourceFeature& f = *opening.feature;
    const Bar bar = barOf(opening.ring);
    const bool isDoor = opening.role == FeatureRole::Door;
    Door door;
    door.id = nextId(floor.id + (isDoor ? "-door" : "-window"));
    door.name = textProperty(f.properties, "name");
    const double tolerance = std::max(m_ctx.options.doorTolerance, bar.thickness);
    DoorPlacement placement = placeDoor(floor, bar.start, bar.end, door, tolerance);
    if (!placement.wallId && placement.problem == "it lies on no wall") {
        const double thickness = bar.thickness >= kMinOpeningDepth ? bar.thickness : m_ctx.options.wallThickness;
        addWall(floor, bar.start, bar.end, thickness, m_ctx.options.wallMaterial);
        placement = placeDoor(floor, bar.start, bar.end, door, tolerance);
        if (placement.wallId) {
            m_log.feature(Severity::Info, "geojson-opening-wall", f, f.pointer,
                          std::string(isDoor ? "door" : "window") + " '" + door.id + "' cuts no wall; wall '" +
                              *placement.wallId + "' of its size (" + formatNumber(std::round(distance(bar.start, bar.end) * 1000) / 1000) +
                              " m) holds it");
        }
    }
    if (!placement.wallId) {
        m_log.feature(Severity::Warning, "geojson-opening-not-on-wall", f, f.pointer,
                      std::string(isDoor ? "door" : "window") + " is left out: " + placement.problem);
        return;
    }
    if (isDoor) return;
    // placeDoor put a door there; a window takes its place and span.
    Wall& wall = *std::find_if(floor.walls.begin(), floor.walls.end(), [&](const Wall& w) { return w.id == *placement.wallId; });
    const Door placed = wall.doors.back();
    wall.doors.pop_back();
    Window window;
    window.id = placed.id;
    window.offset = placed.offset;
    window.width = placed.width;
    wall.windows.push_back(std::move(window));
}

void RoleMapper::addStair(const Pending& pending) {
    const SourceFeature& f = *pending.feature;
    const std::vector<Floor>& floors = m_building.floors;
    const Floor* lower = m_mapping.stairLowerFloor.empty() ? &floors[pending.floor] : findFloor(m_building, m_mapping.stairLowerFloor);
    const Floor* upper = nullptr;
    if (!m_mapping.stairUpperFloor.empty()) {
        upper = findFloor(m_building, m_mapping.stairUpperFloor);
    } else if (lower) {  // the next floor up
        for (const Floor& floor : floors) {
            if (floor.elevation > lower->elevation && (!upper || floor.elevation < upper->elevation)) upper = &floor;
        }
    }
    if (!lower || !upper || !(upper->elevation > lower->elevation)) {
        m_log.feature(Severity::Warning, "geojson-stair-floors", f, f.pointer,
                      "stair is left out: " +
                          (!lower ? "the mapping's lower floor '" + m_mapping.stairLowerFloor + "' is no floor of the file"
                           : !upper ? (m_mapping.stairUpperFloor.empty() ? std::string("no floor lies above floor '") + lower->id + "'"
                                                                          : "the mapping's upper floor '" + m_mapping.stairUpperFloor +
                                                                                "' is no floor of the file")
                                    : "floor '" + upper->id + "' is not above floor '" + lower->id + "'"),
                      "name the floors in the mapping: \"stairs\": {\"lowerFloor\": \"F0\", \"upperFloor\": \"F1\"}");
        return;
    }
    const Bar bar = barOf(pending.ring);
    Stair stair;
    stair.id = nextId("stair");
    stair.name = textProperty(f.properties, "name");
    stair.lowerFloor = lower->id;
    stair.upperFloor = upper->id;
    const double rise = upper->elevation - lower->elevation;
    stair.quads.push_back({{bar.start.x, bar.start.y, 0.0}, {bar.end.x, bar.end.y, rise}, bar.thickness});
    m_building.stairs.push_back(std::move(stair));
}

void RoleMapper::addElevators() {
    std::vector<std::vector<const Pending*>> groups;
    for (const Pending& p : m_pending) {
        if (p.role != FeatureRole::Elevator) continue;
        const Vec2 centre = centroidOf(p.ring);
        auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<const Pending*>& g) {
            return distance(centroidOf(g.front()->ring), centre) <= kSameShaft &&
                   std::none_of(g.begin(), g.end(), [&](const Pending* q) { return q->floor == p.floor; });
        });
        if (group == groups.end()) groups.push_back({&p});
        else group->push_back(&p);
    }
    for (auto& group : groups) {
        const Pending& first = *group.front();
        if (group.size() == 1) {
            Room room;
            room.id = nextId(m_building.floors[first.floor].id + "-elevator");
            room.name = textProperty(first.feature->properties, "name");
            room.category = "elevator";
            room.points = first.ring;
            room.walkable = false;
            m_log.feature(Severity::Warning, "geojson-lone-elevator", *first.feature, first.feature->pointer,
                          "no elevator polygon on another floor lies at the same place (centroids within " + formatNumber(kSameShaft) +
                              " m); it is imported as room '" + room.id + "'");
            m_building.floors[first.floor].rooms.push_back(std::move(room));
            continue;
        }
        std::stable_sort(group.begin(), group.end(), [&](const Pending* a, const Pending* b) {
            return m_building.floors[a->floor].elevation < m_building.floors[b->floor].elevation;
        });
        Elevator elevator;
        elevator.id = nextId("elevator");
        elevator.name = textProperty(first.feature->properties, "name");
        elevator.shaft = first.ring;
        for (const Pending* p : group) elevator.floors.push_back(m_building.floors[p->floor].id);
        m_building.elevators.push_back(std::move(elevator));
    }
}

void RoleMapper::report() {
    for (const auto& [value, unmapped] : m_unmapped) {
        const SourceFeature& first = *unmapped.first;
        const std::string shown = value.empty() ? "no '" + m_mapping.property + "' value" : "'" + m_mapping.property + "' '" + value + "'";
        m_log.feature(Severity::Warning, "geojson-unmapped-value", first, first.pointer + "/properties/" + m_mapping.property,
                      std::to_string(unmapped.count) + " feature(s) with " + shown + ", which " + m_mapping.file +
                          " does not map, are left out (the first is this one)",
                      value.empty() ? std::string("give those features a value the mapping knows")
                                    : "add \"" + value + "\": \"<role>\" to the mapping's values (wall, door, window, room, corridor, "
                                      "stair, elevator, furniture, outline or ignore)");
    }
    std::string counts;
    for (const auto& [role, count] : m_counts) counts += (counts.empty() ? "" : ", ") + std::to_string(count) + " " + std::string(roleName(role));
    std::size_t unmappedCount = 0;
    for (const auto& [value, unmapped] : m_unmapped) unmappedCount += unmapped.count;
    m_log.file(Severity::Info, "geojson-mapping-summary", m_mapping.file, {},
               "features by role: " + (counts.empty() ? std::string("none") : counts) + "; " + std::to_string(unmappedCount) +
                   " with " + std::to_string(m_unmapped.size()) + " unmapped value(s)");
}

void RoleMapper::finish() {
    for (const Pending& p : m_pending) {
        if (p.role == FeatureRole::Door || p.role == FeatureRole::Window) placeOpening(p);
    }
    for (const Pending& p : m_pending) {
        if (p.role == FeatureRole::Stair) addStair(p);
    }
    addElevators();
    report();
}

}  // namespace libfloor::geojson
